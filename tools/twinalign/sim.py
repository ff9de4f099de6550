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
from . import ins_csv, strapdown, trajectory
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


def _run_ins(lat, lon, alt, v_n, c_bn, dtheta, dvel, sc, ins_cfg, rng, ideal):
    ratio, n_sub, decim = rates(sc)
    dt = 1.0 / sc.imu_rate_hz
    if ideal:
        dth, dv, realised = dtheta, dvel, {}
    else:
        dth, dv, realised = imu_model.apply(dtheta, dvel, dt, ins_cfg.imu, rng)
    phi = np.asarray(ins_cfg.initial_attitude_error_arcsec) * ARCSEC
    c0 = rotvec_to_dcm(-phi) @ c_bn[0]         # C_b^n' = exp(-[phi x]) C_b^n (conventions)
    init = strapdown.State(lat=lat[0], lon=lon[0], alt=alt[0], v_n=v_n[0], C_bn=c0)
    k = len(dth)
    upd = slice(0, k + 1, n_sub)                 # update epochs on the IMU grid
    out = strapdown.mechanize(dth, dv, dt, n_sub, decim, init,
                              alt_ref=alt[upd], damping_tau=sc.damping_tau_s)
    o = slice(0, k + 1, ratio)                   # output epochs on the IMU grid
    return out, realised, (lat[o], lon[o], alt[o], v_n[o], c_bn[o])


def simulate(sc, seed=0, ideal=False):
    """Simulate both INSs. ideal=True leaves out every IMU error (the mechanization check)."""
    profile = sc.profile
    truth = trajectory.generate(profile, sc.imu_rate_hz)
    ratio, _n_sub, _decim = rates(sc)
    k = (len(truth.dtheta) // ratio) * ratio     # whole output periods only
    seqs = np.random.SeedSequence(seed).spawn(2)
    rng1, rng2 = (np.random.default_rng(s) for s in seqs)

    out1, real1, tr1 = _run_ins(truth.lat, truth.lon, truth.alt, truth.v_n, truth.C_bn,
                                truth.dtheta[:k], truth.dvel[:k], sc, sc.ins[0], rng1, ideal)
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
                                rng2, ideal)
    t_true = truth.t[:k + 1:ratio]
    rng_aid = [np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(4)[2:]]
    out1 = aided_output(out1, tr1, sc.ins[0].aided, t_true, rng_aid[0])
    out2 = aided_output(out2, tr2, sc.ins[1].aided, t_true, rng_aid[1])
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
    }


def write_outputs(res, out_dir):
    """ins1.csv, ins2.csv, truth.csv (INS1's true state, INS CSV format), truth.json."""
    out_dir.mkdir(parents=True, exist_ok=True)
    write_ins_csv(out_dir / "ins1.csv", res.ins1)
    write_ins_csv(out_dir / "ins2.csv", res.ins2)
    write_truth_csv(out_dir / "truth.csv", res.ins1, res.t_true)
    (out_dir / "truth.json").write_text(json.dumps(truth_document(res), indent=2) + "\n")
