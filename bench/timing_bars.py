"""The time-offset and lever-arm bars (issue 12), measured over seeds of simulated drives.

For each case: simulate (cached under --work), run build/twinalign-{double,float} (dcm model,
default configuration unless the case says otherwise), score against the truth. Prints per case
the per-axis RMS of the misalignment error at 600 s, its NEES against the 95 % band, the time
offset and lever arm errors, and the bar each case is held to (PASS / FAIL).

Usage: .venv/bin/python bench/timing_bars.py [--seeds 10] [--work DIR] [--jobs 2] [--only NAME]
"""

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))

from twinalign import accuracy, estimate, scenario  # noqa: E402

OFF = ("--set", "time_offset_sigma_ms=0", "--set", "lever_sigma_m=0")
LEVER = [1.0, 2.0, 0.6]                      # 2.32 m


def doc(base, name, **kw):
    d = json.loads(scenario.preset_text(base))
    d["name"] = name
    d.update(kw)
    return d


def known_lever(r):
    return ("--set", f"lever_x_m={r[0]}", "--set", f"lever_y_m={r[1]}", "--set", f"lever_z_m={r[2]}",
            "--set", "lever_sigma_m=0")


# name, scenario document, runner options, what it is held to
CASES = [
    ("paper", doc("paper", "bars-paper"), (), "reference: no offset, no lever arm"),
    ("dt+2ms", doc("paper", "bars-dt2", time_offset_s=0.002), (), "<= 0.3 arcsec, dt within 0.1 ms"),
    ("dt+15ms", doc("paper", "bars-dt15", time_offset_s=0.015), (), "<= 0.3 arcsec, dt within 0.1 ms"),
    ("dt-40ms", doc("paper", "bars-dtm40", time_offset_s=-0.040), (), "<= 0.3 arcsec, dt within 0.1 ms (coarse search)"),
    ("dt+300ms", doc("paper", "bars-dt300", time_offset_s=0.300), (), "<= 0.3 arcsec, dt within 0.1 ms (coarse search)"),
    ("lever", doc("paper", "bars-lever", lever_arm_m=LEVER), (), "<= 0.3 arcsec, lever within 5 cm"),
    ("lever-known", doc("paper", "bars-lever", lever_arm_m=LEVER),
     ("--set", "time_offset_sigma_ms=0") + known_lever(LEVER), "as accurate as no lever arm"),
    ("no-lever-known", doc("paper", "bars-paper"), ("--set", "time_offset_sigma_ms=0", "--set", "lever_sigma_m=0"),
     "the reference for lever-known"),
    ("installed", doc("installed", "bars-installed"), (), "<= 0.3 arcsec, dt within 0.1 ms, lever within 5 cm"),
    ("straight", doc("straight", "bars-straight"), (), "unobservable dt/lever: flagged, no worse than off"),
    ("straight-off", doc("straight", "bars-straight"), OFF, "the reference for straight"),
    ("level", doc("level", "bars-level"), (), "unobservable dt/lever: flagged, no worse than off"),
    ("level-off", doc("level", "bars-level"), OFF, "the reference for level"),
]


def final_flags(work, d, seeds, opts):
    """conv_time, conv_lever, time_unaligned and the converged bits of the last row, per seed."""
    out = []
    for s in seeds:
        data = Path(work) / f"{d['name']}-seed{s}"
        est = accuracy.run_one(data, "dcm", "double", opts)
        out.append({k: int(est[k][-1]) for k in ("conv_time", "conv_lever", "time_unaligned", "converged")})
    return out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--seeds", type=int, default=10)
    p.add_argument("--work", type=Path, default=Path("/tmp/twinalign-bars"))
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--only", action="append", default=[])
    args = p.parse_args(argv)
    seeds = list(range(1, args.seeds + 1))
    rms600 = {}
    failed = []
    for name, d, opts, bar in CASES:
        if args.only and name not in args.only:
            continue
        res = accuracy.evaluate(d, seeds, models=("dcm",), work=args.work, jobs=args.jobs, extra=list(opts))
        lo, hi = res[("dcm", "double")]["nees_band"]
        print(f"== {name}: {bar}  [{len(seeds)} seeds, runner {' '.join(opts) or 'defaults'}]")
        for (model, scalar), m in res.items():
            r = m["rms"][600.0]
            nees = m["nees"][600.0]
            tm = m.get("timing") or {}
            line = (f"  {scalar:6s} RMS@600s {r[0]:.3f} {r[1]:.3f} {r[2]:.3f}  RMS@200s "
                    + " ".join(f"{v:.3f}" for v in m["rms"][200.0])
                    + f"  NEES {nees[0]:.2f} {nees[1]:.2f} {nees[2]:.2f} (band {lo:.2f}-{hi:.2f})")
            if tm:
                line += (f"  dt err max {tm['dt_max_ms']:.4f} ms"
                         + (f" NEES {tm['dt_nees']:.2f}" if "dt_nees" in tm else "")
                         + "  lever err max " + " ".join(f"{v:.4f}" for v in tm["lever_max_m"]) + " m")
            print(line)
            rms600[(name, scalar)] = r
            if name in ("dt+2ms", "dt+15ms", "dt-40ms", "dt+300ms", "lever", "installed"):
                ok = max(r) <= 0.3 and all(lo <= v <= hi for v in nees)
                if name.startswith("dt") or name == "installed":
                    ok = ok and tm.get("dt_max_ms", 1e9) <= 0.1
                if name in ("lever", "installed"):
                    ok = ok and max(tm.get("lever_max_m", [1e9])) <= 0.05
                print(f"  {scalar:6s} bar: {'PASS' if ok else 'FAIL'}")
                if not ok:
                    failed.append((name, scalar))
        if name in ("straight", "level"):
            flags = final_flags(args.work, d, seeds, opts)
            n_unconv = sum(1 for f in flags if not f["conv_time"] or not f["conv_lever"])
            print(f"  final flags over seeds: {n_unconv}/{len(flags)} with the time offset or lever arm "
                  f"not converged; time_unaligned on {sum(f['time_unaligned'] for f in flags)}")
    for name in ("lever-known", "straight", "level"):
        ref = {"lever-known": "no-lever-known", "straight": "straight-off", "level": "level-off"}[name]
        for scalar in ("double", "float"):
            if (name, scalar) in rms600 and (ref, scalar) in rms600:
                a, b = np.array(rms600[(name, scalar)]), np.array(rms600[(ref, scalar)])
                ok = bool(np.all(a <= 1.1 * b + 0.01))
                print(f"{name} vs {ref} ({scalar}): RMS@600s " + " ".join(f"{x:.3f}" for x in a) + " vs "
                      + " ".join(f"{x:.3f}" for x in b) + f": {'PASS' if ok else 'FAIL'} (within 1.1x + 0.01\")")
                if not ok:
                    failed.append((name, scalar))
    print("bars failed:", ", ".join(f"{n} ({s})" for n, s in failed) if failed else "none")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
