// Our driver of ur_analytic_ik's C++ solver (PyPI package `ur-analytic-ik`, headers from its
// wheel) for the same-run comparison with ur-analytic: reads the poses the Rust workload
// wrote (one per line: x y z qw qx qy qz, UR5 DH frames base -> tool0), solves each with
// `ur5::inverse_kinematics` (all branches), and prints the solution count and the mean time
// per pose. Mode `none` only reads the poses (the baseline of an instruction count).
//
//   driver none|solve POSES [REPEAT]

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <vector>

#include <Eigen/Dense>

#include "ur_analytic_ik/inverse_kinematics.hh"

int main(int argc, char **argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: driver none|solve POSES [REPEAT]\n");
    return 2;
  }
  const bool solve = std::strcmp(argv[1], "solve") == 0;
  const long repeat = argc > 3 ? std::atol(argv[3]) : 1;
  std::ifstream in(argv[2]);
  std::vector<Matrix4x4> poses;
  double x, y, z, w, qx, qy, qz;
  while (in >> x >> y >> z >> w >> qx >> qy >> qz) {
    Eigen::Quaterniond q(w, qx, qy, qz);
    Matrix4x4 m = Matrix4x4::Identity();
    m.topLeftCorner<3, 3>() = q.toRotationMatrix();
    m(0, 3) = x;
    m(1, 3) = y;
    m(2, 3) = z;
    poses.push_back(m);
  }
  if (poses.empty()) {
    std::fprintf(stderr, "driver: no poses in %s\n", argv[2]);
    return 2;
  }
  std::size_t found = 0;
  const auto start = std::chrono::steady_clock::now();
  if (solve) {
    for (long r = 0; r < repeat; ++r) {
      for (const auto &pose : poses) {
        found += ur5::inverse_kinematics(pose).size();
      }
    }
  }
  const double ns =
      std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: %zu solutions over %zu poses, %.1f ns per pose\n", argv[1], found,
              poses.size() * repeat, ns / double(poses.size() * repeat));
  return 0;
}
