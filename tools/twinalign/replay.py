"""twinalign-replay: a CAN capture onto any python-can interface, with its original timing.

Thin on python-can: the capture is read by can.LogReader (any format it knows: .log candump,
.asc, .blf, ...; read whole before sending starts) and paced by can.MessageSync; --speed scales the capture's time (2 = twice as
fast), --loop repeats it (each pass continues the timeline; the INS time tags in the payload
repeat, which the receiver sees as old epochs). Examples:

  twinalign-replay capture.log -i socketcan -c vcan0
  twinalign-replay capture.blf -i virtual -c test --speed 10 --loop 3
"""

import argparse
import signal
import sys
from pathlib import Path

import can


def load(path, skip_errors=True):
    """The capture's messages, read whole before the replay starts: parsing a capture costs
    more than sending it, and must not eat into the timing."""
    with can.LogReader(str(path)) as reader:
        msgs = [m for m in reader if not (skip_errors and m.is_error_frame)]
    for m in msgs:
        m.channel = None
    return msgs


def scaled(msgs, speed, loops):
    """msgs with timestamps scaled by 1/speed, `loops` passes (0 = forever), each pass
    continuing the timeline."""
    if not msgs:
        return
    first, last = msgs[0].timestamp, msgs[-1].timestamp
    rel = [(m.timestamp - first) / speed for m in msgs]
    offset = 0.0
    n = 0
    while loops == 0 or n < loops:
        for m, r in zip(msgs, rel):
            m.timestamp = offset + r
            yield m
        # the next pass starts one millisecond (of capture time) after this one ends
        offset += (last - first) / speed + 1e-3 / speed
        n += 1


def replay(path, bus, speed=1.0, loops=1, gap=0.0001, on_message=None):
    """Send the capture on `bus` (a can.BusABC) paced by can.MessageSync. Returns frames sent."""
    sent = 0
    for m in can.MessageSync(scaled(load(path), speed, loops), timestamps=True, gap=gap / speed,
                             skip=3600.0):
        bus.send(m)
        sent += 1
        if on_message is not None:
            on_message(m)
    return sent


def main(argv=None):
    p = argparse.ArgumentParser(prog="twinalign-replay", description=__doc__.split(":", 1)[1].strip(),
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("capture", type=Path, help="CAN capture to replay")
    p.add_argument("-i", "--interface", default="socketcan",
                   help="python-can interface (default socketcan)")
    p.add_argument("-c", "--channel", default="vcan0", help="channel (default vcan0)")
    p.add_argument("-b", "--bitrate", type=int, help="bitrate, for interfaces that set it")
    p.add_argument("--fd", action="store_true", help="open the bus in CAN FD mode")
    p.add_argument("--speed", type=float, default=1.0,
                   help="time scale: 1 = the capture's timing (default), 10 = ten times faster")
    p.add_argument("--loop", type=int, default=1, metavar="N",
                   help="replay N times (0 = until interrupted; default 1)")
    p.add_argument("-q", "--quiet", action="store_true", help="no summary")
    args = p.parse_args(argv)
    if not args.speed > 0:
        p.error("--speed must be > 0")
    if args.loop < 0:
        p.error("--loop must be >= 0")
    if not args.capture.exists():
        print(f"twinalign-replay: error: {args.capture}: no such file", file=sys.stderr)
        return 1
    kw = {"interface": args.interface, "channel": args.channel, "fd": args.fd}
    if args.bitrate:
        kw["bitrate"] = args.bitrate
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(130))
    try:
        with can.Bus(**kw) as bus:
            n = replay(args.capture, bus, args.speed, args.loop)
    except KeyboardInterrupt:
        return 130
    except (can.CanError, OSError, ValueError) as e:
        print(f"twinalign-replay: error: {e}", file=sys.stderr)
        return 1
    if not args.quiet:
        print(f"twinalign-replay: {n} frames sent on {args.interface}:{args.channel}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
