"""twinalign-faults: inject faults into a CAN capture of the bus contract (dbc/twinalign.dbc).

Reads and writes with python-can (any format it knows, by suffix); the INS frames are changed
in a window of capture time (default 100..400 s), except the outage and the time jumps, which
happen at --at. Faults:

  loss       drop 10 % of the frames at random
  reorder    move each frame by up to 5 ms (so frames swap places within 5 ms)
  duplicate  send 5 % of the frames twice
  bitflip    flip one random payload bit in 0.1 % of the frames
  nan        2 % of attitude/velocity frames carry every signal at its raw extreme (the
             "invalid" coding of many INSs: out of the DBC range)
  outage     INS2 silent for 5 s
  jump1      INS1's time tags jump 10 s ahead (and stay)
  jump2      INS2's time tags jump 10 s back (and stay)
"""

import argparse
import random
import sys

import can

from . import bus

FAULTS = ("loss", "reorder", "duplicate", "bitflip", "nan", "outage", "jump1", "jump2")


def _ins_of(msg, bases):
    for i, b in enumerate(bases):
        if b <= msg.arbitration_id < b + 6:
            return i, msg.arbitration_id - b
    return None, None


def _copy(m, **kw):
    args = dict(timestamp=m.timestamp, arbitration_id=m.arbitration_id, data=bytes(m.data),
                is_extended_id=m.is_extended_id, channel=m.channel, dlc=m.dlc)
    args.update(kw)
    return can.Message(**args)


def _extreme(db, name, data):
    """The message with every signal but the epoch counter at its raw extreme."""
    msg = db.get_message_by_name(name)
    raw = msg.decode(data, decode_choices=False, scaling=False)
    for s in msg.signals:
        if s.name != "Epoch_Counter":
            raw[s.name] = (1 << (s.length - 1)) - 1 if s.is_signed else (1 << s.length) - 1
    return msg.encode(raw, scaling=False, strict=False)


def _shift_tag(db, name, data, shift_us):
    msg = db.get_message_by_name(name)
    v = msg.decode(data, decode_choices=False, scaling=False)
    v["Time_Tag"] = (int(v["Time_Tag"]) + shift_us) % (1 << 48)
    return msg.encode(v, scaling=False)


def inject(msgs, fault, seed=1, start=100.0, end=400.0, at=300.0, bases=(0x100, 0x110)):
    """The capture `msgs` (can.Message list, in time order) with `fault`; a new list."""
    if fault not in FAULTS:
        raise ValueError(f"unknown fault {fault!r}: one of {', '.join(FAULTS)}")
    rng = random.Random(seed)
    db = bus.load()
    t0 = msgs[0].timestamp if msgs else 0.0
    out = []
    for m in msgs:
        t = m.timestamp - t0
        ins, rel = _ins_of(m, bases)
        window = ins is not None and start <= t < end
        name = None if ins is None else f"INS{ins + 1}_{('Time', 'Attitude', 'RollVelE', 'VelNU', 'LatAlt', 'Longitude')[rel]}"
        if fault == "loss" and window and rng.random() < 0.10:
            continue
        if fault == "reorder" and window:
            out.append(_copy(m, timestamp=m.timestamp + rng.uniform(0.0, 0.005)))
            continue
        if fault == "duplicate" and window and rng.random() < 0.05:
            out.append(m)
            out.append(_copy(m, timestamp=m.timestamp + 1e-6))
            continue
        if fault == "bitflip" and window and rng.random() < 0.001:
            data = bytearray(m.data)
            bit = rng.randrange(8 * len(data))
            data[bit // 8] ^= 1 << (bit % 8)
            out.append(_copy(m, data=bytes(data)))
            continue
        if fault == "nan" and window and 1 <= rel <= 3 and rng.random() < 0.02:
            out.append(_copy(m, data=_extreme(db, name, bytes(m.data))))
            continue
        if fault == "outage" and ins == 1 and at <= t < at + 5.0:
            continue
        if fault in ("jump1", "jump2") and ins == int(fault[-1]) - 1 and rel == 0 and t >= at:
            shift = 10_000_000 if fault == "jump1" else -10_000_000
            out.append(_copy(m, data=_shift_tag(db, name, bytes(m.data), shift)))
            continue
        out.append(m)
    out.sort(key=lambda x: x.timestamp)
    return out


def main(argv=None):
    p = argparse.ArgumentParser(prog="twinalign-faults", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("capture", help="capture of the bus contract (.log, .asc, .blf, ...)")
    p.add_argument("out", help="faulted capture to write (format by suffix)")
    p.add_argument("--fault", required=True, choices=FAULTS)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--start", type=float, default=100.0, help="window start [s of capture]")
    p.add_argument("--end", type=float, default=400.0, help="window end [s of capture]")
    p.add_argument("--at", type=float, default=300.0, help="time of the outage or jump [s]")
    a = p.parse_args(argv)
    try:
        msgs = list(can.LogReader(a.capture))
    except (OSError, ValueError) as e:
        print(f"twinalign-faults: {a.capture}: {e}", file=sys.stderr)
        return 1
    out = inject(msgs, a.fault, a.seed, a.start, a.end, a.at)
    with can.Logger(a.out) as w:
        for m in out:
            w.on_message_received(m)
    print(f"twinalign-faults: {len(msgs)} frames in, {len(out)} out ({a.fault})", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
