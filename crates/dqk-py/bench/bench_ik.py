"""Times all-solutions IK of a UR5 on a batch of poses: dqk against ur_analytic_ik and EAIK,
in the same run, and prints the ratios. Not a test: run it by hand,

    python bench/bench_ik.py [N]

Each peer solves poses from its own FK of the same random joints (the peers' base frames
differ by a rotation about z), so every call gets reachable poses of the same arm. The
medians of five repetitions are compared; the ratios, not the times, are the result.
"""

import statistics
import sys
import time

import numpy as np

import dqk

# UR5 DH parameters (Universal Robots' published DH table).
UR5_D = np.array([0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823])
UR5_A = np.array([0.0, -0.425, -0.39225, 0.0, 0.0, 0.0])
UR5_ALPHA = np.array([np.pi / 2, 0.0, 0.0, np.pi / 2, -np.pi / 2, 0.0])


def median_seconds(f, repeats=5):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        f()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 10_000
    rng = np.random.default_rng(2026)
    q = rng.uniform(-np.pi, np.pi, size=(n, 6))
    results = {}

    arm = dqk.Robot("ur5")
    poses = arm.fk(q)
    results["dqk Robot.ik (batch, all cores)"] = (
        median_seconds(lambda: arm.ik(poses)),
        int(arm.ik(poses).count.sum()),
    )
    results["dqk Robot.ik (one call per pose)"] = (
        median_seconds(lambda: [arm.ik(p) for p in poses]),
        None,
    )

    try:
        import ur_analytic_ik

        theirs = [ur_analytic_ik.ur5.forward_kinematics(*row) for row in q]
        solve = ur_analytic_ik.ur5.inverse_kinematics
        results["ur_analytic_ik inverse_kinematics (one call per pose)"] = (
            median_seconds(lambda: [solve(t) for t in theirs]),
            sum(len(solve(t)) for t in theirs),
        )
    except ImportError:
        print("ur_analytic_ik not installed: pip install ur-analytic-ik")

    try:
        from eaik.IK_DH import DhRobot

        bot = DhRobot(UR5_ALPHA, UR5_A, UR5_D)
        theirs = [bot.fwdKin(row) for row in q]
        results["EAIK IK_batched (4 threads, its default)"] = (
            median_seconds(lambda: bot.IK_batched(theirs)),
            # Exact solutions only: EAIK also returns least-squares ones for poses out of reach.
            sum(int((~np.asarray(s.is_LS, dtype=bool)).sum()) for s in bot.IK_batched(theirs)),
        )
    except ImportError:
        print("eaik not installed: pip install eaik")

    base = results["dqk Robot.ik (batch, all cores)"][0]
    print(f"{n} UR5 poses, median of 5 runs")
    for name, (seconds, found) in results.items():
        count = "" if found is None else f", {found} solutions"
        print(f"  {name}: {seconds * 1e9 / n:.0f} ns/pose{count}, {seconds / base:.2f}x dqk batch")


if __name__ == "__main__":
    main()
