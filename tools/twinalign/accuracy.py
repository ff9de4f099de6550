"""twinalign-accuracy: Monte Carlo accuracy of the calibration on simulated drives.

For each seed: simulate (twinalign-sim's engine), run the C runner (build/twinalign-float and
build/twinalign-double) with each attitude model, and score the estimate CSV against the truth.
Reports per-axis RMS error over the seeds at given times, the time after which the error stays
within 5 and 1 arcsec, and the NEES (mean of (error / sigma)^2; 1 for a consistent filter).

--guided: per seed, the paper drive against a guided drive (twinalign/guided.py: a simulated
driver doing what the calibration's guidance asks): the time from which every angle stays within
1 arcsec of the truth with its sigma below 1 arcsec, the manoeuvres asked, and the guidance's
predicted seconds to converge against what then happened.
"""

import argparse
import json
import subprocess
import sys
import tempfile
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from . import estimate, scenario, sim, vendor

ROOT = Path(__file__).resolve().parents[2]
TIMES = (100.0, 200.0, 300.0, 600.0)


def runner(scalar):
    path = ROOT / "build" / f"twinalign-{scalar}"
    if not path.is_file():
        raise FileNotFoundError(f"{path} is missing: build first (tools/setup)")
    return path


def _simulate(job):
    doc, seed, out = job
    out = Path(out)
    if not (out / "truth.json").is_file():
        res = sim.simulate(scenario.parse(doc), seed=seed)
        sim.write_outputs(res, out)
    return str(out)


def simulate_all(doc, seeds, work, jobs=2):
    """Simulate every seed of the scenario document into work/seed-N (cached)."""
    name = doc.get("name", "scenario")
    todo = [(doc, s, str(Path(work) / f"{name}-seed{s}")) for s in seeds]
    if jobs > 1 and len(todo) > 1:
        with ProcessPoolExecutor(max_workers=jobs) as ex:
            return [Path(p) for p in ex.map(_simulate, todo)]
    return [Path(_simulate(j)) for j in todo]


# a second unit of a vendor sits here (bus.ins2_id_offset): clear of the first and in 11 bits
VENDOR_ID_OFFSET2 = {"twinalign": 0, "sbg": 0x200, "xsens": 0x200, "oxts": 0x100}


def capture_for(data_dir, profiles):
    """The seed's INS CSVs as the profiles' CAN capture (cached; the units' clocks and jitter
    drawn from the simulation's seed): (path, runner options)."""
    from . import ins2can
    off2 = VENDOR_ID_OFFSET2[profiles[1]]
    seed = int(json.loads((data_dir / "truth.json").read_text()).get("seed", 0))
    path = data_dir / f"capture-{profiles[0]}-{profiles[1]}.log"
    if not path.is_file():
        tmp = path.with_suffix(".tmp.log")
        ins2can.convert(data_dir / "ins1.csv", data_dir / "ins2.csv", tmp, profiles=profiles,
                        id_offsets=(0, off2), seed=seed)
        tmp.rename(path)
    opts = ["--set", f"bus.ins1_profile={profiles[0]}", "--set", f"bus.ins2_profile={profiles[1]}",
            "--set", f"bus.ins2_id_offset=0x{off2:X}"]
    if "oxts" in profiles:     # OxTS's 100 Hz
        opts += ["--set", "rate_hz=100"]
    return path, opts


def run_one(data_dir, model, scalar, extra=(), profiles=None):
    """The runner on a seed's CSVs, or (profiles given) on their capture in those profiles; the
    estimate's t from the start of the drive."""
    out = data_dir / f"est-{model}-{scalar}.csv"
    if profiles is None:
        cmd = [str(runner(scalar)), "--ins1", str(data_dir / "ins1.csv"), "--ins2",
               str(data_dir / "ins2.csv"), "--out", str(out), "--model", model, "-q", *extra]
    else:
        log, opts = capture_for(data_dir, profiles)
        cmd = [str(runner(scalar)), "--log", str(log), "--out", str(out), "--model", model, "-q",
               *opts, *extra]
    subprocess.run(cmd, check=True)
    est = estimate.read(out)
    if profiles is not None:   # GPS time of week: from the first row (the first 0.1 s output)
        est["t"] = est["t"] - est["t"][0] + 0.1
    return est


# 95 % band of the mean of N squared unit normals (chi-square(N) / N), N = seeds
# (Wilson-Hilferty: within 1 % of the exact quantiles from N = 10 on)
def nees_band(n, z=1.959964):
    c = 2.0 / (9.0 * n)
    return tuple((1.0 - c + s * z * np.sqrt(c)) ** 3 for s in (-1.0, 1.0))


def timing_score(runs, timings, when=600.0):
    """Time offset [ms] and lever arm [m] against the truth at `when`: error and sigma per seed.

    Empty if the estimate CSVs lack the columns (docs/conventions.md names them)."""
    if not runs or "time_offset_ms" not in runs[0]:
        return {}
    dt_e, dt_s, lev_e, lev_s = [], [], [], []
    for est, (dt_true_ms, lever_true) in zip(runs, timings):
        t = est["t"] - est["t"][0]
        k = int(np.argmin(np.abs(t - when)))
        dt_e.append(est["time_offset_ms"][k] - dt_true_ms)
        dt_s.append(est["sigma_time_offset_ms"][k])
        lev_e.append([est[f"lever_{a}_m"][k] - lever_true[i] for i, a in enumerate("xyz")])
        lev_s.append([est[f"sigma_lever_{a}_m"][k] for a in "xyz"])
    dt_e, dt_s, lev_e, lev_s = map(np.array, (dt_e, dt_s, lev_e, lev_s))
    out = {"when": when, "dt_err_ms": dt_e.tolist(), "dt_sigma_ms": dt_s.tolist(),
           "dt_rms_ms": float(np.sqrt(np.mean(dt_e**2))), "dt_max_ms": float(np.max(np.abs(dt_e))),
           "lever_rms_m": np.sqrt(np.mean(lev_e**2, axis=0)).tolist(),
           "lever_max_m": np.max(np.abs(lev_e), axis=0).tolist()}
    if np.all(dt_s > 0):
        out["dt_nees"] = float(np.mean((dt_e / dt_s) ** 2))
    if np.all(lev_s > 0):
        out["lever_nees"] = np.mean((lev_e / lev_s) ** 2, axis=0).tolist()
    return out


def score(runs, truth_list, times=TIMES, timings=None):
    """Aggregate metrics over seeds for one (model, scalar)."""
    errs, sigs, ts, flags = [], [], [], []
    for est, truth in zip(runs, truth_list):
        t, e, s = estimate.errors(est, truth)
        ts.append(t)
        errs.append(e)
        sigs.append(s)
        flags.append(int(est["converged"][-1]))
    out = {"rms": {}, "nees": {}, "settle5": [], "settle1": [], "final_flags": flags}
    # these drives have no change in service: a mounting change or a jump counted is a false alarm
    out["mount_changes"] = [int(est["mount_changes"][-1]) if "mount_changes" in est else 0
                            for est in runs]
    out["ins_jumps"] = [int(est["ins_jumps"][-1]) if "ins_jumps" in est else 0 for est in runs]
    for when in times:
        e = np.array([estimate.at_time(t, e, when) for t, e in zip(ts, errs)])
        s = np.array([estimate.at_time(t, s, when) for t, s in zip(ts, sigs)])
        out["rms"][when] = np.sqrt(np.nanmean(e**2, axis=0)).tolist()
        out["nees"][when] = np.nanmean((e / s) ** 2, axis=0).tolist()
    late = [np.mean((e[t >= 100] / s[t >= 100]) ** 2, axis=0) for t, e, s in zip(ts, errs, sigs)]
    out["nees_after_100s"] = np.mean(late, axis=0).tolist()
    out["settle5"] = np.array([estimate.settle_time(t, e, 5.0) for t, e in zip(ts, errs)]).tolist()
    out["settle1"] = np.array([estimate.settle_time(t, e, 1.0) for t, e in zip(ts, errs)]).tolist()
    out["sigma_final"] = np.mean([s[-1] for s in sigs], axis=0).tolist()
    out["nees_band"] = list(nees_band(len(runs)))
    if timings is not None:
        out["timing"] = timing_score(runs, timings)
    return out


def _capture_job(job):
    d, profiles = job
    capture_for(Path(d), profiles)


def evaluate(doc, seeds, models=("dcm", "paper"), scalars=("double", "float"), work=None, jobs=2,
             extra=(), profiles=None):
    """Simulate and run everything; return {(model, scalar): metrics}. extra: runner options."""
    work = Path(work or tempfile.mkdtemp(prefix="twinalign-acc-"))
    dirs = simulate_all(doc, seeds, work, jobs)
    truths = [estimate.truth_angles(d / "truth.json") for d in dirs]
    timings = []
    for d in dirs:
        tj = json.loads((d / "truth.json").read_text())
        timings.append((1e3 * float(tj.get("time_offset_s", 0.0)), list(tj.get("lever_arm_m", [0, 0, 0]))))
    if profiles is not None and jobs > 1:
        with ProcessPoolExecutor(max_workers=jobs) as ex:
            list(ex.map(_capture_job, [(str(d), tuple(profiles)) for d in dirs]))
    results = {}
    for model in models:
        for scalar in scalars:
            runs = [run_one(d, model, scalar, extra, profiles) for d in dirs]
            results[(model, scalar)] = score(runs, truths, timings=timings)
    return results


def fmt_table(results, title):
    lines = [title]
    hdr = "model  scalar |" + "".join(f"  RMS@{int(t):3d}s (th ga ps)   " for t in TIMES)
    lines.append(hdr)
    for (model, scalar), m in results.items():
        row = f"{model:6s} {scalar:6s} |"
        for t in TIMES:
            row += "  " + " ".join(f"{v:6.3f}" for v in m["rms"][t]) + "    "
        lines.append(row)
    lines.append("model  scalar | settle <5\" (worst seed, s)   settle <1\" (worst seed, s)   "
                 "NEES after 100 s (th ga ps)   final sigma")
    for (model, scalar), m in results.items():
        s5 = np.max(m["settle5"], axis=0)
        s1 = np.max(m["settle1"], axis=0)
        lines.append(f"{model:6s} {scalar:6s} | " + " ".join(f"{v:7.1f}" for v in s5) + "    "
                     + " ".join(f"{v:7.1f}" for v in s1) + "    "
                     + " ".join(f"{v:6.2f}" for v in m["nees_after_100s"]) + "    "
                     + " ".join(f"{v:6.3f}" for v in m["sigma_final"]))
    lo, hi = next(iter(results.values()))["nees_band"]
    lines.append(f"model  scalar | NEES at 600 s (th ga ps), 95 % band [{lo:.2f}, {hi:.2f}]")
    for (model, scalar), m in results.items():
        lines.append(f"{model:6s} {scalar:6s} | " + " ".join(f"{v:6.2f}" for v in m["nees"][600.0]))
    lines.append("model  scalar | false alarms (no change in these drives): runs that counted a "
                 "mounting change, a solution jump")
    for (model, scalar), m in results.items():
        n = len(m["mount_changes"])
        lines.append(f"{model:6s} {scalar:6s} | {sum(v > 0 for v in m['mount_changes'])} of {n}, "
                     f"{sum(v > 0 for v in m['ins_jumps'])} of {n}")
    if any(m.get("timing") for m in results.values()):
        lines.append("model  scalar | at 600 s: time offset err RMS / max [ms], NEES | "
                     "lever err RMS (x y z) / max [m], NEES")
        for (model, scalar), m in results.items():
            tm = m.get("timing") or {}
            if not tm:
                continue
            lines.append(f"{model:6s} {scalar:6s} | {tm['dt_rms_ms']:8.4f} {tm['dt_max_ms']:8.4f} "
                         f"{tm.get('dt_nees', float('nan')):6.2f} | "
                         + " ".join(f"{v:7.4f}" for v in tm["lever_rms_m"]) + "  "
                         + " ".join(f"{v:7.4f}" for v in tm["lever_max_m"]) + "  "
                         + " ".join(f"{v:5.2f}" for v in tm.get("lever_nees", [float("nan")] * 3)))
    return "\n".join(lines)


def time_to_1as(est, truth):
    """The first time from which every angle's error stays within 1 arcsec and its sigma is
    below 1 arcsec (inf if never)."""
    t, e, s = estimate.errors(est, truth)
    bad = np.nonzero(np.any((np.abs(e) > 1.0) | (s >= 1.0), axis=1))[0]
    if len(bad) == 0:
        return float(t[0])
    return float("inf") if bad[-1] == len(t) - 1 else float(t[bad[-1] + 1])


def _guided_job(job):
    from . import guided
    seed, work, scalar = job
    r = guided.guided_drive(runner(scalar), Path(work) / f"guided-seed{seed}", seed)
    est = estimate.read(r["dir"] / "est.csv")
    truth = estimate.truth_angles(r["dir"] / "truth.json")
    return {"seed": seed, "guided_1as_s": time_to_1as(est, truth), "done_s": r["done_s"],
            "asked": [(t, a) for t, a, _ in r["timeline"]],
            "eta": guided.eta_check(r["timeline"], r["dir"] / "est.csv")}


def evaluate_guided(seeds, work=None, jobs=2, scalar="double"):
    """Per seed: the paper drive's and the guided drive's time to 1 arcsec, the manoeuvres
    asked, the predicted against the actual seconds to converge."""
    work = Path(work or tempfile.mkdtemp(prefix="twinalign-guided-"))
    doc = json.loads(scenario.preset_text("paper"))
    dirs = simulate_all(doc, seeds, work, jobs)
    paper = [time_to_1as(run_one(d, "dcm", scalar), estimate.truth_angles(d / "truth.json"))
             for d in dirs]
    todo = [(s, str(work), scalar) for s in seeds]
    if jobs > 1 and len(todo) > 1:
        with ProcessPoolExecutor(max_workers=jobs) as ex:
            out = list(ex.map(_guided_job, todo))
    else:
        out = [_guided_job(j) for j in todo]
    for o, p in zip(out, paper):
        o["paper_1as_s"] = p
    return out


def fmt_guided(rows):
    lines = ["seed | paper drive: 1\" on every axis [s] | guided: 1\" [s], all converged [s] | "
             "manoeuvres asked (t: what)"]
    for r in rows:
        done = f"{r['done_s']:.0f}" if r["done_s"] is not None else "-"
        lines.append(f"{r['seed']:4d} | {r['paper_1as_s']:8.1f} | {r['guided_1as_s']:8.1f} {done:>5s} | "
                     + ", ".join(f"{t:.0f}: {a}" for t, a in r["asked"]))
    eta = [e for r in rows for e in r["eta"]]
    within = [e for e in eta if e[4] is not None and 0.5 <= e[4] / e[3] <= 2.0]
    lines.append(f"predicted seconds to converge an angle by the manoeuvre asked, against what "
                 f"then happened: {len(within)} of {len(eta)} within a factor of 2")
    for t, a, ax, pred, act in eta:
        lines.append(f"  t {t:5.0f} {a:10s} {ax:6s} predicted {pred:5.1f} s, took "
                     + ("never" if act is None else f"{act:5.1f} s"))
    shorter = sum(r["guided_1as_s"] < r["paper_1as_s"] for r in rows)
    lines.append(f"guided shorter than the paper drive on {shorter} of {len(rows)} seeds")
    return "\n".join(lines)


def large_misalignment_doc(base="paper", angles=(1.2, -2.5, 3.0)):
    doc = json.loads(scenario.preset_text(base))
    doc["name"] = f"{base}-large"
    doc["misalignment_deg"] = dict(zip(("dtheta", "dgamma", "dpsi"), angles))
    return doc


def main(argv=None):
    p = argparse.ArgumentParser(prog="twinalign-accuracy", description=__doc__.split(":", 1)[1].strip(),
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--seeds", type=int, default=10, help="number of seeds (default 10)")
    p.add_argument("--scenario", default="paper", help="preset or scenario file (default paper)")
    p.add_argument("--large", action="store_true", help="also 1.2, -2.5, 3.0 deg misalignments")
    p.add_argument("--work", type=Path, help="folder for the simulations (kept; default a temp dir)")
    p.add_argument("--json", type=Path, help="write the metrics here")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="a filter configuration key for every run (repeatable), e.g. fuse_every=1")
    p.add_argument("--profile", metavar="P1[,P2]",
                   help="run through CAN captures in these profiles (twinalign-ins2can: "
                        f"{', '.join(vendor.PROFILES)}; one name for both INSs) instead of the CSVs")
    p.add_argument("--guided", action="store_true",
                   help="the paper drive against a guided drive, per seed (and nothing else)")
    args = p.parse_args(argv)
    if args.guided:
        rows = evaluate_guided(list(range(1, args.seeds + 1)), work=args.work, jobs=args.jobs)
        print(fmt_guided(rows))
        if args.json:
            args.json.write_text(json.dumps(rows, indent=1, default=float))
        return 0
    profiles = None
    if args.profile:
        profiles = tuple(args.profile.split(","))
        profiles = profiles * 2 if len(profiles) == 1 else profiles
        if len(profiles) != 2 or any(x not in vendor.PROFILES for x in profiles):
            p.error(f"--profile: one or two of {', '.join(vendor.PROFILES)}")
    try:
        doc = scenario.document(args.scenario)
    except scenario.ScenarioError as e:
        print(f"twinalign-accuracy: error: {args.scenario}: {e}", file=sys.stderr)
        return 2
    seeds = list(range(1, args.seeds + 1))
    everything = {}
    extra = [x for kv in args.set for x in ("--set", kv)]
    res = evaluate(doc, seeds, work=args.work, jobs=args.jobs, extra=extra, profiles=profiles)
    via = f", through CAN profiles {profiles[0]}/{profiles[1]}" if profiles else ""
    print(fmt_table(res, f"{doc.get('name')}: {len(seeds)} seeds, misalignment "
                         f"{doc['misalignment_deg']} deg (arcsec){via}"))
    everything[doc.get("name", "scenario")] = res
    if args.large:
        big = large_misalignment_doc(args.scenario if args.scenario in scenario.PRESETS else "paper")
        res = evaluate(big, seeds, work=args.work, jobs=args.jobs, extra=extra, profiles=profiles)
        print()
        print(fmt_table(res, f"{big['name']}: misalignment {big['misalignment_deg']} deg"))
        everything[big["name"]] = res
    if args.json:
        flat = {name: {f"{m}-{s}": v for (m, s), v in r.items()} for name, r in everything.items()}
        args.json.write_text(json.dumps(flat, indent=1, default=float))
    return 0


if __name__ == "__main__":
    sys.exit(main())
