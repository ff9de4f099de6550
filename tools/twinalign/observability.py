"""twinalign-observability: is a drive good enough to calibrate on? (the paper's Section 4)

Piece-wise constant system analysis: the drive is cut into intervals; on each, F and H of the
filter (read from the C core) are taken constant and give the interval's observability matrix
Q_i = [H; H F t; ...; H (F t)^(n-1) / (n-1)!] (the Taylor terms of H exp(F t) over the interval
length t, so every block is dimensionless), with the states scaled by their prior sigma and the
measurements by their noise. The stripped observability matrix stacks the Q_i from the start
of the drive; its rank, its SVD, and per state:

  - the paper's observable degree: the singular value whose right singular vector loads most
    on the state (Eq. 30), relative to the largest;
  - estimability: 1 / sqrt(e_j^T (SOM^T SOM)^+ e_j), zero when e_j leaves the row space (then
    only a combination of the state with others is observable), relative to the prior.

With INS2 a raw IMU (a scenario with a transfer section, or --imu INS1.csv IMU2.csv), the
verdict is the transfer filter's covariance analysis alone, on an error-free copy of the drive
(or the given logs), against 30 arcsec (tx.converged_sigma_arcsec).

Rank and degree say whether a state can be separated at all; they do not say how well within
the drive: through the earth-rate and Schuler couplings almost everything is observable in
principle. The verdict is therefore a covariance analysis with the filter itself: the core runs
on an error-free copy of the drive (its covariance depends on the trajectory only), and an axis
is observable from the time its sigma stays below the filter's converged threshold (2 arcsec).
tests/python/test_observability.py checks that the SVD estimability and this verdict agree.
"""

import argparse
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from . import earth, ins_csv, model, scenario, sim
from .rotation import attitude_to_dcm, misalignment_to_dcm

AXES = ("dtheta", "dgamma", "dpsi")
HINT = {"dtheta": "a turn (a pitch change alone does not do it)",
        "dgamma": "a turn or a hill", "dpsi": "a turn or an acceleration"}
# the time offset and the lever arm (the filter's converged thresholds: 0.5 ms, 5 cm)
EXTRA = ("time_offset", "lever_x", "lever_y", "lever_z")
EXTRA_COLUMN = {"time_offset": "sigma_time_offset_ms", "lever_x": "sigma_lever_x_m",
                "lever_y": "sigma_lever_y_m", "lever_z": "sigma_lever_z_m"}
EXTRA_UNIT = {"time_offset": "ms", "lever_x": "m", "lever_y": "m", "lever_z": "m"}
EXTRA_THRESHOLD = {"time_offset": 0.5, "lever_x": 0.05, "lever_y": 0.05, "lever_z": 0.05}
HINT.update({"time_offset": "an acceleration or a turn (the offset shows as a rate times it)",
             "lever_x": "a turn (yaw rate moves a sideways lever arm)",
             "lever_y": "a turn (yaw rate moves a forward lever arm)",
             "lever_z": "roll or pitch motion (a hill, a lane change: it moves a vertical lever arm)"})


def _specific_force(t, lat, alt, v):
    """INS1's specific force in n from its velocity, as the filter computes it."""
    dv = np.gradient(v, t, axis=0)
    w_ie = earth.omega_ie_n(lat)
    w_en = earth.omega_en_n(lat, alt, v)
    f = dv + np.cross(2 * w_ie + w_en, v)
    f[:, 2] += earth.gravity(lat, alt)
    return f


def drive_from_scenario(spec, work):
    """(t, lat, alt, v (N,3), C_b1n (N,3,3), C_b2n, c_hat, name, csv folder) of an error-free
    simulation of the scenario, written to work/ for the covariance analysis."""
    sc = scenario.load(spec) if isinstance(spec, (str, Path)) else spec
    res = sim.simulate(sc, seed=0, ideal=True)
    sim.write_outputs(res, Path(work))
    c21 = misalignment_to_dcm(*np.radians(sc.misalignment_deg))
    r1, r2 = res.ins1, res.ins2
    return (res.t_true, r1.out.lat, r1.out.alt, r1.out.v_n, r1.out.C_bn, r2.out.C_bn, c21, sc.name,
            Path(work))


def drive_from_csv(path1, path2):
    a, b = ins_csv.read(path1), ins_csv.read(path2)
    n = min(len(a["t"]), len(b["t"]))
    if n < 2 or not np.allclose(a["t"][:n], b["t"][:n], atol=1e-6):
        raise ValueError("the two CSVs must share their time tags (pair them with twinalign first)")
    c1 = attitude_to_dcm(a["roll_deg"][:n], a["pitch_deg"][:n], a["heading_deg"][:n])
    c2 = attitude_to_dcm(b["roll_deg"][:n], b["pitch_deg"][:n], b["heading_deg"][:n])
    v = np.column_stack([a["vel_e"], a["vel_n"], a["vel_u"]])[:n]
    c_hat = c1[0].T @ c2[0]
    return (a["t"][:n], np.radians(a["lat_deg"][:n]), a["alt_m"][:n], v, c1, c2, c_hat,
            Path(path1).parent.name, (Path(path1), Path(path2)))


def filter_sigma(inputs, model_name="dcm"):
    """Run the C filter (build/twinalign-double) on the drive: (t, sigma (N, 3) arcsec, flags)."""
    from . import accuracy, estimate
    if isinstance(inputs, Path):
        ins1, ins2 = inputs / "ins1.csv", inputs / "ins2.csv"
        out = inputs / "sigma.csv"
    else:
        ins1, ins2 = inputs
        out = Path(tempfile.mkdtemp(prefix="twinalign-obs-")) / "sigma.csv"
    subprocess.run([str(accuracy.runner("double")), "--ins1", str(ins1), "--ins2", str(ins2),
                    "--out", str(out), "--model", model_name, "--rate", "1", "-q"], check=True)
    est = estimate.read(out)
    sig = np.column_stack([est[f"sigma_{a}_arcsec"] for a in AXES])
    extra = np.column_stack([est[EXTRA_COLUMN[a]] for a in EXTRA]) if EXTRA_COLUMN["time_offset"] in est \
        else np.zeros((len(est["t"]), 0))
    return est["t"], sig, est["converged"].astype(int), extra


def interval_blocks(drive, interval_s=2.0, model_name="dcm"):
    """Yield (t_end, Q_i) for consecutive intervals of the drive."""
    t, lat, alt, v, c1, c2, c_hat = drive[:7]
    f_all = _specific_force(t, lat, alt, v)
    # INS1's body rate w_nb^n (skew part of C_k C_{k-1}^T over the step) and velocity rate
    d = np.einsum("kij,klj->kil", c1[1:], c1[:-1])
    h = np.diff(t)[:, None]
    w_all = np.zeros((len(t), 3))
    w_all[1:] = 0.5 * np.column_stack([d[:, 2, 1] - d[:, 1, 2], d[:, 0, 2] - d[:, 2, 0],
                                       d[:, 1, 0] - d[:, 0, 1]]) / h
    a_all = np.gradient(v, t, axis=0)
    p0, r = model.prior()
    s = np.sqrt(p0)                       # states in units of their prior sigma
    w = 1.0 / np.sqrt(r)                  # measurements in units of their noise
    n = len(model.STATES)
    edges = np.arange(t[0], t[-1] + 1e-9, interval_s)
    for a, b in zip(edges[:-1], edges[1:]):
        i = np.searchsorted(t, 0.5 * (a + b))
        sel = (t >= a) & (t < b)
        fn = f_all[sel].mean(axis=0)
        Fm = model.F(lat[i], alt[i], v[sel].mean(axis=0), fn, c1[i])
        Hm = model.H(model_name, c1[i], c2[i], c_hat, w_all[sel].mean(axis=0), a_all[sel].mean(axis=0))
        if Hm is None:
            continue
        Fs = (Fm * s[None, :] / s[:, None]) * (b - a)
        Hs = Hm * s[None, :] * w[:, None]
        rows, term = [], Hs
        for k in range(n):
            rows.append(term)
            term = term @ Fs / (k + 1)
        yield b, np.vstack(rows)


def analyse(drive, interval_s=2.0, model_name="dcm", threshold=2.0, every_s=10.0):
    """Rank, degrees over time (SVD of the SOM), the filter's sigma and the verdicts."""
    times, rank, degree, estim = [], [], [], []
    som = None
    last = -1e9
    blocks = list(interval_blocks(drive, interval_s, model_name))
    for k, (t_end, q) in enumerate(blocks):
        # the information form keeps the cost fixed: SOM^T SOM accumulates block by block
        som = q.T @ q if som is None else som + q.T @ q
        if t_end - last < every_s and k != len(blocks) - 1:
            continue
        last = t_end
        ev, vecs = np.linalg.eigh(som)
        ev = np.clip(ev, 0.0, None)
        sv = np.sqrt(ev)[::-1]                     # singular values of the SOM, descending
        vecs = vecs[:, ::-1]
        tol = sv[0] * 1e-9 if sv[0] > 0 else 1.0
        r = int(np.sum(sv > tol))
        keep = sv > tol
        # paper's mapping: each state takes the singular value of the vector loading most on it
        load = np.abs(vecs)
        deg = sv[np.argmax(load, axis=1)] / sv[0]
        # estimability: information along e_j within the observable subspace
        inv = (vecs[:, keep] / sv[keep] ** 2) @ vecs[:, keep].T
        null = 1.0 - np.sum(vecs[:, keep] ** 2, axis=1)
        est = np.where(null < 1e-6, 1.0 / np.sqrt(np.maximum(np.diag(inv), 1e-300)), 0.0)
        times.append(float(t_end))
        rank.append(r)
        degree.append(deg.tolist())
        estim.append(est.tolist())
    ts, sig, _, extra = filter_sigma(drive[8], model_name)
    verdict = {}
    for k, name in enumerate(AXES):
        below = sig[:, k] < threshold
        if below[-1]:
            i = len(below) - 1
            while i > 0 and below[i - 1]:
                i -= 1
            verdict[name] = {"observable": True, "from_s": float(ts[i]), "sigma_arcsec": float(sig[-1, k])}
        else:
            verdict[name] = {"observable": False, "from_s": None, "sigma_arcsec": float(sig[-1, k])}
    for k, name in enumerate(EXTRA if extra.shape[1] else ()):
        below = extra[:, k] < EXTRA_THRESHOLD[name]
        i = len(below) - 1
        while below[-1] and i > 0 and below[i - 1]:
            i -= 1
        verdict[name] = {"observable": bool(below[-1]), "from_s": float(ts[i]) if below[-1] else None,
                         "sigma": float(extra[-1, k]), "unit": EXTRA_UNIT[name]}
    return {"name": drive[7], "interval_s": interval_s, "model": model_name,
            "threshold_arcsec": threshold, "states": list(model.STATES), "n_states": len(model.STATES),
            "times_s": times, "rank": rank, "degree": degree, "estimability": estim,
            "filter_t_s": ts.tolist(), "filter_sigma_arcsec": sig.tolist(),
            "filter_sigma_extra": extra.tolist(), "verdict": verdict}


def verdict_lines(result):
    out = []
    for name in AXES + EXTRA:
        v = result["verdict"].get(name)
        if v is None:
            continue
        if "sigma_arcsec" in v:      # the misalignment axes: arcsec, 2 and 1 decimals
            end, stays = f"{v['sigma_arcsec']:.2f} arcsec", f"{v['sigma_arcsec']:.1f} arcsec"
        else:
            end = stays = f"{v['sigma']:.3g} {v['unit']}"
        if v["observable"]:
            out.append(f"{name} observable from t = {v['from_s']:.0f} s (sigma {end} at the end)")
        else:
            out.append(f"{name} not observable: add {HINT[name]} (sigma stays {stays})")
    return out


def figure(result, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = np.array(result["times_s"])
    deg = np.array(result["degree"])
    est = np.array(result["estimability"])
    tf = np.array(result["filter_t_s"])
    sig = np.array(result["filter_sigma_arcsec"])
    extra = np.array(result.get("filter_sigma_extra") or [])
    rows = 4 if extra.size else 3
    fig, axs = plt.subplots(rows, 1, figsize=(9, 2.8 * rows + 0.1), sharex=True)
    for k, (ax, name, j) in enumerate(zip(axs, AXES, model.MU)):
        ax.semilogy(t, np.maximum(deg[:, j], 1e-12), "C0", lw=1.5, label="observable degree (SVD, Eq. 30)")
        ax.semilogy(t, np.maximum(est[:, j], 1e-12), "C1", lw=1.5, label="estimability (SOM information)")
        ax.set_ylabel(name)
        ax.set_title(verdict_lines(result)[k], fontsize=9, loc="left")
        ax.set_ylim(1e-4, 1e6)
        ax.grid(True, alpha=0.3, which="both")
        ax2 = ax.twinx()
        ax2.semilogy(tf, sig[:, k], "C2", lw=1.2, label="filter sigma [arcsec]")
        ax2.axhline(result["threshold_arcsec"], color="C2", ls="--", lw=0.8)
        ax2.set_ylim(1e-2, 1e4)
        ax2.set_ylabel("sigma [arcsec]", color="C2")
    if extra.size:
        ax = axs[3]
        ax.semilogy(tf, np.maximum(extra[:, 0], 1e-6), "C3", lw=1.5, label="time offset sigma [ms]")
        for k, c in zip(range(1, 4), ("C4", "C5", "C6")):
            ax.semilogy(tf, np.maximum(extra[:, k], 1e-6), c, lw=1.2,
                        label=f"lever {'xyz'[k - 1]} sigma [m]")
        ax.axhline(0.5, color="C3", ls="--", lw=0.8)
        ax.axhline(0.05, color="C5", ls="--", lw=0.8)
        ax.set_ylabel("time offset, lever arm")
        ax.grid(True, alpha=0.3, which="both")
        ax.legend(loc="upper right", fontsize=8)
        ax.set_title("; ".join(verdict_lines(result)[3:5]), fontsize=8, loc="left")
    axs[0].legend(loc="upper left", fontsize=8)
    fig.suptitle(f"Observability of the misalignment, time offset and lever arm ({result['name']}): SOM "
                 f"matrix rank {result['rank'][-1]} of {result['n_states']}", fontsize=11)
    axs[-1].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)
    return path


# transfer alignment (INS2 a raw IMU): the verdict is the covariance analysis alone (the slave's
# error model is the filter's own; its threshold that of tx.converged_sigma_arcsec)
TX_HINT = {"dtheta": "roll swings or turns (an attitude change separates it from the slave's "
                     "tilt error and accelerometer bias)",
           "dgamma": "turns or pitch changes",
           "dpsi": "a turn or an acceleration (horizontal acceleration shows the slave's heading error)"}


# the changes --changes puts into the drive: the smallest dual-INS step on every axis,
# and the slave turned 0.5 deg in yaw
CHANGE_DUAL = [60.0, 60.0, 60.0]
CHANGE_TX = [0.0, 0.0, 1800.0]


def write_error_free_transfer(doc, work):
    """The transfer scenario document's drive without any IMU error, into work/ (ins1.csv,
    imu2.csv): its covariance depends on the trajectory only."""
    from . import transfer_sim
    doc = dict(doc, ins1={"imu": {}}, ins2={"imu": {}})
    transfer_sim.write_outputs(transfer_sim.simulate(scenario.parse(doc), seed=0), work)


def change_needs(spec, every_s, work):
    """What the change test needs from the drive: for a mounting change at every every_s
    seconds, an error-free copy of the drive with the change made there, run through the core
    (build/twinalign-double, defaults): how long until it is found (mount_changes) and until
    every axis reads converged again. Returns a list of {t_s, noticed_after_s (the test open,
    nothing converged), found_after_s, converged_after_s} (None: not by the end of the drive)."""
    from . import change_accuracy
    doc = scenario.document(spec) if isinstance(spec, (str, Path)) else dict(spec)
    transfer = "transfer" in doc
    duration = sum(float(sg["duration_s"]) for sg in doc["segments"])
    out = []
    t_k = every_s
    while t_k < duration - 1.0:
        d = Path(work) / f"change-{t_k:g}"
        step = CHANGE_TX if transfer else CHANGE_DUAL
        dk = dict(doc, events=list(doc.get("events", [])) + [
            {"type": "mount_step", "t_s": t_k, "step_arcsec": step}])
        if transfer:
            write_error_free_transfer(dk, d)
        else:
            sim.write_outputs(sim.simulate(scenario.parse(dk), seed=0, ideal=True), d)
        est = change_accuracy.run(d, transfer=transfer)
        t = est["t"]
        found = np.nonzero((est["mount_changes"] > 0) & (t >= t_k))[0]
        # noticed: the test open (inconsistent: change pending) or the change already found
        seen = np.nonzero(((est["inconsistent"] > 0) | (est["mount_changes"] > 0)) & (t >= t_k))[0]
        conv = None
        if len(found):
            again = np.nonzero(((est["converged"].astype(int) & 7) == 7) & (t >= t[found[0]]))[0]
            conv = float(t[again[0]] - t_k) if len(again) else None
        out.append({"t_s": float(t_k), "noticed_after_s": float(t[seen[0]] - t_k) if len(seen) else None,
                    "found_after_s": float(t[found[0]] - t_k) if len(found) else None,
                    "converged_after_s": conv})
        t_k += every_s
    return out


def change_lines(changes):
    out = []
    for c in changes:
        f, v, n = c["found_after_s"], c["converged_after_s"], c["noticed_after_s"]
        out.append(f"a mounting change at {c['t_s']:5.0f} s: "
                   + (f"found {f:5.1f} s after" if f is not None else
                      f"noticed {n:5.1f} s after (not converged meanwhile), not told from a jump "
                      "of a solution by the end (that needs a turn)" if n is not None else
                      "not noticed by the end")
                   + (f", every axis converged again {v:5.1f} s after" if v is not None else
                      ", not converged again by the end (the drive after it settles nothing)"
                      if f is not None else ""))
    return out


def transfer_analysis(ins1, imu2, name, threshold=30.0, extra=()):
    """Run the transfer filter (build/twinalign-double --imu2) and give each axis's verdict."""
    from . import estimate
    from .accuracy import runner
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "est.csv"
        subprocess.run([str(runner("double")), "--ins1", str(ins1), "--imu2", str(imu2), "--out",
                        str(out), "--rate", "0", "-q", "--set",
                        f"tx.converged_sigma_arcsec={threshold}", *extra], check=True)
        est = estimate.read(out)
    ts = est["t"] - est["t"][0]
    sig = np.column_stack([est[f"sigma_{a}_arcsec"] for a in AXES])
    verdict = {}
    for k, axis in enumerate(AXES):
        below = sig[:, k] < threshold
        i = len(below) - 1
        while below[-1] and i > 0 and below[i - 1]:
            i -= 1
        verdict[axis] = {"observable": bool(below[-1]), "from_s": float(ts[i]) if below[-1] else None,
                         "sigma_arcsec": float(sig[-1, k])}
    return {"name": name, "mode": "transfer", "threshold_arcsec": threshold,
            "filter_t_s": ts.tolist(), "filter_sigma_arcsec": sig.tolist(), "verdict": verdict}


def transfer_lines(res):
    out = []
    for axis in AXES:
        v = res["verdict"][axis]
        if v["observable"]:
            out.append(f"{axis} observable from t = {v['from_s']:.0f} s (sigma {v['sigma_arcsec']:.1f} "
                       "arcsec at the end)")
        else:
            out.append(f"{axis} not observable: add {TX_HINT[axis]} (sigma stays "
                       f"{v['sigma_arcsec']:.0f} arcsec)")
    return out


def transfer_figure(res, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t, sig = np.array(res["filter_t_s"]), np.array(res["filter_sigma_arcsec"])
    fig, ax = plt.subplots(figsize=(9, 4))
    for k, axis in enumerate(AXES):
        ax.semilogy(t, sig[:, k], f"C{k}", lw=1.3, label=transfer_lines(res)[k])
    ax.axhline(res["threshold_arcsec"], color="k", ls="--", lw=0.8)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("misalignment sigma [arcsec]")
    ax.grid(True, alpha=0.3, which="both")
    ax.legend(fontsize=7, loc="upper right")
    ax.set_title(f"Transfer alignment: what the drive shows ({res['name']})", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)
    return path


def transfer_main(args, work):
    if args.scenario:
        doc = scenario.load_document(args.scenario) if Path(args.scenario).is_file() else \
            json.loads(scenario.preset_text(args.scenario))
        write_error_free_transfer(doc, work)
        ins1, imu2, name = work / "ins1.csv", work / "imu2.csv", doc.get("name", args.scenario)
    else:
        ins1, imu2 = Path(args.imu[0]), Path(args.imu[1])
        name = ins1.stem
    res = transfer_analysis(ins1, imu2, name, args.threshold if args.threshold_set else 30.0)
    print(f"{name}: transfer alignment, covariance analysis over {res['filter_t_s'][-1]:.0f} s "
          f"(threshold {res['threshold_arcsec']:g} arcsec)")
    for line in transfer_lines(res):
        print(line)
    if args.changes:
        res["changes"] = change_needs(args.scenario, args.changes, work)
        print(f"what the change test needs (the slave turned {CHANGE_TX[2] / 3600:g} deg in yaw):")
        for line in change_lines(res["changes"]):
            print(line)
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "observability.json").write_text(json.dumps(res, indent=1))
        print(f"wrote {transfer_figure(res, args.out / 'observability.png')}")
    return 0


def main(argv=None):
    p = argparse.ArgumentParser(prog="twinalign-observability", description=__doc__.split(":", 1)[1].strip(),
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--scenario", metavar="NAME|FILE", help="a preset or scenario file")
    src.add_argument("--ins", nargs=2, metavar=("INS1.csv", "INS2.csv"), help="two INS logs on one time base")
    src.add_argument("--imu", nargs=2, metavar=("INS1.csv", "IMU2.csv"),
                     help="INS1's log and INS2's IMU CSV (transfer alignment)")
    p.add_argument("--out", type=Path, help="folder for observability.png and observability.json")
    p.add_argument("--interval", type=float, default=2.0, help="PWCS interval [s] (default 2)")
    p.add_argument("--model", choices=("dcm", "paper"), default="dcm")
    p.add_argument("--changes", type=float, metavar="EVERY_S",
                   help="with --scenario: also what noticing a change needs, a mounting change "
                        "made every EVERY_S seconds of an error-free copy of the drive (one run "
                        "each): how long until it is found and every axis converged again")
    p.add_argument("--threshold", type=float, default=None,
                   help="sigma below which an axis counts as calibrated [arcsec] (default 2; "
                        "transfer alignment 30)")
    args = p.parse_args(argv)
    args.threshold_set = args.threshold is not None
    args.threshold = 2.0 if args.threshold is None else args.threshold
    if not (args.interval > 0 and math.isfinite(args.interval)):
        p.error("--interval must be > 0")
    if args.changes is not None and (not args.scenario or not (args.changes > 0)):
        p.error("--changes needs --scenario and a period > 0")
    work = args.out / "drive" if args.out else Path(tempfile.mkdtemp(prefix="twinalign-obs-"))
    try:
        if args.imu or (args.scenario and scenario.load(args.scenario).transfer is not None):
            return transfer_main(args, work)
    except (scenario.ScenarioError, ValueError, OSError, subprocess.CalledProcessError) as e:
        print(f"twinalign-observability: error: {e}", file=sys.stderr)
        return 2
    try:
        drive = (drive_from_scenario(args.scenario, work) if args.scenario
                 else drive_from_csv(*args.ins))
    except (scenario.ScenarioError, ValueError, OSError) as e:
        print(f"twinalign-observability: error: {e}", file=sys.stderr)
        return 2
    res = analyse(drive, args.interval, args.model, args.threshold)
    print(f"{res['name']}: stripped observability matrix rank {res['rank'][-1]} of {res['n_states']} "
          f"({len(res['times_s'])} checkpoints, {args.interval:g} s intervals)")
    deg, est = res["degree"][-1], res["estimability"][-1]
    print("state      degree (SVD, rel.)  estimability (prior sigmas)")
    for j, name in enumerate(res["states"]):
        print(f"{name:10s} {deg[j]:18.3g}  {est[j]:12.3g}")
    for line in verdict_lines(res):
        print(line)
    if args.changes:
        try:
            res["changes"] = change_needs(args.scenario, args.changes, work)
        except (scenario.ScenarioError, OSError, subprocess.CalledProcessError) as e:
            print(f"twinalign-observability: error: {e}", file=sys.stderr)
            return 2
        print("what the change test needs (INS2's mounting turned "
              f"{'/'.join(f'{v:g}' for v in CHANGE_DUAL)} arcsec):")
        for line in change_lines(res["changes"]):
            print(line)
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "observability.json").write_text(json.dumps(res, indent=1))
        print(f"wrote {figure(res, args.out / 'observability.png')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
