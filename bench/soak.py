"""False alarms of the change test (issue 26) over long simulated driving: hours of random
manoeuvres, each hour its own drive, seed and misalignment, nothing changed in service. Every
mounting change or solution jump the runner counts is a false alarm.

  .venv/bin/python bench/soak.py [--hours 24] [--jobs 2] [--work DIR] [--scalar double]

Each hour: the paper drive's INSs (Table 1 grade), a misalignment of up to 0.5 deg per axis,
then segments drawn at random (cruise 10-90 s, turns of 20-180 deg either way, hills of 2-6 deg
up and back down, speed changes within 3-30 m/s, stops); simulated by twinalign-sim's engine,
run through build/twinalign-<scalar> (dcm, defaults). Prints one line per hour and the totals:
false alarms per hour. A benchmark (about 9 min per 24 h on these two cores), not a test;
tests/python/test_changes.py runs the short drives.
"""
import argparse
import copy
import json
import sys
import tempfile
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from twinalign import accuracy, scenario


def random_drive(base, hour, seed):
    rng = np.random.default_rng([seed, hour])
    doc = copy.deepcopy(base)
    doc["name"] = f"soak-h{hour}"
    doc["description"] = f"bench/soak.py hour {hour}: random manoeuvres"
    doc["misalignment_deg"] = {a: float(rng.uniform(-0.5, 0.5)) for a in ("dtheta", "dgamma", "dpsi")}
    doc["initial"]["heading_deg"] = float(rng.uniform(0, 360))
    segs = [{"type": "static", "duration_s": 10},
            {"type": "accelerate", "duration_s": 10, "speed_change_mps": 10.0}]
    t, v = 20.0, 10.0
    while t < 3600.0:
        kind = rng.choice(["cruise", "turn", "hill", "speed", "stop"], p=[0.35, 0.3, 0.15, 0.15, 0.05])
        if kind == "cruise":
            d = float(rng.uniform(10, 90))
            segs.append({"type": "cruise", "duration_s": round(d, 1)})
        elif kind == "turn":
            ang = float(rng.uniform(20, 180)) * rng.choice([-1, 1])
            d = max(abs(ang) / float(rng.uniform(5, 15)), 4.0)
            segs.append({"type": "turn", "duration_s": round(d, 1), "angle_deg": round(ang, 1)})
        elif kind == "hill":
            ang = float(rng.uniform(2, 6))
            up, hold = float(rng.uniform(3, 6)), float(rng.uniform(5, 30))
            segs += [{"type": "pitch", "duration_s": round(up, 1), "angle_deg": round(ang, 2)},
                     {"type": "cruise", "duration_s": round(hold, 1)},
                     {"type": "pitch", "duration_s": round(up, 1), "angle_deg": round(-ang, 2)}]
            d = 2 * up + hold
        elif kind == "speed":
            dv = float(rng.uniform(2, 10))
            if v + dv > 30 or (v - dv >= 3 and rng.random() < 0.5):
                segs.append({"type": "decelerate", "duration_s": round(dv / 1.5 + 1, 1),
                             "speed_change_mps": round(dv, 2)})
                v -= round(dv, 2)
            else:
                segs.append({"type": "accelerate", "duration_s": round(dv / 1.5 + 1, 1),
                             "speed_change_mps": round(dv, 2)})
                v += round(dv, 2)
            d = dv / 1.5 + 1
        else:   # a stop and a start again
            segs += [{"type": "decelerate", "duration_s": round(v / 2 + 1, 1), "speed_change_mps": v},
                     {"type": "static", "duration_s": 20},
                     {"type": "accelerate", "duration_s": 8, "speed_change_mps": 10.0}]
            d = v / 2 + 29
            v = 10.0
        t += d
    doc["segments"] = segs
    scenario.parse(doc)
    return doc


def one_hour(job):
    base, hour, seed, work, scalar = job
    doc = random_drive(base, hour, seed)
    d = accuracy.simulate_all(doc, [seed + hour], work, jobs=1)[0]
    est = accuracy.run_one(d, "dcm", scalar)
    mc, ij = est["mount_changes"], est["ins_jumps"]
    when = [float(est["t"][i]) for i in np.flatnonzero(np.diff(np.concatenate([[0], mc + ij])) > 0)]
    for f in d.glob("*.csv"):    # an hour of CSVs is 0.5 GB: keep the truth only
        f.unlink()
    return hour, int(mc[-1]), int(ij[-1]), when, float(est["t"][-1])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--hours", type=int, default=24)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--seed", type=int, default=1000)
    ap.add_argument("--scalar", default="double", choices=("double", "float"))
    ap.add_argument("--work", help="folder for the simulations (default a temp dir)")
    a = ap.parse_args(argv)
    base = json.loads(scenario.preset_text("paper"))
    work = Path(a.work or tempfile.mkdtemp(prefix="twinalign-soak-"))
    jobs = [(base, h, a.seed, work, a.scalar) for h in range(a.hours)]
    total_s, mounts, jumps = 0.0, 0, 0
    with ProcessPoolExecutor(max_workers=a.jobs) as ex:
        for hour, mc, ij, when, t_end in ex.map(one_hour, jobs):
            total_s += t_end
            mounts += mc
            jumps += ij
            print(f"hour {hour:3d}: {t_end:7.0f} s driven, mounting changes {mc}, jumps {ij}"
                  + (f" (at {', '.join(f'{w:.1f}' for w in when)} s)" if when else ""), flush=True)
    h = total_s / 3600
    print(f"soak: {h:.1f} h of random driving ({a.scalar}), false alarms: {mounts} mounting "
          f"changes ({mounts / h:.3f}/h), {jumps} solution jumps ({jumps / h:.3f}/h)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
