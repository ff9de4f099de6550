"""twinalign-transfer-accuracy: Monte Carlo accuracy of transfer alignment (INS2 a raw IMU).

For each seed: simulate the scenario's master INS and slave IMU (twinalign-sim's engine, a
scenario with a transfer section), run build/twinalign-double and build/twinalign-float with
--ins1 ins1.csv --imu2 imu2.csv, and score the estimates against the truth: the misalignment's
error per axis at given times (worst and RMS over the seeds), the NEES at the end (mean of
(error / sigma)^2 over the seeds, with its 95 % band), the gyro and accelerometer biases'
errors in sigmas (the truth: the drawn constants), the time offset's and the converged flags.
The misalignment's error is the rotation between the estimate and the truth about b1's axes
(what the sigmas are of), so that a slave in any orientation (--turn) is scored alike.
"""

import argparse
import copy
import json
import subprocess
import sys
import tempfile
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from . import estimate, scenario, transfer_sim
from .accuracy import ROOT, nees_band, runner
from .rotation import dcm_to_misalignment, dcm_to_rotvec, misalignment_to_dcm, quat_to_dcm

# --turn's named orientations of the slave, as C_turn (b2 turned by it from the scenario's)
TURNS = {"yaw90": (0.0, 0.0, 90.0), "roll180": (0.0, 180.0, 0.0), "pitch90": (90.0, 0.0, 0.0)}
ARCSEC = 180.0 / np.pi * 3600.0

TIMES = (30.0, 60.0, 100.0)
G0 = 9.80665


def _simulate(job):
    doc, seed, out = job
    out = Path(out)
    if not (out / "truth.json").is_file():
        transfer_sim.write_outputs(transfer_sim.simulate(scenario.parse(doc), seed=seed), out)
    return str(out)


def turned(doc, turn, seed):
    """doc with the slave turned: C_b2^b1 = C_turn C_mis; turn one of TURNS, "random" (uniform
    over the sphere, drawn per seed) or None (as it is)."""
    if turn is None:
        return doc
    if turn == "random":
        q = np.random.default_rng([7, seed]).normal(size=4)
        c_turn = quat_to_dcm(q / np.linalg.norm(q))
    else:
        c_turn = misalignment_to_dcm(*np.radians(TURNS[turn]))
    m = doc["misalignment_deg"]
    c = c_turn @ misalignment_to_dcm(*np.radians([m["dtheta"], m["dgamma"], m["dpsi"]]))
    doc = copy.deepcopy(doc)
    doc["misalignment_deg"] = dict(zip(("dtheta", "dgamma", "dpsi"),
                                       (float(v) for v in np.degrees(dcm_to_misalignment(c)))))
    return doc


def simulate_all(doc, seeds, work, jobs=2, turn=None):
    tag = f"{doc.get('name', 'scenario')}-{doc['transfer']['master_rate_hz']:g}hz-" \
          f"{doc['transfer']['master_latency_s'] * 1e3:g}ms" + (f"-{turn}" if turn else "")
    todo = [(turned(doc, turn, s), s, str(Path(work) / f"{tag}-seed{s}")) for s in seeds]
    if jobs > 1 and len(todo) > 1:
        with ProcessPoolExecutor(max_workers=jobs) as ex:
            return [Path(p) for p in ex.map(_simulate, todo)]
    return [Path(_simulate(j)) for j in todo]


def run_one(d, scalar, extra=()):
    out = d / f"est-tx-{scalar}.csv"
    subprocess.run([str(runner(scalar)), "--ins1", str(d / "ins1.csv"), "--imu2",
                    str(d / "imu2.csv"), "--out", str(out), "--rate", "0", "-q", *extra],
                   check=True)
    return estimate.read(out)


def at(est, t):
    """Index of the last row at or before t."""
    return max(0, int(np.searchsorted(est["t"], t, side="right")) - 1)


def rotation_error(est, truth_doc):
    """Per row, the rotation vector [arcsec] from the estimate's C_b2^b1 to the truth's, in b1
    (mu = log(C_true C_est^T): the filter's misalignment error, whose sigmas the rows report)."""
    c_true = misalignment_to_dcm(*(np.array([truth_doc["misalignment_arcsec"][a]
                                             for a in estimate.AXES]) / ARCSEC))
    ang = np.column_stack([est[f"{a}_arcsec"] for a in estimate.AXES]) / ARCSEC
    return np.array([dcm_to_rotvec(c_true @ misalignment_to_dcm(*a).T) for a in ang]) * ARCSEC


def score_seed(est, truth_doc, times=TIMES):
    sig = np.column_stack([est[f"sigma_{a}_arcsec"] for a in estimate.AXES])
    err = rotation_error(est, truth_doc)
    e = truth_doc["ins2"]["imu_errors"]
    bg_true = np.array(e["gyro_bias_dph"])
    ba_true = np.array(e["accel_bias_ug"]) / 1000.0
    bg = np.array([est[f"bg_{k}_dph"][-1] for k in "xyz"])
    sbg = np.array([est[f"sigma_bg_{k}_dph"][-1] for k in "xyz"])
    ba = np.array([est[f"ba_{k}_mg"][-1] for k in "xyz"])
    sba = np.array([est[f"sigma_ba_{k}_mg"][-1] for k in "xyz"])
    # the gyro's Gauss-Markov part is in the truth too: its sigma widens what bg may be off by
    gm = float(e.get("gyro_gm_sigma_dph", 0.0))
    dt_err = est["time_offset_ms"][-1] - truth_doc["time_offset_s"] * 1e3
    return {
        "err": {t: err[at(est, t)] for t in times},
        "sigma": {t: sig[at(est, t)] for t in times},
        "conv": int(est["converged"][-1]),
        "z_bg": (bg - bg_true) / np.sqrt(sbg ** 2 + gm ** 2),
        "z_ba": (ba - ba_true) / sba,
        "dt_err_ms": dt_err,
        "z_dt": dt_err / max(est["sigma_time_offset_ms"][-1], 1e-9),
        "healthy": int(est["healthy"][-1]),
        # no change in these drives: any count is a false alarm
        "mount_changes": int(est["mount_changes"][-1]) if "mount_changes" in est else 0,
        "ins_jumps": int(est["ins_jumps"][-1]) if "ins_jumps" in est else 0,
        "unoriented": int(est["unoriented"][-1]) if "unoriented" in est else 0,
        # the first row with an axis converged: its error then, in its sigmas
        "z_first_conv": _z_first_conv(est, err, sig),
    }


def _z_first_conv(est, err, sig):
    conv = np.asarray(est["converged"]).astype(int)
    z = []
    for k in range(3):
        rows = np.nonzero(conv & (1 << k))[0]
        z.append(float(abs(err[rows[0], k] / sig[rows[0], k])) if len(rows) else 0.0)
    return z


def evaluate(doc, seeds, scalars=("double", "float"), work=None, jobs=2, extra=(), turn=None):
    work = Path(work or tempfile.mkdtemp(prefix="twinalign-tx-"))
    dirs = simulate_all(doc, seeds, work, jobs, turn)
    out = {}
    for scalar in scalars:
        runs = []
        for d in dirs:
            truth_doc = json.loads((d / "truth.json").read_text())
            runs.append(score_seed(run_one(d, scalar, extra), truth_doc))
        out[scalar] = runs
    return out


def summary(runs, times=TIMES):
    n = len(runs)
    lo, hi = nees_band(n)
    t_end = times[-1]
    res = {"seeds": n, "nees_band": [lo, hi]}
    for t in times:
        e = np.array([r["err"][t] for r in runs])
        res[f"worst_{t:g}"] = np.abs(e).max(axis=0).tolist()
        res[f"rms_{t:g}"] = np.sqrt((e ** 2).mean(axis=0)).tolist()
    e = np.array([r["err"][t_end] for r in runs])
    s = np.array([r["sigma"][t_end] for r in runs])
    res["nees_end"] = ((e / s) ** 2).mean(axis=0).tolist()
    res["worst_z_end"] = np.abs(e / s).max(axis=0).tolist()
    res["mean_sigma_end"] = s.mean(axis=0).tolist()
    res["worst_z_bg"] = float(np.abs([r["z_bg"] for r in runs]).max())
    res["worst_z_ba"] = float(np.abs([r["z_ba"] for r in runs]).max())
    res["dt_err_rms_ms"] = float(np.sqrt(np.mean([r["dt_err_ms"] ** 2 for r in runs])))
    res["converged_all"] = [int(all(r["conv"] & (1 << k) for r in runs)) for k in range(3)]
    res["converged_any"] = [int(any(r["conv"] & (1 << k) for r in runs)) for k in range(3)]
    res["healthy"] = int(all(r["healthy"] for r in runs))
    res["false_mount_changes"] = sum(r["mount_changes"] > 0 for r in runs)
    res["false_ins_jumps"] = sum(r["ins_jumps"] > 0 for r in runs)
    res["unoriented"] = sum(r["unoriented"] for r in runs)
    res["worst_z_first_conv"] = np.max([r["z_first_conv"] for r in runs], axis=0).tolist()
    return res


def fmt(name, doc, results, times=TIMES):
    tr = doc["transfer"]
    lines = [f"{name}: {results[next(iter(results))]['seeds']} seeds, master {tr['master_rate_hz']:g} Hz "
             f"{tr['master_latency_s'] * 1e3:g} ms late, IMU {tr.get('imu2_rate_hz', 100):g} Hz "
             "(arcsec: dtheta dgamma dpsi)"]
    for scalar, s in results.items():
        lines.append(f"{scalar}:")
        for t in times:
            lines.append(f"  at {t:5.0f} s  worst {' '.join(f'{v:7.2f}' for v in s[f'worst_{t:g}'])}   "
                         f"RMS {' '.join(f'{v:7.2f}' for v in s[f'rms_{t:g}'])}")
        lo, hi = s["nees_band"]
        lines.append(f"  end: NEES {' '.join(f'{v:.2f}' for v in s['nees_end'])} (95 % band "
                     f"[{lo:.2f}, {hi:.2f}]), worst |err|/sigma {' '.join(f'{v:.2f}' for v in s['worst_z_end'])}, "
                     f"mean sigma {' '.join(f'{v:.1f}' for v in s['mean_sigma_end'])}")
        lines.append(f"  biases: worst |err|/sigma gyro {s['worst_z_bg']:.2f}, accel {s['worst_z_ba']:.2f}; "
                     f"time offset error RMS {s['dt_err_rms_ms']:.3f} ms; converged on every seed "
                     f"{s['converged_all']}, on some {s['converged_any']}; healthy {s['healthy']}")
        lines.append(f"  false alarms (no change in these drives): a mounting change on "
                     f"{s['false_mount_changes']} of {s['seeds']} seeds, a jump on "
                     f"{s['false_ins_jumps']} of {s['seeds']}")
        lines.append(f"  orientation not found on {s['unoriented']} of {s['seeds']} seeds; "
                     f"worst |err|/sigma at an axis's first converged row "
                     f"{' '.join(f'{v:.2f}' for v in s['worst_z_first_conv'])}")
    return "\n".join(lines)


def scenario_doc(name, master_rate=None, latency=None):
    doc = scenario.load_document(name) if Path(name).is_file() else json.loads(scenario.preset_text(name))
    doc = copy.deepcopy(doc)
    if "transfer" not in doc:
        raise scenario.ScenarioError("transfer", "the scenario has no transfer section")
    if master_rate is not None:
        doc["transfer"]["master_rate_hz"] = master_rate
    if latency is not None:
        doc["transfer"]["master_latency_s"] = latency
    scenario.parse(doc)     # validated here: errors name the field
    return doc


def main(argv=None):
    p = argparse.ArgumentParser(prog="twinalign-transfer-accuracy", description=__doc__.split("\n")[0])
    p.add_argument("--scenario", default="car_swing", help="preset or file with a transfer "
                   "section (default car_swing; also car_straight, aircraft, drone)")
    p.add_argument("--seeds", type=int, default=10)
    p.add_argument("--master-rate-hz", type=float, help="override transfer.master_rate_hz")
    p.add_argument("--latency-s", type=float, help="override transfer.master_latency_s")
    p.add_argument("--work", help="folder for the simulations (kept; default a temp dir)")
    p.add_argument("--json", help="write the figures here")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="a configuration key for every run (e.g. tx.lever_sigma_m=0)")
    p.add_argument("--turn", choices=sorted(TURNS) + ["random"],
                   help="the slave turned on top of the scenario's misalignment: yaw90, roll180 "
                        "(upside down), pitch90, or random (uniform over the sphere, per seed)")
    a = p.parse_args(argv)
    if a.seeds < 1:
        p.error("--seeds must be >= 1")
    try:
        doc = scenario_doc(a.scenario, a.master_rate_hz, a.latency_s)
    except (scenario.ScenarioError, OSError) as e:
        print(f"twinalign-transfer-accuracy: {e}", file=sys.stderr)
        return 2
    extra = [x for kv in a.set for x in ("--set", kv)]
    runs = evaluate(doc, range(1, a.seeds + 1), work=a.work, jobs=a.jobs, extra=extra, turn=a.turn)
    res = {k: summary(v) for k, v in runs.items()}
    print(fmt(doc.get("name", a.scenario) + (f", slave turned {a.turn}" if a.turn else ""), doc, res))
    if a.json:
        Path(a.json).write_text(json.dumps(res, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
