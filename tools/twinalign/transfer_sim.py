"""The transfer-alignment simulation: a master INS and a slave IMU on one vehicle.

INS1 (the master) is mechanised from its own IMU as in the dual-INS simulation and output at
transfer.master_rate_hz, each record late by master_latency_s (tagged true time + latency).
INS2 is a raw IMU in b2 = b1 rotated by the misalignment, at the lever arm: its increments at
transfer.imu2_rate_hz, corrupted by ins2.imu's errors (MEMS-sized), tagged true time +
time_offset_s. Relative to INS1's tags (the time base) its time offset is then
dt = time_offset_s - master_latency_s (conventions: its sample tagged t is of time t - dt).
"""

import json

import numpy as np

from . import events, sim, trajectory
from . import imu as imu_model
from .rotation import dcm_to_rotvec, misalignment_to_dcm

IMU_HEADER = "t,dang_x,dang_y,dang_z,dvel_x,dvel_y,dvel_z"


class TransferResult:
    def __init__(self, scenario, seed, ins1, t_master, imu_t, dang, dvel, realised, t_true,
                 master_errors=None):
        self.scenario, self.seed, self.ins1 = scenario, seed, ins1
        self.t_master, self.imu_t, self.dang, self.dvel = t_master, imu_t, dang, dvel
        self.realised, self.t_true = realised, t_true
        self.master_errors = master_errors   # per record: "phi" (n, 3) rad in n, "dv" (n, 3)


def master_errors(tr, n, rng):
    """An aided master's output errors at each of its n records (transfer section): attitude
    phi in n (white per axis, plus a Gauss-Markov heading wander about the up axis), velocity."""
    dt = 1.0 / tr.master_rate_hz
    phi = rng.normal(0.0, np.radians(tr.master_att_noise_deg), (n, 3))
    if tr.master_heading_wander_deg > 0:
        a = np.exp(-dt / tr.master_heading_wander_tau_s)
        s = np.radians(tr.master_heading_wander_deg)
        w = np.empty(n)
        w[0] = rng.normal(0.0, s)
        q = rng.normal(0.0, s * np.sqrt(1 - a * a), n)
        for i in range(1, n):
            w[i] = a * w[i - 1] + q[i]
        phi[:, 2] += w
    dv = rng.normal(0.0, tr.master_vel_noise_mps, (n, 3))
    return {"phi": phi, "dv": dv}


def simulate(sc, seed=0):
    if sc.transfer is None:
        raise ValueError("the scenario has no transfer section (INS2 as a raw IMU)")
    tr = sc.transfer
    truth = trajectory.generate(sc.profile, sc.imu_rate_hz)
    ratio, _n_sub, _decim = sim.rates(sc)
    k = (len(truth.dtheta) // ratio) * ratio
    seqs = np.random.SeedSequence(seed).spawn(3)   # the first two as before a third existed
    rng1, rng2, rng3 = (np.random.default_rng(s) for s in seqs)
    t_true = truth.t[:k + 1:ratio]
    out1, real1, tr1 = sim._run_ins(truth.lat, truth.lon, truth.alt, truth.v_n, truth.C_bn,
                                    truth.dtheta[:k], truth.dvel[:k], sc, sc.ins[0], rng1, False,
                                    events.of_kind(sc.events, "ins_jump", ins=1), t_true)
    ins1 = sim.InsRun(t_true.copy(), out1, *tr1, realised=real1)
    # the slave: increments at the lever arm, in b2, summed to its rate
    c12 = misalignment_to_dcm(*np.radians(sc.misalignment_deg)).T
    dvel_b1 = trajectory.lever_arm(truth, sc.lever_arm_m)[0] if any(sc.lever_arm_m) else truth.dvel
    per = int(round(sc.imu_rate_hz / tr.imu2_rate_hz))
    n2 = k // per
    dth = (truth.dtheta[:n2 * per] @ c12.T).reshape(n2, per, 3).sum(axis=1)
    dv = (dvel_b1[:n2 * per] @ c12.T).reshape(n2, per, 3).sum(axis=1)
    t_end = truth.t[per:n2 * per + 1:per]          # each sample's end, true time
    dth, dv = slave_mount_steps(sc, t_end, dth, dv)
    dth, dv, realised = imu_model.apply(dth, dv, 1.0 / tr.imu2_rate_hz, sc.ins[1].imu, rng2)
    imu_t = truth.t[per:n2 * per + 1:per] + sc.time_offset_s
    step = int(round(sc.output_rate_hz / tr.master_rate_hz))
    t_master = t_true[::step] + tr.master_latency_s
    errs = master_errors(tr, len(t_master), rng3)
    return TransferResult(sc, seed, ins1, t_master, imu_t, dth, dv, realised, t_true, errs)


def slave_mount_steps(sc, t_end, dth, dv):
    """The slave's increments after its mounting steps (events.mount_step): from the sample
    holding each step on, in the new body frame (x' = C_b2'^b2^T x), the turn itself added to that
    sample's angle (first order: its rotation vector with the sample's own)."""
    ms = events.misalignments(sc)
    if len(ms) == 1:
        return dth, dv
    dth, dv = dth.copy(), dv.copy()
    for (_t0, old), (t1, new) in zip(ms, ms[1:]):
        turn = events.mount_turn(old, new)
        j = int(np.searchsorted(t_end, t1))
        dth[j:] = dth[j:] @ turn          # row vectors: (turn^T x)^T = x^T turn
        dv[j:] = dv[j:] @ turn
        if j < len(dth):
            dth[j] += dcm_to_rotvec(turn)
    return dth, dv


def apply_master_errors(out, errs, alt_lsb):
    """The master's records with its output errors: C_bn' = exp(-[phi x]) C_bn, v + dv, heights
    rounded to alt_lsb (0: not)."""
    from .rotation import rotvec_to_dcm
    c = np.stack([rotvec_to_dcm(-p) for p in errs["phi"]]) @ out.C_bn
    alt = np.round(out.alt / alt_lsb) * alt_lsb if alt_lsb > 0 else out.alt
    return type(out)(lat=out.lat, lon=out.lon, alt=alt, v_n=out.v_n + errs["dv"], C_bn=c)


def time_offset(sc):
    """The slave's time offset against INS1's tags [s] (conventions)."""
    return sc.time_offset_s - sc.transfer.master_latency_s


def write_imu_csv(path, t, dang, dvel):
    np.savetxt(path, np.column_stack([t, dang, dvel]), fmt=["%.6f"] + ["%.12e"] * 6,
               delimiter=",", header=IMU_HEADER, comments="")


def read_imu_csv(path):
    with open(path) as f:
        header = f.readline().strip()
    if header != IMU_HEADER:
        raise ValueError(f"{path}:1: header must be '{IMU_HEADER}', got '{header}'")
    d = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {"t": d[:, 0], "dang": d[:, 1:4], "dvel": d[:, 4:7]}


def truth_document(res):
    sc = res.scenario
    doc = sim.truth_document(sim.Result(scenario=sc, seed=res.seed, ins1=res.ins1, ins2=res.ins1,
                                        t_true=res.t_true))
    doc["time_offset_s"] = time_offset(sc)
    doc["mode"] = "transfer"
    doc["transfer"] = {"master_rate_hz": sc.transfer.master_rate_hz,
                       "master_latency_s": sc.transfer.master_latency_s,
                       "imu2_rate_hz": sc.transfer.imu2_rate_hz}
    doc["ins2"] = {"imu_errors": res.realised}
    doc["epochs"] = int(len(res.t_master))
    return doc


def write_outputs(res, out_dir):
    """ins1.csv (the master's records), imu2.csv (the slave's increments), truth.csv (INS1's
    true state at its output rate), truth.json."""
    out_dir.mkdir(parents=True, exist_ok=True)
    step = int(round(res.scenario.output_rate_hz / res.scenario.transfer.master_rate_hz))
    o = res.ins1.out
    sub = sim.InsRun(res.t_master, type(o)(**{f: getattr(o, f)[::step] for f in o.__dataclass_fields__}),
                     res.ins1.true_lat[::step], res.ins1.true_lon[::step], res.ins1.true_alt[::step],
                     res.ins1.true_v_n[::step], res.ins1.true_C_bn[::step], res.ins1.realised)
    tr = res.scenario.transfer
    if res.master_errors is not None and (tr.master_att_noise_deg or tr.master_vel_noise_mps or
                                          tr.master_heading_wander_deg or tr.master_alt_lsb_m):
        sub.out = apply_master_errors(sub.out, res.master_errors, tr.master_alt_lsb_m)
    sim.write_ins_csv(out_dir / "ins1.csv", sub)
    write_imu_csv(out_dir / "imu2.csv", res.imu_t, res.dang, res.dvel)
    sim.write_truth_csv(out_dir / "truth.csv", res.ins1, res.t_true)
    (out_dir / "truth.json").write_text(json.dumps(truth_document(res), indent=2) + "\n")
