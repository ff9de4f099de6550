"""twinalign-change-accuracy: how the calibration notices changes in service, over seeds.

Each case is the paper drive (or --scenario) with one event (scenario `events`, docs/scenarios.md)
at --at seconds: INS2's mounting turned, INS2 moved (lever arm), or an INS's solution jumped.
For each seed and case: simulate, run the C runner (double, dcm model), and score the estimate
CSV against the truth in force at each time (truth.json's misalignment_changes and
lever_arm_changes):
  found     seeds whose run counted a mounting change (mount_changes), and the latency from the
            event to the first row counting it; for a solution jump or no event, any count is a
            false alarm;
  error     per axis at the end of the drive against the new truth: max |error| over the seeds
            [arcsec], NEES (mean (error / sigma)^2), lever arm max |error| [m];
  old       rows after the change was counted that read converged within 3 arcsec of the old
            mounting on a changed axis (must be none).
  within    max |error| over the seeds --within seconds after the event (against the truth
            then in force) [arcsec].
A scenario with a `transfer` section (car_swing, ...) runs transfer alignment: the slave IMU's
mounting turned, or INS1's solution jumped (default --at 50 s).
"""

import argparse
import json
import subprocess
import sys
import tempfile
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from . import estimate, events, scenario
from .accuracy import _simulate as accuracy_simulate
from .accuracy import nees_band, runner

# (name, event document without t_s, kind): the bars
CASES = (
    ("none", None, "none"),
    ("mount 108/-72/360", {"type": "mount_step", "step_arcsec": [108, -72, 360]}, "mount"),
    ("mount 60/60/60", {"type": "mount_step", "step_arcsec": [60, 60, 60]}, "mount"),
    ("mount psi 30", {"type": "mount_step", "step_arcsec": [0, 0, 30]}, "mount"),
    ("lever 0.5 m", {"type": "lever_step", "step_m": [0.5, 0, 0]}, "mount"),
    ("INS2 heading 0.1 deg", {"type": "ins_jump", "ins": 2, "att_arcsec": [0, 0, 360]}, "jump"),
    ("INS2 tilt 60/-40", {"type": "ins_jump", "ins": 2, "att_arcsec": [60, -40, 0]}, "jump"),
    ("INS2 velocity 0.1", {"type": "ins_jump", "ins": 2, "vel_mps": [0.1, 0, 0]}, "jump"),
    ("INS2 position 1 m", {"type": "ins_jump", "ins": 2, "pos_m": [1, 0, 0]}, "jump"),
    ("INS1 heading 0.1 deg", {"type": "ins_jump", "ins": 1, "att_arcsec": [0, 0, 360]}, "jump"),
)
# transfer alignment: the slave is a raw IMU (no solution of its own to jump)
TX_CASES = (
    ("none", None, "none"),
    ("slave yaw 0.5 deg", {"type": "mount_step", "step_arcsec": [0, 0, 1800]}, "mount"),
    ("slave 300/-300/600", {"type": "mount_step", "step_arcsec": [300, -300, 600]}, "mount"),
    ("INS1 heading 0.1 deg", {"type": "ins_jump", "ins": 1, "att_arcsec": [0, 0, 360]}, "jump"),
    ("INS1 tilt 60/-40", {"type": "ins_jump", "ins": 1, "att_arcsec": [60, -40, 0]}, "jump"),
    ("INS1 velocity 0.1", {"type": "ins_jump", "ins": 1, "vel_mps": [0.1, 0, 0]}, "jump"),
)


def case_doc(base, case, at):
    doc = dict(base)
    name, ev, _kind = case
    doc["name"] = f"{base.get('name', 'scenario')}-" + "".join(c if c.isalnum() else "_" for c in name)
    if ev is not None:
        doc["events"] = list(base.get("events", [])) + [dict(ev, t_s=at)]
    return doc


def run(data_dir, extra=(), transfer=False):
    out = data_dir / "est-change.csv"
    unit = ["--imu2", str(data_dir / "imu2.csv")] if transfer else ["--ins2", str(data_dir / "ins2.csv")]
    subprocess.run([str(runner("double")), "--ins1", str(data_dir / "ins1.csv"), *unit,
                    "--out", str(out), "-q", *extra], check=True)
    return estimate.read(out)


def simulate(job):
    doc = job[0]
    if "transfer" in doc:
        from .transfer_accuracy import _simulate as transfer_simulate
        return transfer_simulate(job)
    return accuracy_simulate(job)


def score_case(runs, truths, kind, at, within=60.0):
    found, latency, err, sig, lev, old_conv, jumps, soon = [], [], [], [], [], 0, [], []
    for est, tj in zip(runs, truths):
        t = est["t"]
        m, r = events.truth_series(tj, t)
        e = np.column_stack([est[f"{a}_arcsec"] for a in estimate.AXES]) - m
        s = np.column_stack([est[f"sigma_{a}_arcsec"] for a in estimate.AXES])
        soon.append(e[max(0, int(np.searchsorted(t, at + within, side="right")) - 1)])
        err.append(e[-1])
        sig.append(s[-1])
        lev.append(np.array([est[f"lever_{a}_m"][-1] for a in "xyz"]) - r[-1])
        mc = est["mount_changes"]
        jumps.append(int(est["ins_jumps"][-1]))
        found.append(int(mc[-1]))
        k = np.nonzero(mc > 0)[0]
        latency.append(float(t[k[0]] - at) if len(k) else np.nan)
        if len(k) and kind == "mount":
            before, _ = events.truth_series(tj, np.array([at - 1e-3]))
            changed = np.abs(m[-1] - before[0]) > 1.0
            est_a = np.column_stack([est[f"{a}_arcsec"] for a in estimate.AXES])
            conv = np.column_stack([(est["converged"].astype(int) >> i) & 1 for i in range(3)]) > 0
            near_old = (np.abs(est_a - before[0]) < 3.0) & conv & changed[None, :]
            old_conv += int(np.any(near_old[k[0]:], axis=1).sum())
    err, sig, lev = np.array(err), np.array(sig), np.array(lev)
    return {"found": found, "latency_s": latency, "err_final": err.tolist(),
            "max_err": np.max(np.abs(err), axis=0).tolist(),
            "nees": np.mean((err / sig) ** 2, axis=0).tolist(),
            "lever_max_err_m": np.max(np.abs(lev), axis=0).tolist(), "old_converged_rows": old_conv,
            "ins_jumps": jumps, "within_s": within,
            "max_err_within": np.max(np.abs(np.array(soon)), axis=0).tolist()}


def evaluate(base, seeds, at, work, jobs=2, cases=CASES, extra=(), within=60.0):
    jobs_list, where = [], {}
    for case in cases:
        doc = case_doc(base, case, at)
        scenario.parse(doc)     # a bad case fails before anything runs
        for s in seeds:
            d = Path(work) / f"{doc['name']}-seed{s}"
            jobs_list.append((doc, s, str(d)))
            where.setdefault(case[0], []).append(d)
    if jobs > 1:
        with ProcessPoolExecutor(max_workers=jobs) as ex:
            list(ex.map(simulate, jobs_list))
    else:
        for j in jobs_list:
            simulate(j)
    out = {}
    for name, ev, kind in cases:
        dirs = where[name]
        runs = [run(d, extra, "transfer" in base) for d in dirs]
        truths = [json.loads((d / "truth.json").read_text()) for d in dirs]
        out[name] = dict(score_case(runs, truths, kind, at, within), kind=kind)
    return out


def fmt(results, n, at, title):
    lo, hi = nees_band(n)
    lines = [title, f"{'case':22s} | found (of {n})  latency med/max [s] | max |err| at end "
             f"(th ga ps) [\"] | NEES, band [{lo:.2f}, {hi:.2f}] | lever max err [m] | "
             f"converged on old | jumps counted | max |err| {next(iter(results.values()))['within_s']:g} s "
             "after (th ga ps) [\"]"]
    for name, m in results.items():
        lat = np.array(m["latency_s"], dtype=float)
        ok = lat[np.isfinite(lat)]
        latency = f"{np.median(ok):6.1f} {np.max(ok):6.1f}" if len(ok) else "     -      -"
        flag = "" if (m["kind"] == "mount") == (sum(x > 0 for x in m["found"]) == n) else "  <-"
        lines.append(f"{name:22s} | {sum(x > 0 for x in m['found']):5d}{flag:3s}  {latency:>20s}"
                     f"   | " + " ".join(f"{v:6.3f}" for v in m["max_err"]) + "  | "
                     + " ".join(f"{v:5.2f}" for v in m["nees"]) + "          | "
                     + " ".join(f"{v:6.3f}" for v in m["lever_max_err_m"]) + " | "
                     f"{m['old_converged_rows']:5d}           | {sum(m['ins_jumps']):3d}           | "
                     + " ".join(f"{v:6.1f}" for v in m["max_err_within"]))
    return "\n".join(lines)


def main(argv=None):
    p = argparse.ArgumentParser(prog="twinalign-change-accuracy",
                                description=__doc__.split(":", 1)[1].strip(),
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--seeds", type=int, default=10, help="number of seeds (default 10)")
    p.add_argument("--scenario", default="paper", help="preset or scenario file (default paper)")
    p.add_argument("--at", type=float, help="time of each event [s] (default 300; transfer 50)")
    p.add_argument("--within", type=float, default=60.0,
                   help="also the error this long after the event [s] (default 60)")
    p.add_argument("--case", action="append", default=[], metavar="NAME",
                   help="only this case (repeatable; default all): "
                   + "; ".join(c[0] for c in CASES) + "; transfer: "
                   + "; ".join(c[0] for c in TX_CASES))
    p.add_argument("--work", type=Path, help="folder for the simulations (kept; default a temp dir)")
    p.add_argument("--json", type=Path, help="write the metrics here")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="a filter configuration key for every run (repeatable)")
    args = p.parse_args(argv)
    if args.seeds < 1:
        p.error("--seeds must be >= 1")
    try:
        base = scenario.document(args.scenario)
    except scenario.ScenarioError as e:
        print(f"twinalign-change-accuracy: error: {args.scenario}: {e}", file=sys.stderr)
        return 2
    cases = TX_CASES if "transfer" in base else CASES
    if args.case:
        unknown = [c for c in args.case if c not in [k[0] for k in cases]]
        if unknown:
            p.error(f"--case: unknown {unknown[0]!r} for this scenario")
        cases = [c for c in cases if c[0] in args.case]
    if args.at is None:
        args.at = 50.0 if "transfer" in base else 300.0
    work = args.work or Path(tempfile.mkdtemp(prefix="twinalign-change-"))
    seeds = list(range(1, args.seeds + 1))
    extra = [x for kv in args.set for x in ("--set", kv)]
    try:
        res = evaluate(base, seeds, args.at, work, args.jobs, cases, extra, args.within)
    except scenario.ScenarioError as e:
        print(f"twinalign-change-accuracy: error: {e}", file=sys.stderr)
        return 2
    print(fmt(res, len(seeds), args.at, f"{base.get('name')}: {len(seeds)} seeds, each event at "
              f"{args.at:g} s; errors against the truth in force at the end"))
    if args.json:
        args.json.write_text(json.dumps(res, indent=1, default=float))
    return 0


if __name__ == "__main__":
    sys.exit(main())
