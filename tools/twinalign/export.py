"""twinalign-export: the calibration in an estimate CSV, as the tool that applies it takes it.

    twinalign-export --est estimate.csv --format FORMAT [--at T] [--force]

The estimate is that of the last row (or the last row not after --at T). It is refused (exit 1)
unless every misalignment axis is converged and the filter healthy there, and the time offset
aligned: an unconverged estimate exported into an INS is a confident wrong value. --force
exports it anyway, with a warning.

Conventions (docs/conventions.md): b1, b2 are INS1's and INS2's body frames, right-forward-up;
C_b2^b1 = Rz(dpsi) Rx(dtheta) Ry(dgamma) maps INS2 body coordinates into INS1's, so that
C_b1^n = C_b2^n (C_b2^b1)^T is INS2's attitude compensated into INS1's frame. The lever arm r
(when estimated) is INS2's position relative to INS1, in b1.

Formats:
  json     every quantity, with its convention spelled out
  dcm      C_b2^b1, three rows
  quat     C_b2^b1 as a unit quaternion w x y z (Hamilton, v_b1 = q v_b2 q*)
  novatel  NovAtel SPAN (OEM7) commands for INS2: SETINSROTATION RBV (the rotation from the IMU
           body frame to the vehicle frame, right-handed, applied in the order Z, X, Y, written
           X Y Z, degrees; the vehicle frame is x right, y forward, z up: here b1) and, with the
           lever arm, SETINSTRANSLATION USER (INS1's point, from INS2, in the vehicle frame), so
           that INS2 reports INS1's attitude and position. It assumes INS2's reported attitude is
           its IMU body frame's; if an RBV rotation is already set, give it with --rbv X,Y,Z.
  ros2     ROS 2 tf2_ros static_transform_publisher arguments: the pose of INS2's frame (child)
           in INS1's (parent), both x forward, y left, z up (REP 103), as a quaternion
  ros1     the same for ROS 1 (positional: x y z qx qy qz qw frame_id child_frame_id)
  sbg      SBG Systems (Ellipse, Ekinox, Apogee, Quanta) sensor alignment for INS2: misRoll,
           misPitch, misYaw (sbgECom's SbgEComSensorAlignmentInfo, rad; also in deg), the
           orientation of INS2's sensor frame in the vehicle frame b1, both x forward, y right,
           z down, as yaw, pitch, roll applied in that order (z, y, x: the order of SBG's Euler
           attitude outputs), so that INS2 reports INS1's attitude. Axis directions assumed
           X FORWARD, Y RIGHT; the angles INS2 has set now go in --current ROLL,PITCH,YAW [deg].
  oxts     OxTS (RT, xNAV, AV200) IMU-to-vehicle angles for INS2 (NAVconfig's orientation of the
           IMU in the vehicle, fine part): heading, pitch, roll [deg] of INS2's IMU frame in the
           vehicle frame b1, both x forward, y right, z down, applied in the order heading,
           pitch, roll (z, y, x: the order of OxTS's own attitude outputs); the angles set now
           go in --current HEADING,PITCH,ROLL [deg].
  With a lever arm, sbg and oxts add INS1's point from INS2 in the vehicle frame (x forward,
  y right, z down) [m]: the output displacement that makes INS2 report INS1's position.
  SBG documents its angles as "roll, then pitch, then yaw" without saying about which axes;
  OxTS does not state a sequence. Both are given in the sequence of the vendor's attitude
  outputs (for SBG the same as roll, pitch, yaw about the vehicle's fixed axes), and stderr says
  so. Check it on the unit: with the angles set, twinalign on new data estimates about 0.
"""

import argparse
import json
import math
import sys

import numpy as np

from . import estimate
from .rotation import dcm_to_euler, dcm_to_quat, euler_to_dcm, misalignment_to_dcm

ARCSEC = math.pi / (180.0 * 3600.0)
FORMATS = ("json", "dcm", "quat", "novatel", "ros2", "ros1", "sbg", "oxts")
# REP 103 body axes (forward, left, up) from ours (right, forward, up): v_flu = M v_rfu
RFU_TO_FLU = np.array([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
# x forward, y right, z down (SBG, OxTS: body and vehicle frames) from ours; also NED from ENU
RFU_TO_FRD = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
NOVATEL_SD_DEG = (0.25, 45.0)     # SETINSROTATION's accepted standard deviations
NOVATEL_TRANSLATION_SD_M = (0.0, 10.0)


class ExportError(Exception):
    pass


def final_row(est, at=None):
    """Index of the last row (not after `at` if given)."""
    t = est["t"]
    if len(t) == 0:
        raise ExportError("the estimate CSV has no rows")
    if at is None:
        return len(t) - 1
    i = int(np.searchsorted(t, at + 1e-9, side="right")) - 1
    if i < 0:
        raise ExportError(f"no estimate at or before t = {at} s (the first is at {t[0]} s)")
    return i


def calibration(est, i):
    """The quantities of row i: a dict (angles in rad, sigmas in rad, lever in m or None)."""
    ang = np.array([est[f"{a}_arcsec"][i] for a in estimate.AXES]) * ARCSEC
    sig = np.array([est[f"sigma_{a}_arcsec"][i] for a in estimate.AXES]) * ARCSEC
    if not np.all(np.isfinite(ang)) or not np.all(np.isfinite(sig)):
        raise ExportError(f"row at t = {est['t'][i]} s is not finite")
    cal = {"t": float(est["t"][i]), "angles": ang, "sigma": sig,
           "c": misalignment_to_dcm(ang[0], ang[1], ang[2]), "lever": None, "lever_sigma": None,
           "time_offset_ms": None, "sigma_time_offset_ms": None}
    if "lever_x_m" in est and "sigma_lever_x_m" in est:
        ls = np.array([est[f"sigma_lever_{k}_m"][i] for k in "xyz"])
        if np.any(ls > 0):            # a sigma of 0: held at its configured value, not estimated
            cal["lever"] = np.array([est[f"lever_{k}_m"][i] for k in "xyz"])
            cal["lever_sigma"] = ls
    if "time_offset_ms" in est:
        cal["time_offset_ms"] = float(est["time_offset_ms"][i])
        cal["sigma_time_offset_ms"] = float(est["sigma_time_offset_ms"][i])
    return cal


def problems(est, i):
    """Why row i's estimate should not go into an INS (empty if none)."""
    if "converged" not in est:
        return ["the CSV has no converged column (twinalign writes it)"]
    why = []
    conv = int(est["converged"][i])
    for k, a in enumerate(estimate.AXES):
        if not conv & (1 << k):
            why.append(f"{a} not converged (sigma {est[f'sigma_{a}_arcsec'][i]:.3g} arcsec)")
    if conv & 7 != 7 and "mount_changes" in est and int(est["mount_changes"][i]) > 0:
        why.append(f"INS2's mounting changed (mount_changes {int(est['mount_changes'][i])}) "
                   "and the new one has not re-converged")
    if "healthy" in est and not int(est["healthy"][i]):
        why.append("the filter is not healthy")
    if "time_unaligned" in est and int(est["time_unaligned"][i]):
        why.append("the time offset is unaligned")
    return why


def quat_wxyz(c):
    q = dcm_to_quat(c)
    return q / np.linalg.norm(q)


def novatel_rbv(c_b2_b1, current_rbv_deg=None):
    """SETINSROTATION RBV angles (x, y, z) [deg]: the rotation from INS2's IMU body frame to b1.

    Rotating a frame A about its z by Z, then x by X, then y by Y gives B with C_B^A = Rz Rx Ry,
    the very sequence of conventions.md: the angles are those of C_b1^imu = C_b2^imu C_b1^b2."""
    c_b2_imu = np.eye(3)
    if current_rbv_deg is not None:
        x, y, z = np.radians(current_rbv_deg)
        c_b2_imu = euler_to_dcm(z, x, y)
    psi, theta, gamma = dcm_to_euler(c_b2_imu @ c_b2_b1.T)
    return np.degrees([theta, gamma, psi])


def zyx_angles(c):
    """(roll, pitch, yaw) [rad] of c = Rz(yaw) Ry(pitch) Rx(roll): a frame turned about its z,
    then its new y, then its new x; c holds the turned frame's axes in the first's coordinates."""
    pitch = math.asin(max(-1.0, min(1.0, -c[2, 0])))
    return math.atan2(c[2, 1], c[2, 2]), pitch, math.atan2(c[1, 0], c[0, 0])


def zyx_matrix(roll, pitch, yaw):
    cr, sr, cp, sp, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch),
                              math.cos(yaw), math.sin(yaw))
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def sensor_in_vehicle(c_b2_b1, current_rpy=None):
    """(roll, pitch, yaw) [rad] of INS2's sensor frame in b1, both forward-right-down: the fine
    alignment that turns INS2's reported attitude into INS1's.

    With E = C_sensor^vehicle the unit reports C_v^n = C_s^n E^T. INS2 reports b2 now through
    E_now (identity, or --current): C_s^n = C_b2^n E_now; INS1's frame needs
    C_b1^n = C_b2^n C_b1^b2, so E = C_b2^b1 E_now (all in forward-right-down axes)."""
    e_now = np.eye(3) if current_rpy is None else zyx_matrix(*current_rpy)
    return zyx_angles(RFU_TO_FRD @ c_b2_b1 @ RFU_TO_FRD.T @ e_now)


def lever_frd(cal):
    """INS1's point from INS2, in b1's forward-right-down axes [m]."""
    return RFU_TO_FRD @ -cal["lever"]


VENDOR_NOTE = {
    "SBG": "SBG documents the alignment angles as roll, then pitch, then yaw, not about which "
           "axes: taken about the vehicle's fixed axes, that is the sequence of SBG's Euler "
           "outputs (yaw, pitch, roll about the turning axes), used here; check on the unit that "
           "twinalign estimates about 0 on new data with them set",
    "OxTS": "OxTS's manuals do not state the sequence of the IMU-to-vehicle angles: they are "
            "given in the sequence of OxTS's heading, pitch, roll outputs; check on the unit that "
            "twinalign estimates about 0 on new data with them set",
}


def ros_pose(cal):
    """(translation (3,), quaternion x y z w) of INS2's REP-103 frame in INS1's."""
    c = RFU_TO_FLU @ cal["c"] @ RFU_TO_FLU.T
    w, x, y, z = quat_wxyz(c)
    t = RFU_TO_FLU @ (cal["lever"] if cal["lever"] is not None else np.zeros(3))
    return t, np.array([x, y, z, w])


def render(cal, fmt, rbv=None, frame1="ins1", frame2="ins2", current=None):
    """The text of format fmt for calibration cal; notes (for stderr) as a second value.
    current: sbg (roll, pitch, yaw), oxts (heading, pitch, roll) set on INS2 now [deg]."""
    c, notes = cal["c"], []
    if fmt in ("sbg", "oxts"):
        now = None
        if current is not None:
            a, b, k = np.radians(current)
            now = (a, b, k) if fmt == "sbg" else (k, b, a)
        roll, pitch, yaw = sensor_in_vehicle(c, now)
        if fmt == "sbg":
            lines = [f"misRoll {roll:+.10f} rad {math.degrees(roll):+.7f} deg",
                     f"misPitch {pitch:+.10f} rad {math.degrees(pitch):+.7f} deg",
                     f"misYaw {yaw:+.10f} rad {math.degrees(yaw):+.7f} deg"]
            lever_name, vendor = "leverArm", "SBG"
            if current is None:
                notes.append("assumes INS2's alignment is X FORWARD, Y RIGHT with no fine angles "
                             "set; with some set, pass them as --current ROLL,PITCH,YAW")
        else:
            lines = [f"heading {math.degrees(yaw):+.7f} deg", f"pitch {math.degrees(pitch):+.7f} deg",
                     f"roll {math.degrees(roll):+.7f} deg"]
            lever_name, vendor = "displacement", "OxTS"
            if current is None:
                notes.append("assumes INS2's IMU axes are set as the vehicle's (x forward, y right, "
                             "z down) with no fine angles; with some set, pass them as "
                             "--current HEADING,PITCH,ROLL")
        if cal["lever"] is not None:
            r = lever_frd(cal)
            lines.append(f"{lever_name} {r[0]:+.4f} {r[1]:+.4f} {r[2]:+.4f} m (x forward, y right, "
                         "z down)")
        notes.append(VENDOR_NOTE[vendor])
        return "\n".join(lines) + "\n", notes
    if fmt == "dcm":
        return "\n".join(" ".join(f"{v:+.12f}" for v in row) for row in c) + "\n", notes
    if fmt == "quat":
        return " ".join(f"{v:+.12f}" for v in quat_wxyz(c)) + "\n", notes
    if fmt == "novatel":
        xyz = novatel_rbv(c, rbv)
        # the rotation's uncertainty, each Euler angle's sigma, within what the command accepts
        sd = np.degrees(cal["sigma"])
        lo, hi = NOVATEL_SD_DEG
        if np.any(sd < lo):
            notes.append(f"standard deviations raised to SETINSROTATION's minimum of {lo} deg "
                         f"(the estimate's: {', '.join(f'{v * 3600:.3g}' for v in sd)} arcsec)")
        sd = np.clip(sd, lo, hi)
        lines = [f"SETINSROTATION RBV {xyz[0]:.7f} {xyz[1]:.7f} {xyz[2]:.7f} "
                 f"{sd[0]:.2f} {sd[1]:.2f} {sd[2]:.2f}"]
        if cal["lever"] is not None:
            r, rs = -cal["lever"], np.clip(cal["lever_sigma"], *NOVATEL_TRANSLATION_SD_M)
            lines.append(f"SETINSTRANSLATION USER {r[0]:.4f} {r[1]:.4f} {r[2]:.4f} "
                         f"{rs[0]:.4f} {rs[1]:.4f} {rs[2]:.4f} VEHICLE")
        if rbv is None:
            notes.append("assumes INS2 reports its IMU body frame's attitude (no RBV set); "
                         "with one set, pass it as --rbv X,Y,Z")
        return "\n".join(lines) + "\n", notes
    if fmt in ("ros2", "ros1"):
        t, q = ros_pose(cal)
        if cal["lever"] is None:
            notes.append("no lever arm estimated: translation 0")
        if fmt == "ros2":
            return ("ros2 run tf2_ros static_transform_publisher "
                    f"--x {t[0]:.4f} --y {t[1]:.4f} --z {t[2]:.4f} "
                    f"--qx {q[0]:.12f} --qy {q[1]:.12f} --qz {q[2]:.12f} --qw {q[3]:.12f} "
                    f"--frame-id {frame1} --child-frame-id {frame2}\n"), notes
        return ("rosrun tf2_ros static_transform_publisher "
                f"{t[0]:.4f} {t[1]:.4f} {t[2]:.4f} {q[0]:.12f} {q[1]:.12f} {q[2]:.12f} "
                f"{q[3]:.12f} {frame1} {frame2}\n"), notes
    if fmt == "json":
        doc = {
            "t_s": cal["t"],
            "misalignment": {
                "convention": "C_b2^b1 = Rz(dpsi) Rx(dtheta) Ry(dgamma), right-handed active "
                              "rotations; C_b2^b1 maps INS2 body coordinates into INS1's; "
                              "C_b2^n = C_b1^n C_b2^b1",
                "body_frames": "b1 (INS1), b2 (INS2): x right, y forward, z up",
                "dtheta_arcsec": cal["angles"][0] / ARCSEC,
                "dgamma_arcsec": cal["angles"][1] / ARCSEC,
                "dpsi_arcsec": cal["angles"][2] / ARCSEC,
                "sigma_arcsec": (cal["sigma"] / ARCSEC).tolist(),
                "C_b2_b1": c.tolist(),
                "quaternion_wxyz": {"value": quat_wxyz(c).tolist(),
                                    "convention": "Hamilton, scalar first, v_b1 = q v_b2 q*"},
            },
        }
        if cal["lever"] is not None:
            doc["lever_arm"] = {"convention": "INS2's position relative to INS1, in b1 [m]",
                                "value_m": cal["lever"].tolist(),
                                "sigma_m": cal["lever_sigma"].tolist()}
        if cal["time_offset_ms"] is not None:
            doc["time_offset"] = {"convention": "INS2's record tagged t is of time t - dt [ms]",
                                  "value_ms": cal["time_offset_ms"],
                                  "sigma_ms": cal["sigma_time_offset_ms"]}
        return json.dumps(doc, indent=2) + "\n", notes
    raise ExportError(f"unknown format {fmt}")


def parse_angles(text, limit, expected):
    """Three comma-separated angles in degrees, each within +-limit (argparse type)."""
    try:
        v = [float(x) for x in text.split(",")]
    except ValueError:
        v = []
    if len(v) != 3 or not all(math.isfinite(x) and abs(x) <= limit for x in v):
        raise argparse.ArgumentTypeError(f"expected {expected} in degrees, each within +-{limit:g}")
    return v


def parse_rbv(text):
    return parse_angles(text, 180, "X,Y,Z")


def parse_current(text):
    return parse_angles(text, 360, "three angles A,B,C")


def main(argv=None):
    p = argparse.ArgumentParser(
        prog="twinalign-export",
        description="Print the calibration of an estimate CSV (twinalign --out, twinalign-can2est) "
                    "as the INS or tool that applies it takes it.",
        epilog="Formats:" + __doc__.split("Formats:", 1)[1],
        formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--est", required=True, help="estimate CSV (docs/conventions.md)")
    p.add_argument("--format", required=True, choices=FORMATS)
    p.add_argument("--at", type=float, help="the last row not after this time [s] (default: the last)")
    p.add_argument("--force", action="store_true",
                   help="export an estimate that is not converged, healthy and time-aligned")
    p.add_argument("--rbv", type=parse_rbv, help="novatel: the RBV rotation INS2 has now, X,Y,Z [deg]")
    p.add_argument("--current", type=parse_current,
                   help="sbg: ROLL,PITCH,YAW; oxts: HEADING,PITCH,ROLL set on INS2 now [deg]")
    p.add_argument("--frame1", default="ins1", help="ros: INS1's frame id (default ins1)")
    p.add_argument("--frame2", default="ins2", help="ros: INS2's frame id (default ins2)")
    a = p.parse_args(argv)
    if a.current is not None and a.format not in ("sbg", "oxts"):
        p.error("--current is for --format sbg or oxts (novatel: --rbv)")
    try:
        est = estimate.read(a.est)
        i = final_row(est, a.at)
        why = problems(est, i)
        if why and not a.force:
            raise ExportError(f"the estimate at t = {est['t'][i]:.3f} s cannot go into an INS: "
                              + "; ".join(why) + " (--force exports it anyway)")
        text, notes = render(calibration(est, i), a.format, a.rbv, a.frame1, a.frame2,
                             a.current)
    except (OSError, ValueError, ExportError) as e:
        print(f"twinalign-export: {e}", file=sys.stderr)
        return 1
    for n in (["exported anyway: " + "; ".join(why)] if why else []) + notes:
        print(f"twinalign-export: note: {n}", file=sys.stderr)
    sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
