"""Benchmark: time to simulate the paper scenario for both INSs (target < 60 s, 2 cores).

Prints figures; it is not a test. Run: .venv/bin/python bench/sim_speed.py [--repeat N]
"""

import argparse
import tempfile
import time
from pathlib import Path

from twinalign import scenario, sim, trajectory


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--scenario", default="paper")
    args = ap.parse_args()
    sc = scenario.load(args.scenario)
    print(f"scenario {sc.name}: {sc.profile.duration:.0f} s, IMU {sc.imu_rate_hz:g} Hz, "
          f"output {sc.output_rate_hz:g} Hz, two INSs")
    best = {}
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        trajectory.generate(sc.profile, sc.imu_rate_hz)
        t1 = time.perf_counter()
        res = sim.simulate(sc, seed=1)
        t2 = time.perf_counter()
        with tempfile.TemporaryDirectory() as d:
            sim.write_outputs(res, Path(d))
        t3 = time.perf_counter()
        for k, v in (("truth + increments", t1 - t0), ("simulate both INSs (all of it)", t2 - t1),
                     ("write CSVs + truth.json", t3 - t2), ("total", t3 - t1)):
            best[k] = min(best.get(k, v), v)
    for k, v in best.items():
        print(f"  {k:32s} {v:7.2f} s  (best of {args.repeat})")
    print(f"simulate + write: {best['total']:.1f} s against the 60 s target")


if __name__ == "__main__":
    main()
