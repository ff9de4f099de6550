"""The dual-INS simulation: one vehicle, two strapdown INSs, a known misalignment.

IMU1 measures in b1, IMU2 in b2 = b1 rotated by C_b2^b1 = Rz(dpsi) Rx(dtheta) Ry(dgamma)
(conventions.md). INS2 may sit at a lever arm from INS1 (which changes its specific force,
velocity and position) and stamp its epochs with a time offset. Each INS mechanizes its own
corrupted increments from the true initial state (plus an optional platform error).
"""

import json
import math
from dataclasses import dataclass

import numpy as np

from . import imu as imu_model
from . import events, ins_csv, strapdown, trajectory
from .rotation import dcm_to_attitude, misalignment_to_dcm, rotvec_to_dcm

ARCSEC = math.pi / (180.0 * 3600.0)


@dataclass
class InsRun:
    t: np.ndarray                 # time tags [s]
    out: strapdown.Output         # mechanized navigation output
    true_lat: np.ndarray          # truth of this INS at its output epochs
    true_lon: np.ndarray
    true_alt: np.ndarray
    true_v_n: np.ndarray
    true_C_bn: np.ndarray
    realised: dict


@dataclass
class Result:
    scenario: object
    seed: int
    ins1: InsRun
    ins2: InsRun
    t_true: np.ndarray            # true time of each output epoch


def rates(sc):
    ratio = int(round(sc.imu_rate_hz / sc.output_rate_hz))
    n_sub = 2 if ratio % 2 == 0 else 1
    return ratio, n_sub, ratio // n_sub


def _run_ins(lat, lon, alt, v_n, c_bn, dtheta, dvel, sc, ins_cfg, rng, ideal, jumps=(), t_out=None):
    """Mechanise one INS from its corrupted increments; jumps (events.Event, ins_jump) step
    its solution at their times (t_out: the output epochs' true times), and it navigates on
    from the jumped state."""
    ratio, n_sub, decim = rates(sc)
    dt = 1.0 / sc.imu_rate_hz
    if ideal:
        dth, dv, realised = dtheta, dvel, {}
    else:
        dth, dv, realised = imu_model.apply(dtheta, dvel, dt, ins_cfg.imu, rng)
    phi = np.asarray(ins_cfg.initial_attitude_error_arcsec) * ARCSEC
    c0 = rotvec_to_dcm(-phi) @ c_bn[0]         # C_b^n' = exp(-[phi x]) C_b^n (conventions)
    state = strapdown.State(lat=lat[0], lon=lon[0], alt=alt[0], v_n=v_n[0], C_bn=c0)
    k = len(dth)
    upd = alt[0:k + 1:n_sub]                     # reference altitude at the update epochs
    n_out = k // ratio
    cuts = [] if ins_cfg.aided is not None else \
        [(int(np.searchsorted(t_out, e.t_s - 1e-9)), e) for e in jumps]
    parts, start = [], 0
    for j, ev in [c for c in cuts if 0 < c[0] <= n_out] + [(n_out, None)]:
        if j > start:
            a, b = start * ratio, j * ratio
            o = strapdown.mechanize(dth[a:b], dv[a:b], dt, n_sub, decim, state,
                                    alt_ref=upd[a // n_sub:b // n_sub + 1],
                                    damping_tau=sc.damping_tau_s)
            parts.append(o)
            state = strapdown.State(lat=o.lat[-1], lon=o.lon[-1], alt=o.alt[-1], v_n=o.v_n[-1],
                                    C_bn=o.C_bn[-1])
            start = j
        if ev is not None:
            state = events.jump_state(state, ev)
    out = parts[0]
    for o in parts[1:]:          # each part starts at the last one's final epoch, then jumped
        out = strapdown.Output(
            lat=np.concatenate([out.lat[:-1], o.lat]), lon=np.concatenate([out.lon[:-1], o.lon]),
            alt=np.concatenate([out.alt[:-1], o.alt]), v_n=np.concatenate([out.v_n[:-1], o.v_n]),
            C_bn=np.concatenate([out.C_bn[:-1], o.C_bn]))
    o = slice(0, k + 1, ratio)                   # output epochs on the IMU grid
    return out, realised, (lat[o], lon[o], alt[o], v_n[o], c_bn[o])


def _lever_steps(sc, truth, t_true, ratio, out2, tr2):
    """INS2 moved by each lever step: from its time on, its output and truth are those of the new
    point (the output offset by the truth's difference: its own errors unchanged)."""
    steps = events.lever_arms(sc)
    if len(steps) == 1:
        return out2, tr2
    lat, lon, alt, v, c = (a.copy() for a in (out2.lat, out2.lon, out2.alt, out2.v_n, out2.C_bn))
    tr = [a.copy() for a in tr2]
    for (_t0, r_old), (t1, r_new) in zip(steps, steps[1:]):
        o = slice(0, len(t_true) * ratio, ratio)
        old = trajectory.lever_arm(truth, r_old)[1:] if any(r_old) else \
            (truth.lat, truth.lon, truth.alt, truth.v_n, truth.C_bn)
        new = trajectory.lever_arm(truth, r_new)[1:] if any(r_new) else \
            (truth.lat, truth.lon, truth.alt, truth.v_n, truth.C_bn)
        sel = t_true >= t1
        for i, a in enumerate((lat, lon, alt, v)):
            a[sel] += (new[i][o] - old[i][o])[sel]
        for i in range(4):
            tr[i][sel] = new[i][o][sel]
    return strapdown.Output(lat=lat, lon=lon, alt=alt, v_n=v, C_bn=c), tuple(tr)


def simulate(sc, seed=0, ideal=False):
    """Simulate both INSs. ideal=True leaves out every IMU error (the mechanization check)."""
    profile = sc.profile
    truth = trajectory.generate(profile, sc.imu_rate_hz)
    ratio, _n_sub, _decim = rates(sc)
    k = (len(truth.dtheta) // ratio) * ratio     # whole output periods only
    seqs = np.random.SeedSequence(seed).spawn(2)
    rng1, rng2 = (np.random.default_rng(s) for s in seqs)

    t_true = truth.t[:k + 1:ratio]
    jumps1 = events.of_kind(sc.events, "ins_jump", ins=1)
    jumps2 = events.of_kind(sc.events, "ins_jump", ins=2)
    out1, real1, tr1 = _run_ins(truth.lat, truth.lon, truth.alt, truth.v_n, truth.C_bn,
                                truth.dtheta[:k], truth.dvel[:k], sc, sc.ins[0], rng1, ideal,
                                jumps1, t_true)
    c21 = misalignment_to_dcm(*np.radians(sc.misalignment_deg))      # C_b2^b1
    c12 = c21.T
    if any(sc.lever_arm_m):
        dvel2_b1, lat2, lon2, alt2, v2, c_bn2_b1 = trajectory.lever_arm(truth, sc.lever_arm_m)
    else:
        dvel2_b1, lat2, lon2, alt2, v2, c_bn2_b1 = (truth.dvel, truth.lat, truth.lon, truth.alt,
                                                    truth.v_n, truth.C_bn)
    dth2 = truth.dtheta[:k] @ c12.T
    dv2 = dvel2_b1[:k] @ c12.T
    c_b2n = c_bn2_b1 @ c21
    out2, real2, tr2 = _run_ins(lat2, lon2, alt2, v2, c_b2n, dth2, dv2, sc, sc.ins[1],
                                rng2, ideal, jumps2, t_true)
    if sc.events:
        out2, tr2 = _lever_steps(sc, truth, t_true, ratio, out2, tr2)
        out2 = strapdown.Output(lat=out2.lat, lon=out2.lon, alt=out2.alt, v_n=out2.v_n,
                                C_bn=events.apply_mount_steps(sc, t_true, out2.C_bn))
        tr2 = tr2[:4] + (events.apply_mount_steps(sc, t_true, tr2[4]),)
    rng_aid = [np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(4)[2:]]
    out1 = aided_output(out1, tr1, sc.ins[0].aided, t_true, rng_aid[0])
    out2 = aided_output(out2, tr2, sc.ins[1].aided, t_true, rng_aid[1])
    if sc.ins[0].aided is not None and jumps1:
        out1 = events.jump_output(out1, t_true, jumps1)
    if sc.ins[1].aided is not None and jumps2:
        out2 = events.jump_output(out2, t_true, jumps2)
    ins1 = InsRun(t_true.copy(), out1, *tr1, realised=real1)
    ins2 = InsRun(t_true + sc.time_offset_s, out2, *tr2, realised=real2)
    return Result(scenario=sc, seed=seed, ins1=ins1, ins2=ins2, t_true=t_true)


def aided_output(out, true, aided, t, rng):
    """An aided INS's output (ins.aided): the true state with its output errors, in place of the
    free-inertial solution; out unchanged for a free-inertial INS (aided None)."""
    if aided is None:
        return out
    lat, lon, alt, v_n, c_bn = true
    n = len(t)
    steps = np.floor((t - t[0]) / aided.correction_every_s).astype(int)
    m = int(steps[-1]) + 1
    a = np.exp(-aided.correction_every_s / aided.att_tau_s)
    s = aided.att_sigma_arcsec * ARCSEC
    eps = np.empty((m, 3))
    eps[0] = rng.normal(0.0, s, 3)
    q = rng.normal(0.0, s * np.sqrt(1 - a * a), (m, 3))
    for i in range(1, m):
        eps[i] = a * eps[i - 1] + q[i]
    dv = rng.normal(0.0, aided.vel_sigma_mps, (m, 3))
    e, d = eps[steps], dv[steps]
    c = np.stack([rotvec_to_dcm(-p) for p in e]) @ c_bn
    return type(out)(lat=lat.copy(), lon=lon.copy(), alt=alt.copy(), v_n=v_n + d, C_bn=c)


def write_ins_csv(path, run):
    roll, pitch, heading = dcm_to_attitude(run.out.C_bn)
    ins_csv.write(path, run.t, np.degrees(run.out.lat), np.degrees(run.out.lon), run.out.alt,
                  run.out.v_n, roll, pitch, heading)


def write_truth_csv(path, run, t):
    roll, pitch, heading = dcm_to_attitude(run.true_C_bn)
    ins_csv.write(path, t, np.degrees(run.true_lat), np.degrees(run.true_lon), run.true_alt,
                  run.true_v_n, roll, pitch, heading)


def truth_document(res):
    sc = res.scenario
    dtheta, dgamma, dpsi = sc.misalignment_deg
    return {
        "misalignment_arcsec": {"dtheta": dtheta * 3600.0, "dgamma": dgamma * 3600.0,
                                "dpsi": dpsi * 3600.0},
        "misalignment_deg": {"dtheta": dtheta, "dgamma": dgamma, "dpsi": dpsi},
        "convention": "C_b2^b1 = Rz(dpsi) Rx(dtheta) Ry(dgamma); b = right-forward-up; n = ENU",
        "lever_arm_m": list(sc.lever_arm_m),
        "time_offset_s": sc.time_offset_s,
        "seed": res.seed,
        "scenario": sc.name,
        "duration_s": float(res.t_true[-1]),
        "imu_rate_hz": sc.imu_rate_hz,
        "output_rate_hz": sc.output_rate_hz,
        "epochs": int(len(res.t_true)),
        "ins1": {"imu_errors": res.ins1.realised,
                 "initial_attitude_error_arcsec": list(sc.ins[0].initial_attitude_error_arcsec)},
        "ins2": {"imu_errors": res.ins2.realised,
                 "initial_attitude_error_arcsec": list(sc.ins[1].initial_attitude_error_arcsec)},
        "vertical_damping_time_constant_s": sc.damping_tau_s,
        "scenario_document": sc.source,
        **events.truth_document(sc),
    }


def write_outputs(res, out_dir):
    """ins1.csv, ins2.csv, truth.csv (INS1's true state, INS CSV format), truth.json."""
    out_dir.mkdir(parents=True, exist_ok=True)
    write_ins_csv(out_dir / "ins1.csv", res.ins1)
    write_ins_csv(out_dir / "ins2.csv", res.ins2)
    write_truth_csv(out_dir / "truth.csv", res.ins1, res.t_true)
    (out_dir / "truth.json").write_text(json.dumps(truth_document(res), indent=2) + "\n")
