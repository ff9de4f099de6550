"""Vendor INS CAN profiles seen from Python: their DBCs (dbc/vendor/) and how each unit sends
an INS CSV's epochs, for twinalign-ins2can. Every unit's frames of an epoch leave `delay` after
the epoch plus a uniform jitter, one frame time (130 us at 1 Mbit/s) apart.

SBG (dbc/vendor/sbg.dbc, from SBG's public CAN protocol documentation): per EKF epoch
EKF_INFO (the unit's power-up microsecond TIME_STAMP, 32 bits, wrapping every 4295 s), EKF_QUAT,
EKF_EULER, EKF_POS and EKF_ALTITUDE (every pos_every epochs) and EKF_VEL_NED, in that order;
STATUS_03 (solution status: navigation with position, attitude, heading, velocity and position
valid) every 0.2 s; UTC_0 (TIME_STAMP and GPS time of week, whole milliseconds, truncated)
every second (40 and 200 epochs of a 200 Hz CSV; at least every epoch).

Xsens (dbc/vendor/xsens.dbc): per epoch SampleTime (the unit's power-up microseconds, 32 bits),
GroupCounter, UtcTime (GPS time - 18 s, 100 us), Quaternion, EulerAngles, LatLon and
AltitudeEllipsoid (every pos_every epochs), VelocityXYZ (ENU); StatusWord (filter valid, GNSS
fix) every 0.2 s.

OxTS (dbc/vendor/oxts.dbc): at 100 Hz at most (every second epoch of a 200 Hz CSV, every epoch
of a slower one; its times on GPS's 10 ms grid) DateTime (GPS time), HeadingPitchRoll, Velocity,
LatitudeLongitude and Altitude.
"""

import datetime
from pathlib import Path

import cantools
import numpy as np

from .bus import ROOT

VENDOR_DIR = ROOT / "dbc" / "vendor"
PROFILES = ("twinalign", "sbg", "xsens", "oxts")
GPS_WEEK = 2400                 # the simulated drives' GPS week (2026-01-04 on)
LEAP_S = 18
SBG_STATUS_NAV = 0x4 | 0x10 | 0x20 | 0x40 | 0x80   # NAV_POSITION, att/heading/vel/pos valid
FRAME_S = 130e-6


def load(name):
    return cantools.database.load_file(str(VENDOR_DIR / f"{name}.dbc"), strict=True)


def quaternion(roll, pitch, yaw):
    """FRD-in-NED quaternion (scalar first) of ZYX angles [rad]; q0 >= 0."""
    cr, sr = np.cos(roll / 2), np.sin(roll / 2)
    cp, sp = np.cos(pitch / 2), np.sin(pitch / 2)
    cy, sy = np.cos(yaw / 2), np.sin(yaw / 2)
    q = np.array([cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
                  cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy])
    return q if q[0] >= 0 else -q


def _wrap_pi(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


def gps_datetime(tow_s, leap_s=0):
    """The calendar time of GPS time of week tow_s in GPS_WEEK, leap_s seconds earlier (18 for
    UTC)."""
    epoch = datetime.datetime(1980, 1, 6)
    return epoch + datetime.timedelta(weeks=GPS_WEEK, seconds=tow_s - leap_s)


def epochs_per(period_s, rate_hz):
    """How many epochs of a rate_hz CSV make period_s (at least one)."""
    return max(1, int(round(period_s * rate_hz)))


class _Unit:
    def __init__(self, db, id_offset, rng, delay_s, jitter_s, pos_every):
        self.db, self.off, self.rng = db, id_offset, rng
        self.delay_s, self.jitter_s, self.pos_every = delay_s, jitter_s, pos_every

    def _frame(self, name, raw):
        m = self.db.get_message_by_name(name)
        return self.off + m.frame_id, m.encode(raw, scaling=False, strict=True)

    def _stamp(self, t):
        """The unit's 32-bit power-up microsecond clock at t (power_up_us: its value at t = 0)."""
        return (self.power_up_us + int(round(t * 1e6))) % (1 << 32)

    def _send(self, t, out):
        t0 = t + self.delay_s + self.rng.uniform(0.0, self.jitter_s)
        return [(t0 + j * FRAME_S, fid, data) for j, (fid, data) in enumerate(out)]


class SbgUnit(_Unit):
    """One SBG unit: its clock (power-up offset, GPS time) and its frames per epoch."""

    def __init__(self, db, id_offset, power_up_us, gps0_s, delay_s, jitter_s, rng, pos_every,
                 status_every=40, utc_every=200):
        super().__init__(db, id_offset, rng, delay_s, jitter_s, pos_every)
        self.power_up_us, self.gps0_s = power_up_us, gps0_s
        self.status_every, self.utc_every = status_every, utc_every

    def frames(self, k, row):
        """[(receive time [s], id, data)] of epoch k (CSV row `row`, a dict)."""
        t = row["t"]
        stamp = self._stamp(t)
        roll, pitch = np.radians(row["roll_deg"]), np.radians(row["pitch_deg"])
        yaw = _wrap_pi(np.radians(row["heading_deg"]))
        q = np.round(quaternion(roll, pitch, yaw) * 32767).astype(int)
        out = []
        if k % self.status_every == 0:
            out.append(self._frame("STATUS_03", {"SOLUTION_STATUS": SBG_STATUS_NAV,
                                                  "HEAVE_STATUS": 0}))
        if k % self.utc_every == 0:
            tow_ms = int(np.floor((self.gps0_s + t) * 1000.0)) % 604800000
            out.append(self._frame("UTC_0", {"TIME_STAMP": stamp, "GPS_TOW": tow_ms}))
        out.append(self._frame("EKF_INFO", {"TIME_STAMP": stamp}))
        out.append(self._frame("EKF_QUAT", {f"Q{i}": int(q[i]) for i in range(4)}))
        out.append(self._frame("EKF_EULER", {
            "ROLL": int(round(_wrap_pi(roll) * 1e4)), "PITCH": int(round(pitch * 1e4)),
            "YAW": int(round(yaw * 1e4))}))
        if k % self.pos_every == 0:
            lon = (row["lon_deg"] + 180.0) % 360.0 - 180.0
            out.append(self._frame("EKF_POS", {"LATITUDE": int(round(row["lat_deg"] * 1e7)),
                                                "LONGITUDE": int(round(lon * 1e7))}))
            out.append(self._frame("EKF_ALTITUDE", {"ALTITUDE": int(round(row["alt_m"] * 1e3)),
                                                     "UNDULATION": 0}))
        out.append(self._frame("EKF_VEL_NED", {
            "VELOCITY_N": int(round(row["vel_n"] * 100)), "VELOCITY_E": int(round(row["vel_e"] * 100)),
            "VELOCITY_D": int(round(-row["vel_u"] * 100))}))
        return self._send(t, out)


class XsensUnit(_Unit):
    """An Xsens MTi: its SampleTime clock and UtcTime per group."""

    def __init__(self, db, id_offset, power_up_us, gps0_s, delay_s, jitter_s, rng, pos_every,
                 status_every=40):
        super().__init__(db, id_offset, rng, delay_s, jitter_s, pos_every)
        self.power_up_us, self.gps0_s, self.status_every = power_up_us, gps0_s, status_every

    def frames(self, k, row):
        t = row["t"]
        stamp = self._stamp(t)
        utc = gps_datetime(self.gps0_s + t, LEAP_S)
        heading = np.radians(row["heading_deg"])
        q = quaternion(np.radians(row["roll_deg"]), -np.radians(row["pitch_deg"]),
                       _wrap_pi(np.pi / 2 - heading))
        q = np.round(q * 32767).astype(int)
        out = [self._frame("SampleTime", {"SAMPLE_TIME": stamp}),
               self._frame("GroupCounter", {"GROUP_COUNTER": k % 65536}),
               self._frame("UtcTime", {"YEAR": utc.year - 2000, "MONTH": utc.month, "DAY": utc.day,
                                       "HOUR": utc.hour, "MINUTE": utc.minute, "SECOND": utc.second,
                                       "TENTH_MS": utc.microsecond // 100})]
        if k % self.status_every == 0:
            out.append(self._frame("StatusWord", {"STATUS": 0x6}))
        out.append(self._frame("Quaternion", {f"Q{i}": int(q[i]) for i in range(4)}))
        out.append(self._frame("EulerAngles", {
            "ROLL": int(round(row["roll_deg"] * 128)), "PITCH": int(round(-row["pitch_deg"] * 128)),
            "YAW": int(round(np.degrees(_wrap_pi(np.pi / 2 - heading)) * 128))}))
        if k % self.pos_every == 0:
            lon = (row["lon_deg"] + 180.0) % 360.0 - 180.0
            out.append(self._frame("LatLon", {"LATITUDE": int(round(row["lat_deg"] * 2**24)),
                                              "LONGITUDE": int(round(lon * 2**23))}))
            out.append(self._frame("AltitudeEllipsoid", {"ALTITUDE": int(round(row["alt_m"] * 2**15))}))
        out.append(self._frame("VelocityXYZ", {
            "VEL_X": int(round(row["vel_e"] * 64)), "VEL_Y": int(round(row["vel_n"] * 64)),
            "VEL_Z": int(round(row["vel_u"] * 64))}))
        return self._send(t, out)


class OxtsUnit(_Unit):
    """An OxTS RT at 100 Hz: DateTime (GPS time) opens each cycle."""

    def __init__(self, db, id_offset, gps0_s, delay_s, jitter_s, rng, every=2):
        super().__init__(db, id_offset, rng, delay_s, jitter_s, 1)
        self.gps0_s, self.every = gps0_s, every

    def frames(self, k, row):
        if k % self.every:
            return []
        t = row["t"]
        g = gps_datetime(round((self.gps0_s + t) * 100.0) / 100.0)
        lon = (row["lon_deg"] + 180.0) % 360.0 - 180.0
        vn, ve, vd = row["vel_n"], row["vel_e"], -row["vel_u"]
        out = [self._frame("DateTime", {"TIME_YEAR": g.year % 100, "TIME_CENTURY": g.year // 100,
                                        "TIME_MONTH": g.month, "TIME_DAY": g.day,
                                        "TIME_HSECOND": int(round(g.microsecond / 1e4)) % 100,
                                        "TIME_SECOND": g.second, "TIME_MINUTE": g.minute,
                                        "TIME_HOUR": g.hour}),
               self._frame("HeadingPitchRoll", {
                   "ANGLE_HEADING": int(round(row["heading_deg"] * 100)) % 36000,
                   "ANGLE_PITCH": int(round(row["pitch_deg"] * 100)),
                   "ANGLE_ROLL": int(round(row["roll_deg"] * 100))}),
               self._frame("Velocity", {"VEL_NORTH": int(round(vn * 100)), "VEL_EAST": int(round(ve * 100)),
                                        "VEL_DOWN": int(round(vd * 100)),
                                        "SPEED_2D": int(round(np.hypot(vn, ve) * 100))}),
               self._frame("LatitudeLongitude", {"POS_LAT": int(round(row["lat_deg"] * 1e7)),
                                                 "POS_LON": int(round(lon * 1e7))}),
               self._frame("Altitude", {"ALTITUDE": int(round(row["alt_m"] * 1e3))})]
        return self._send(t, out)
