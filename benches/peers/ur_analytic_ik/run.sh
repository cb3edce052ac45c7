#!/usr/bin/env bash
# Same-run comparison of ur-analytic with ur_analytic_ik's C++ solver (PyPI `ur-analytic-ik`,
# whose wheel carries its headers; Eigen from the distribution: `apt-get install
# libeigen3-dev`). Builds our driver (driver.cpp) with -O3 and the Rust workload
# (crates/ur-analytic/examples/count_instructions.rs) in release, writes one file of UR5 poses
# from uniform random joints, and solves it with
#   closed   — the bare closed form, all branches (the workload of bench ik/ur5_all_branches),
#   checked  — UrSolver::solve_into (the workload of bench ik/ur5_all_branches_checked),
#   peer     — ur5::inverse_kinematics of ur_analytic_ik (all branches),
# printing the time per pose and the ratios. With --callgrind it prints instructions per pose
# instead (valgrind --tool=callgrind; each count minus a run that only reads the poses).
# Not part of `cargo test`.
#
#   benches/peers/ur_analytic_ik/run.sh [--callgrind] [--repeat N]
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
target="${CARGO_TARGET_DIR:-$root/target}"
work="$target/peers/ur_analytic_ik"
version="0.1.0.post3"
mode=time
repeat=20
while [ $# -gt 0 ]; do
  case "$1" in
    --callgrind) mode=callgrind ;;
    --repeat) repeat="$2"; shift ;;
    *) echo "usage: $0 [--callgrind] [--repeat N]" >&2; exit 2 ;;
  esac
  shift
done
mkdir -p "$work"

eigen=/usr/include/eigen3
if [ ! -f "$eigen/Eigen/Dense" ]; then
  echo "Eigen not found in $eigen: apt-get install libeigen3-dev" >&2
  exit 1
fi

# The peer's headers, from its wheel.
if [ ! -f "$work/include/ur_analytic_ik/inverse_kinematics.hh" ]; then
  python3 -m pip download "ur-analytic-ik==$version" --no-deps --only-binary :all: -d "$work/wheel" >&2
  python3 - "$work" <<'PY'
import glob, sys, zipfile
work = sys.argv[1]
wheel = zipfile.ZipFile(glob.glob(f"{work}/wheel/*.whl")[0])
for name in wheel.namelist():
    if name.startswith("ur_analytic_ik/") and name.endswith((".hh", ".h")):
        wheel.extract(name, f"{work}/include")
PY
fi

g++ -O3 -DNDEBUG -std=c++17 -I"$eigen" -I"$work/include" -o "$work/driver" "$here/driver.cpp"
(cd "$root" && cargo build --release -q -p dqk-ur-analytic --example count_instructions)
ours="$target/release/examples/count_instructions"
poses="$work/poses.txt"
"$ours" none --write-poses "$poses" > /dev/null

if [ "$mode" = time ]; then
  ns() { sed -n 's/.*, \([0-9.]*\) ns per pose/\1/p'; }
  closed=$("$ours" closed --poses "$poses" --repeat "$repeat" | ns)
  checked=$("$ours" checked --poses "$poses" --repeat "$repeat" | ns)
  peer=$("$work/driver" solve "$poses" "$repeat" | ns)
  echo "time per pose (same run, same $(wc -l < "$poses") poses, $repeat rounds):"
  printf '  ur-analytic closed form  %10.1f ns\n' "$closed"
  printf '  ur-analytic checked      %10.1f ns\n' "$checked"
  printf '  ur_analytic_ik (C++ -O3) %10.1f ns\n' "$peer"
  awk -v p="$peer" -v c="$checked" -v b="$closed" 'BEGIN {
    printf "  peer / checked = %.1fx, peer / closed form = %.1fx\n", p / c, p / b }'
else
  count() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 | sed -n 's/.*Collected : //p'; }
  n=$(wc -l < "$poses")
  base=$(count "$ours" none --poses "$poses")
  closed=$(count "$ours" closed --poses "$poses")
  checked=$(count "$ours" checked --poses "$poses")
  peer_base=$(count "$work/driver" none "$poses")
  peer=$(count "$work/driver" solve "$poses")
  echo "instructions per pose (callgrind, $n poses):"
  awk -v n="$n" -v b="$base" -v cl="$closed" -v ch="$checked" -v pb="$peer_base" -v p="$peer" 'BEGIN {
    c = (cl - b) / n; k = (ch - b) / n; q = (p - pb) / n
    printf "  ur-analytic closed form  %8.0f\n  ur-analytic checked      %8.0f\n  ur_analytic_ik (C++ -O3) %8.0f\n", c, k, q
    printf "  peer / checked = %.1fx, peer / closed form = %.1fx\n", q / k, q / c }'
fi
