"""Changes during a drive (a scenario's `events`): what the calibration must notice in service.

  mount_step  INS2's mounting turns by step_arcsec (dtheta, dgamma, dpsi added to the
              misalignment) at t_s. INS2's gyros see the turn: its attitude output carries it,
              its velocity does not change. In transfer mode the slave IMU's increments are in
              the new body frame from then on (the turn itself in the sample at t_s).
  lever_step  INS2 moves by step_m (right, forward, up in b1) at t_s: its position and
              velocity are those of the new point from then on.
  ins_jump    INS `ins` (1 or 2)'s own solution steps at t_s (an aided INS's reset): its
              attitude by att_arcsec (platform angles E, N, U: C_b^n' = exp(-[phi x]) C_b^n),
              its velocity by vel_mps (E, N, U), its position by pos_m (E, N, U). A
              free-inertial INS navigates on from the jumped state (its errors grow from it);
              an aided one's output keeps the offset.

The truth of a drive with changes is piecewise: truth.json lists each mounting and lever arm
with the time it holds from (`misalignment_changes`, `lever_arm_changes`).
"""

import math
from dataclasses import dataclass

import numpy as np

from . import earth
from .rotation import misalignment_to_dcm, rotvec_to_dcm

ARCSEC = math.pi / (180.0 * 3600.0)
KINDS = ("mount_step", "lever_step", "ins_jump")


@dataclass(frozen=True)
class Event:
    kind: str
    t_s: float
    step_arcsec: tuple = (0.0, 0.0, 0.0)    # mount_step: (dtheta, dgamma, dpsi)
    step_m: tuple = (0.0, 0.0, 0.0)         # lever_step: (right, forward, up) in b1
    ins: int = 2                            # ins_jump
    att_arcsec: tuple = (0.0, 0.0, 0.0)     # ins_jump: platform angles (E, N, U)
    vel_mps: tuple = (0.0, 0.0, 0.0)        # ins_jump: (E, N, U)
    pos_m: tuple = (0.0, 0.0, 0.0)          # ins_jump: (E, N, U)


def parse(doc, duration_s, transfer, error, number, vector):
    """The `events` list of a scenario document (error, number, vector: scenario.py's typed
    readers, so that every error names its field). Sorted by time."""
    if "events" not in doc:
        return ()
    evs = doc["events"]
    if not isinstance(evs, list):
        raise error("events", f"expected a list, got {type(evs).__name__}")
    out = []
    for i, e in enumerate(evs):
        where = f"events[{i}]"
        if not isinstance(e, dict):
            raise error(where, f"expected a mapping, got {type(e).__name__}")
        kind = e.get("type")
        if kind not in KINDS:
            raise error(f"{where}.type", f"expected one of {', '.join(KINDS)}, got {kind!r}")
        keys = {"mount_step": {"step_arcsec"}, "lever_step": {"step_m"},
                "ins_jump": {"ins", "att_arcsec", "vel_mps", "pos_m"}}[kind] | {"type", "t_s"}
        for k in e:
            if k not in keys:
                raise error(f"{where}.{k}", f"unknown field (known: {', '.join(sorted(keys))})")
        t = number(e, "t_s", where, positive=True, maximum=duration_s)
        if kind == "mount_step":
            step = vector(e, "step_arcsec", where, (0.0, 0.0, 0.0))
            if max(abs(x) for x in step) > 36000.0:
                raise error(f"{where}.step_arcsec", "at most 10 deg per axis")
            out.append(Event(kind, t, step_arcsec=step))
        elif kind == "lever_step":
            if transfer:
                raise error(where, "a lever-arm step is simulated for two INSs only")
            out.append(Event(kind, t, step_m=vector(e, "step_m", where, (0.0, 0.0, 0.0))))
        else:
            ins = e.get("ins", 2)
            if ins not in (1, 2) or isinstance(ins, bool):
                raise error(f"{where}.ins", f"expected 1 or 2, got {ins!r}")
            if transfer and ins == 2:
                raise error(f"{where}.ins", "in transfer mode INS2 is a raw IMU: no solution to jump")
            out.append(Event(kind, t, ins=ins, att_arcsec=vector(e, "att_arcsec", where, (0, 0, 0)),
                             vel_mps=vector(e, "vel_mps", where, (0, 0, 0)),
                             pos_m=vector(e, "pos_m", where, (0, 0, 0))))
    return tuple(sorted(out, key=lambda ev: ev.t_s))


def of_kind(events, kind, ins=None):
    return [e for e in events if e.kind == kind and (ins is None or e.ins == ins)]


def misalignments(sc):
    """[(t_from_s, (dtheta, dgamma, dpsi) deg)]: the mounting over the drive."""
    m = np.asarray(sc.misalignment_deg, dtype=float)
    out = [(0.0, tuple(m))]
    for e in of_kind(sc.events, "mount_step"):
        m = m + np.asarray(e.step_arcsec) / 3600.0
        out.append((e.t_s, tuple(m)))
    return out


def lever_arms(sc):
    """[(t_from_s, (x, y, z) m)]: the lever arm over the drive."""
    r = np.asarray(sc.lever_arm_m, dtype=float)
    out = [(0.0, tuple(r))]
    for e in of_kind(sc.events, "lever_step"):
        r = r + np.asarray(e.step_m)
        out.append((e.t_s, tuple(r)))
    return out


def truth_at(changes, t):
    """The value of a piecewise truth (misalignments / lever_arms) at each time t (array)."""
    t = np.asarray(t, dtype=float)
    out = np.empty(t.shape + (3,))
    for t0, v in changes:
        out[t >= t0] = v
    return out


def truth_series(truth_doc, t):
    """From truth.json: the misalignment (N, 3) [arcsec: dtheta, dgamma, dpsi] and the lever arm
    (N, 3) [m] in force at each time t."""
    mis = truth_doc.get("misalignment_changes") or [
        {"t_s": 0.0, "misalignment_arcsec": truth_doc["misalignment_arcsec"]}]
    lev = truth_doc.get("lever_arm_changes") or [
        {"t_s": 0.0, "lever_arm_m": truth_doc.get("lever_arm_m", [0.0, 0.0, 0.0])}]
    m = truth_at([(c["t_s"], [c["misalignment_arcsec"][a] for a in ("dtheta", "dgamma", "dpsi")])
                  for c in mis], t)
    return m, truth_at([(c["t_s"], c["lever_arm_m"]) for c in lev], t)


def mount_turn(old_deg, new_deg):
    """C_b2'^b2: the new INS2 body frame in the old (both through C_b2^b1 of conventions.md)."""
    return misalignment_to_dcm(*np.radians(old_deg)).T @ misalignment_to_dcm(*np.radians(new_deg))


def apply_mount_steps(sc, t, c_bn):
    """INS2's attitude outputs (N, 3, 3) at true times t after its mounting steps: each epoch
    from a step on is C_b2^n C_b2'^b2 (a turn its gyros sensed: its own errors unchanged)."""
    c_bn = c_bn.copy()
    ms = misalignments(sc)
    for (_t0, old), (t1, new) in zip(ms, ms[1:]):
        sel = t >= t1
        c_bn[sel] = c_bn[sel] @ mount_turn(old, new)
    return c_bn


def jump_state(state, ev):
    """A strapdown.State with the solution jump ev applied."""
    from .strapdown import State
    phi = np.asarray(ev.att_arcsec) * ARCSEC
    rm, rn = earth.radii_scalar(state.lat)
    de, dn, du = ev.pos_m
    return State(lat=state.lat + dn / (rm + state.alt),
                 lon=state.lon + de / ((rn + state.alt) * math.cos(state.lat)),
                 alt=state.alt + du, v_n=np.asarray(state.v_n) + np.asarray(ev.vel_mps),
                 C_bn=rotvec_to_dcm(-phi) @ state.C_bn)


def jump_output(out, t, evs):
    """An aided INS's output with its solution jumps kept as offsets from each on."""
    lat, lon, alt = out.lat.copy(), out.lon.copy(), out.alt.copy()
    v, c = out.v_n.copy(), out.C_bn.copy()
    for ev in evs:
        sel = t >= ev.t_s
        rm, rn = earth.radii(lat[sel])
        de, dn, du = ev.pos_m
        lat[sel] += dn / (rm + alt[sel])
        lon[sel] += de / ((rn + alt[sel]) * np.cos(lat[sel]))
        alt[sel] += du
        v[sel] += np.asarray(ev.vel_mps)
        c[sel] = rotvec_to_dcm(-np.asarray(ev.att_arcsec) * ARCSEC) @ c[sel]
    return type(out)(lat=lat, lon=lon, alt=alt, v_n=v, C_bn=c)


def truth_document(sc):
    """truth.json's lists of the piecewise truths (only when the drive has changes)."""
    doc = {}
    if of_kind(sc.events, "mount_step"):
        doc["misalignment_changes"] = [
            {"t_s": t0, "misalignment_arcsec": {k: v * 3600.0 for k, v in
                                                zip(("dtheta", "dgamma", "dpsi"), m)}}
            for t0, m in misalignments(sc)]
    if of_kind(sc.events, "lever_step"):
        doc["lever_arm_changes"] = [{"t_s": t0, "lever_arm_m": list(r)} for t0, r in lever_arms(sc)]
    if of_kind(sc.events, "ins_jump"):
        doc["ins_jumps"] = [{"t_s": e.t_s, "ins": e.ins, "att_arcsec": list(e.att_arcsec),
                             "vel_mps": list(e.vel_mps), "pos_m": list(e.pos_m)}
                            for e in of_kind(sc.events, "ins_jump")]
    return doc

