"""twinalign-ins2can: two INS CSVs -> a CAN capture, each INS in its profile's messages.

Profile twinalign (dbc/twinalign.dbc, the default): each epoch becomes its frames (time,
attitude, roll and east velocity, north and up velocity; latitude/height and longitude every
--pos-every epochs); the capture's timestamps are the INS time tags, the frames of an epoch
20 us apart, INS1's before INS2's (beside a vendor unit the tags are GPS time, the time
line vendor units are placed on). Profiles sbg, xsens, oxts (dbc/vendor/): what such a unit
sends, SBG's and Xsens's each on its own power-up clock tied to GPS time by UTC frames, OxTS's
at 100 Hz with GPS time; the frames leave --delay-ms after the epoch plus up to --jitter-ms
(twinalign/vendor.py says which and when).
With --imu2 instead of --ins2, INS2 is a raw IMU (transfer alignment, twinalign's
bus.ins2_profile = imu): each sample of the IMU CSV becomes IMU2_A and IMU2_B at --ins2-base + 8
and + 9, its increments sent as differences of the rounded running sums (2e-7 rad, 1e-4 m/s),
so that the rounding never accumulates; the capture's timestamps are the sample times. INS1
may then speak any profile (--profile1); beside a vendor INS1 the IMU's time tags are GPS time.
Frames are encoded with cantools from the DBCs and written with python-can's logger, whose
format follows the file name: .log (candump, the default), .asc, .blf, .csv, ...
"""

import argparse
import sys
from pathlib import Path

import can

import numpy as np

from . import bus, ins_csv, vendor

SUFFIXES = ("Time", "Attitude", "RollVelE", "VelNU", "LatAlt", "Longitude")
IMU_A, IMU_B = 8, 9                          # IMU2_A, IMU2_B: INS2's base + these
DANG_LSB, DVEL_LSB = 2e-7, 1e-4
DANG_MAX, DVEL_MAX = (1 << 17) - 1, (1 << 13) - 1


def imu_frames(db, base, imu, path="imu2.csv", t0_tag=0.0):
    """(timestamp, id, data) of every IMU sample: IMU2_A then IMU2_B, 20 us apart; the time tag
    is t0_tag + t. The increments are differences of the rounded running sums. Raises
    ValueError (naming the CSV line) for an increment the messages cannot hold."""
    ma, mb = db.get_message_by_name("IMU2_A"), db.get_message_by_name("IMU2_B")
    ra = np.round(np.cumsum(imu["dang"], axis=0) / DANG_LSB).astype(np.int64)
    rv = np.round(np.cumsum(imu["dvel"], axis=0) / DVEL_LSB).astype(np.int64)
    sa = np.diff(ra, axis=0, prepend=0)
    sv = np.diff(rv, axis=0, prepend=0)
    bad = np.flatnonzero((np.abs(sa) > DANG_MAX).any(axis=1) | (np.abs(sv) > DVEL_MAX).any(axis=1))
    if len(bad):
        k = int(bad[0])
        raise ValueError(f"{path}:{k + 2}: an increment beyond what IMU2_A/IMU2_B hold "
                         f"(+-{DANG_MAX * DANG_LSB:.4f} rad, +-{DVEL_MAX * DVEL_LSB:.4f} m/s per sample)")
    out = []
    for k, t in enumerate(imu["t"]):
        tag = int(round((t0_tag + float(t)) * 1e6))
        c = k % 16
        a = ma.encode({"Counter": c, "Time_Low": tag & 0xFFFFFF, "DAng_X": int(sa[k, 0]),
                       "DAng_Y": int(sa[k, 1])}, scaling=False, strict=True)
        b = mb.encode({"Counter": c, "DAng_Z": int(sa[k, 2]), "DVel_X": int(sv[k, 0]),
                       "DVel_Y": int(sv[k, 1]), "DVel_Z": int(sv[k, 2])}, scaling=False, strict=True)
        out.append((float(t), base + IMU_A, a))
        out.append((float(t) + 20e-6, base + IMU_B, b))
    return out


def frames_for_epoch(db, ins, base, k, row, with_position, t0=0.0):
    """(frame id, data) of one epoch: INS n's messages for CSV row `row` (a dict); the time tag
    is t0 + t (t0: the INS clock at t = 0, e.g. GPS time when mixed with a vendor unit)."""
    counter = k % 256
    values = {
        "Time": {"Epoch_Counter": counter, "Att_Valid": 1, "Vel_Valid": 1,
                 "Pos_Valid": int(with_position),
                 "Nav_Ready": 1, "Time_Tag": int(round((t0 + row["t"]) * 1e6)) % (1 << 48)},
        "Attitude": {"Epoch_Counter": counter, "Heading": row["heading_deg"] % 360.0,
                     "Pitch": row["pitch_deg"]},
        "RollVelE": {"Epoch_Counter": counter, "Roll": row["roll_deg"], "Vel_E": row["vel_e"]},
        "VelNU": {"Epoch_Counter": counter, "Vel_N": row["vel_n"], "Vel_U": row["vel_u"]},
        "LatAlt": {"Epoch_Counter": counter, "Latitude": row["lat_deg"], "Altitude": row["alt_m"]},
        "Longitude": {"Epoch_Counter": counter,
                      "Longitude": (row["lon_deg"] + 180.0) % 360.0 - 180.0},
    }
    out = []
    for i, suffix in enumerate(SUFFIXES):
        if i >= 4 and not with_position:
            continue
        msg = db.get_message_by_name(f"INS{ins}_{suffix}")
        out.append((base + i, msg.encode(values[suffix], strict=True)))
    return out


def write_capture(frames, out, extended, channel):
    """frames: (timestamp, ins, id, data), written in time order (INS1 first at equal times) with
    python-can's logger; returns how many."""
    frames.sort(key=lambda f: (f[0], f[1]))
    with can.Logger(str(out)) as logger:
        for stamp, _, fid, payload in frames:
            logger.on_message_received(can.Message(
                timestamp=stamp, arbitration_id=fid, data=payload, is_extended_id=extended,
                channel=channel, dlc=len(payload)))
    return len(frames)


def _rate_hz(data):
    """The epoch rate of an INS log [Hz] (its median step; 200 for a single epoch)."""
    t = np.asarray(data["t"], dtype=float)
    return 1.0 / float(np.median(np.diff(t))) if len(t) > 1 else 200.0


def _vendor_units(profiles, rates_hz, id_offsets, delay_ms, jitter_ms, pos_every, rng):
    """The vendor unit simulating each INS (None: our contract) and GPS time of week at t = 0
    [s]: on GPS's 10 ms grid when an OxTS unit (which outputs on it) is in, anywhere
    otherwise. Status every 0.2 s and clock ties every second at each INS's epoch rate."""
    gps0 = 345600.0 + int(rng.uniform(0.0, 100.0)) / 100.0
    if "oxts" not in profiles:
        gps0 += rng.uniform(0.0, 0.01)

    def power_up(i):   # each unit powered up at its own time; INS2's clock wraps (2^32 us) mid-drive
        return int(rng.uniform(1e6, 1e9)) if i == 0 else (1 << 32) - int(rng.uniform(2e8, 4e8))

    units = []
    for i, prof in enumerate(profiles):
        status, tie = vendor.epochs_per(0.2, rates_hz[i]), vendor.epochs_per(1.0, rates_hz[i])
        if prof == "xsens":
            units.append(vendor.XsensUnit(vendor.load("xsens"), id_offsets[i], power_up(i), gps0,
                                          delay_ms * 1e-3, jitter_ms * 1e-3, rng, pos_every,
                                          status))
        elif prof == "oxts":
            units.append(vendor.OxtsUnit(vendor.load("oxts"), id_offsets[i], gps0, delay_ms * 1e-3,
                                         jitter_ms * 1e-3, rng, vendor.epochs_per(0.01, rates_hz[i])))
        elif prof == "sbg":
            units.append(vendor.SbgUnit(vendor.load("sbg"), id_offsets[i], power_up(i), gps0,
                                        delay_ms * 1e-3, jitter_ms * 1e-3, rng, pos_every,
                                        status, tie))
        elif prof == "twinalign":
            units.append(None)
        else:
            raise ValueError(f"unknown profile {prof!r} (one of {', '.join(vendor.PROFILES)})")
    return units, gps0


def _ins_frames(db, ins, path, data, unit, base, pos_every, t0_tag):
    """(timestamp, ins, id, data) of every epoch of one INS log, in its unit's format."""
    frames = []
    for k in range(len(data["t"])):
        row = {c: float(data[c][k]) for c in ins_csv.COLUMNS}
        try:
            if unit is None:
                epoch = frames_for_epoch(db, ins, base, k, row, k % pos_every == 0, t0_tag)
                base_j = 0 if ins == 1 else len(SUFFIXES)
                frames += [(row["t"] + (j + base_j) * 20e-6, ins, fid, payload)
                           for j, (fid, payload) in enumerate(epoch)]
            else:
                frames += [(ts, ins, fid, payload) for ts, fid, payload in unit.frames(k, row)]
        except Exception as e:   # cantools reports out-of-range values
            raise ValueError(f"{path}:{k + 2}: {e}") from None
    return frames


def convert_imu(ins1, imu2, out, pos_every=4, bases=(0x100, 0x110), extended=False,
                channel="can0", profile1="twinalign", id_offset1=0, delay_ms=1.0, jitter_ms=0.2,
                seed=0):
    """INS1 in profile1 and INS2 a raw IMU (transfer alignment): write the capture; returns the
    number of frames. Beside a vendor INS1 the IMU's time tags are GPS time, the time line the
    vendor unit is placed on (the bus takes IMU2_A's Time_Low against INS1's time line). Raises
    ValueError on bad input."""
    from .transfer_sim import read_imu_csv
    db = bus.load()
    rng = np.random.default_rng(seed)
    log = ins_csv.read(ins1)
    units, gps0 = _vendor_units((profile1,), (_rate_hz(log),), (id_offset1,), delay_ms, jitter_ms,
                                pos_every, rng)
    t0_tag = gps0 if units[0] is not None else 0.0
    frames = _ins_frames(db, 1, ins1, log, units[0], bases[0] + id_offset1, pos_every, 0.0)
    imu = read_imu_csv(imu2)
    frames += [(ts, 2, fid, payload)
               for ts, fid, payload in imu_frames(db, bases[1], imu, imu2, t0_tag)]
    return write_capture(frames, out, extended, channel)


def convert(ins1, ins2, out, pos_every=4, bases=(0x100, 0x110), extended=False, channel="can0",
            profiles=("twinalign", "twinalign"), id_offsets=(0, 0), delay_ms=1.0, jitter_ms=0.2,
            seed=0):
    """Write the capture; returns the number of frames. Raises ValueError on bad input."""
    db = bus.load()
    logs = [ins_csv.read(ins1), ins_csv.read(ins2)]
    rng = np.random.default_rng(seed)
    units, gps0 = _vendor_units(profiles, [_rate_hz(x) for x in logs], id_offsets, delay_ms,
                                jitter_ms, pos_every, rng)
    # our contract's tags: the CSV time, or GPS time beside a vendor unit (which is placed on it)
    t0_tag = gps0 if any(u is not None for u in units) else 0.0
    frames = []
    for ins, path in ((1, ins1), (2, ins2)):
        frames += _ins_frames(db, ins, path, logs[ins - 1], units[ins - 1],
                              bases[ins - 1] + id_offsets[ins - 1], pos_every, t0_tag)
    return write_capture(frames, out, extended, channel)


def main(argv=None):
    p = argparse.ArgumentParser(prog="twinalign-ins2can", description=__doc__.split(":", 1)[1].strip(),
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--ins1", required=True, type=Path)
    two = p.add_mutually_exclusive_group(required=True)
    two.add_argument("--ins2", type=Path, help="INS2's output CSV")
    two.add_argument("--imu2", type=Path, help="INS2 as a raw IMU: its IMU CSV (transfer "
                     "alignment; INS1 in any profile, INS2 in ours)")
    p.add_argument("--out", type=Path, default=Path("capture.log"),
                   help="capture file; its suffix picks the format (default capture.log)")
    p.add_argument("--pos-every", type=int, default=4,
                   help="position frames every N epochs (default 4: 50 Hz at 200 Hz)")
    p.add_argument("--ins1-base", type=lambda x: int(x, 0), default=0x100)
    p.add_argument("--ins2-base", type=lambda x: int(x, 0), default=0x110)
    for i in (1, 2):
        p.add_argument(f"--profile{i}", choices=vendor.PROFILES, default="twinalign",
                       help=f"what INS{i} speaks (default twinalign)")
        p.add_argument(f"--id-offset{i}", type=lambda x: int(x, 0), default=0,
                       help=f"added to every ID of INS{i}'s profile (bus.ins{i}_id_offset)")
    p.add_argument("--delay-ms", type=float, default=1.0,
                   help="vendor profiles: transmit delay after the epoch [ms] (default 1)")
    p.add_argument("--jitter-ms", type=float, default=0.2,
                   help="vendor profiles: uniform jitter on top [ms] (default 0.2)")
    p.add_argument("--seed", type=int, default=0, help="vendor clocks and jitter (default 0)")
    p.add_argument("--extended", action="store_true", help="29-bit identifiers")
    p.add_argument("--channel", default="can0", help="channel name written into the capture")
    args = p.parse_args(argv)
    if args.pos_every < 1:
        p.error("--pos-every must be >= 1")
    limit = (1 << 29) if args.extended else (1 << 11)
    if not all(0 <= b and b + len(SUFFIXES) <= limit for b in (args.ins1_base, args.ins2_base)):
        p.error(f"base IDs must leave room for {len(SUFFIXES)} frames below 0x{limit:X}")
    if args.imu2 is not None and args.profile2 != "twinalign":
        p.error("--imu2: INS2 is a raw IMU in our contract's IMU2_A/IMU2_B, no --profile2")
    try:
        if args.imu2 is not None:
            n = convert_imu(args.ins1, args.imu2, args.out, args.pos_every,
                            (args.ins1_base, args.ins2_base), args.extended, args.channel,
                            args.profile1, args.id_offset1, args.delay_ms, args.jitter_ms,
                            args.seed)
            print(f"wrote {n} frames to {args.out}")
            return 0
        n = convert(args.ins1, args.ins2, args.out, args.pos_every, (args.ins1_base, args.ins2_base),
                    args.extended, args.channel, (args.profile1, args.profile2),
                    (args.id_offset1, args.id_offset2), args.delay_ms, args.jitter_ms, args.seed)
    except (OSError, ValueError) as e:
        print(f"twinalign-ins2can: error: {e}", file=sys.stderr)
        return 1
    print(f"wrote {n} frames to {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
