"""twinalign-ins2can: two INS CSVs -> a CAN capture of the bus contract (dbc/twinalign.dbc).

Each INS epoch becomes its frames (time, attitude, roll and east velocity, north and up velocity;
latitude/height and longitude every --pos-every epochs), encoded with cantools from the DBC and
written with python-can's logger, whose format follows the file name: .log (candump, the
default), .asc, .blf, .csv, ... The capture's timestamps are the INS time tags, the frames of an
epoch 20 us apart, INS1's before INS2's.
"""

import argparse
import sys
from pathlib import Path

import can

from . import bus, ins_csv

SUFFIXES = ("Time", "Attitude", "RollVelE", "VelNU", "LatAlt", "Longitude")


def frames_for_epoch(db, ins, base, k, row, with_position):
    """(relative frame id, data) of one epoch: INS n's messages for CSV row `row` (a dict)."""
    counter = k % 256
    values = {
        "Time": {"Epoch_Counter": counter, "Att_Valid": 1, "Vel_Valid": 1,
                 "Pos_Valid": int(with_position),
                 "Nav_Ready": 1, "Time_Tag": int(round(row["t"] * 1e6)) % (1 << 48)},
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


def convert(ins1, ins2, out, pos_every=4, bases=(0x100, 0x110), extended=False, channel="can0"):
    """Write the capture; returns the number of frames. Raises ValueError on bad input."""
    db = bus.load()
    logs = [ins_csv.read(ins1), ins_csv.read(ins2)]
    cols = ins_csv.COLUMNS
    n = 0
    with can.Logger(str(out)) as logger:
        merged = []
        for ins, data in ((1, logs[0]), (2, logs[1])):
            for k in range(len(data["t"])):
                merged.append((data["t"][k], ins, k))
        merged.sort()
        for t, ins, k in merged:
            data = logs[ins - 1]
            row = {c: float(data[c][k]) for c in cols}
            try:
                frames = frames_for_epoch(db, ins, bases[ins - 1], k, row, k % pos_every == 0)
            except Exception as e:   # cantools reports out-of-range values
                path = ins1 if ins == 1 else ins2
                raise ValueError(f"{path}:{k + 2}: {e}") from None
            for j, (fid, payload) in enumerate(frames):
                stamp = t + (j + (0 if ins == 1 else len(SUFFIXES))) * 20e-6
                logger.on_message_received(can.Message(
                    timestamp=stamp, arbitration_id=fid, data=payload, is_extended_id=extended,
                    channel=channel, dlc=8))
                n += 1
    return n


def main(argv=None):
    p = argparse.ArgumentParser(prog="twinalign-ins2can", description=__doc__.split(":", 1)[1].strip(),
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--ins1", required=True, type=Path)
    p.add_argument("--ins2", required=True, type=Path)
    p.add_argument("--out", type=Path, default=Path("capture.log"),
                   help="capture file; its suffix picks the format (default capture.log)")
    p.add_argument("--pos-every", type=int, default=4,
                   help="position frames every N epochs (default 4: 50 Hz at 200 Hz)")
    p.add_argument("--ins1-base", type=lambda x: int(x, 0), default=0x100)
    p.add_argument("--ins2-base", type=lambda x: int(x, 0), default=0x110)
    p.add_argument("--extended", action="store_true", help="29-bit identifiers")
    p.add_argument("--channel", default="can0", help="channel name written into the capture")
    args = p.parse_args(argv)
    if args.pos_every < 1:
        p.error("--pos-every must be >= 1")
    limit = (1 << 29) if args.extended else (1 << 11)
    if not all(0 <= b and b + len(SUFFIXES) <= limit for b in (args.ins1_base, args.ins2_base)):
        p.error(f"base IDs must leave room for {len(SUFFIXES)} frames below 0x{limit:X}")
    try:
        n = convert(args.ins1, args.ins2, args.out, args.pos_every, (args.ins1_base, args.ins2_base),
                    args.extended, args.channel)
    except (OSError, ValueError) as e:
        print(f"twinalign-ins2can: error: {e}", file=sys.stderr)
        return 1
    print(f"wrote {n} frames to {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
