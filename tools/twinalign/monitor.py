"""twinalign-monitor: the calibration drive, live, as twinalign sends it on the bus.

    twinalign-monitor -i socketcan -c can0          (any python-can interface)
    twinalign-monitor --log capture.log [--speed 10]

A terminal view of twinalign's output frames (dbc/twinalign.dbc, decoded with cantools), like
the can-utils and cantools' monitor: per unit (an output base ID, --out-base, repeatable) the
three angles with sigma, a converged mark and the predicted seconds to converge; the time
offset and the lever arm; the streams' liveness and the status bits (Inconsistent, Gated,
Mount_Changed, Change_Pending, Tx_Lost, Unpaired, Bus_Fault, Overrun, Resumed, Unoriented,
Time_Unaligned: those set, in capitals); the next manoeuvre the data need (TA_Guidance); the
frames lost by the rolling counters; the estimate's INS time and the time since the first
frame. Refreshed --refresh times a second; q quits. It only listens: nothing is sent on the bus.

On exit it prints the final calibration as twinalign-export would write it (--format, json by
default), or, if it may not go into an INS yet, why not and the values. Without a terminal
(--plain, or stdout not a tty) it prints the view as text once a second of data instead.
Exit status: 0; 1 for a capture that cannot be read or an interface that cannot be opened;
2 for a usage error.
"""

import argparse
import curses
import sys
import time
from pathlib import Path

import can
import numpy as np

from . import bus, can2est, export

STATUS_BITS = ("Inconsistent", "Gated", "Mount_Changed", "Tx_Lost", "Unpaired", "Bus_Fault",
               "Overrun", "Resumed")
TIMING_BITS = ("Change_Pending", "Unoriented", "Time_Unaligned")
AXES = (("dtheta", "DTheta", "TA_Estimate", "Conv_Theta", "Eta_DTheta"),
        ("dgamma", "DGamma", "TA_Estimate", "Conv_Gamma", "Eta_DGamma"),
        ("dpsi", "DPsi", "TA_EstimatePsi", "Conv_Psi", "Eta_DPsi"))
MANOEUVRE_WORDS = {"none": "none: everything estimated has converged",
                   "turn": "TURN: a left and a right turn", "accelerate": "ACCELERATE and brake",
                   "climb": "CLIMB: a hill, up and down", "roll": "ROLL: a roll swing",
                   "drive": "DRIVE on: no manoeuvre does clearly better"}


class Unit:
    def __init__(self, out_base, extended, db):
        self.base = out_base
        self.dec = can2est.Decoder(out_base, extended, db)


def _v(unit, msg, sig, default=None):
    got = unit.dec.latest.get(msg)
    return got[1][sig] if got is not None else default


def _eta(x):
    if x is None:
        return "-"
    return "converged" if x == 0 else ("never at the recent motion" if x < 0 else f"about {x:.0f} s")


def unit_lines(unit, now):
    """The block of one unit, as lines of text."""
    lat = unit.dec.latest
    head = f"twinalign unit at 0x{unit.base:03X}"
    if not lat:
        return [head + ": no output frames yet"]
    age = now - max(t for t, _ in lat.values())
    t_ins = _v(unit, "TA_EstimatePsi", "Time_Tag_ms")
    head += (f"   estimate at INS time {t_ins / 1000.0:.1f} s" if t_ins is not None else "") + \
        (f"   SILENT for {age:.1f} s" if age > 2.0 else "")
    lines = [head, f"  {'angle':7s} {'estimate':>12s} {'sigma':>9s}  {'':9s}  time to converge"]
    valid = _v(unit, "TA_Guidance", "Guidance_Valid", 0)
    for name, sig, msg, conv, eta in AXES:
        v = _v(unit, msg, sig)
        s = _v(unit, "TA_Sigma", "Sigma_" + sig)
        c = _v(unit, "TA_Estimate", conv, 0)
        e = _v(unit, "TA_Guidance", eta) if valid else None
        lines.append(f"  {name:7s} {v if v is not None else float('nan'):+11.2f}\" "
                     f"{s if s is not None else float('nan'):8.2f}\"  "
                     f"{'CONVERGED' if c else 'not yet':9s}  {_eta(e)}")
    tm = lat.get("TA_Timing")
    if tm is not None:
        tm = tm[1]
        lv = _v(unit, "TA_Lever", "Lever_X"), _v(unit, "TA_Lever", "Lever_Y"), _v(unit, "TA_Lever", "Lever_Z")
        ls = (_v(unit, "TA_LeverSigma", "Sigma_Lever_X"), _v(unit, "TA_LeverSigma", "Sigma_Lever_Y"),
              _v(unit, "TA_LeverSigma", "Sigma_Lever_Z"))
        t_part = (f"time offset {tm['Time_Offset']:+.3f} ms (sigma {tm['Sigma_Time_Offset']:.3f}, "
                  f"{'converged' if tm['Conv_Time'] else 'not yet'})" if tm["Time_Estimated"]
                  else f"time offset {tm['Time_Offset']:+.3f} ms (held)")
        if None not in lv and None not in ls:
            l_part = (f"lever arm {lv[0]:+.3f} {lv[1]:+.3f} {lv[2]:+.3f} m (sigma "
                      f"{ls[0]:.3f} {ls[1]:.3f} {ls[2]:.3f}, "
                      + (("converged" if tm["Conv_Lever"] else "not yet") if tm["Lever_Estimated"]
                         else "held") + ")")
        else:
            l_part = "lever arm -"
        lines.append(f"  {t_part}   {l_part}")
        lines.append(f"  changes in service: {tm['Mount_Changes']} of the mounting, "
                     f"{tm['INS_Jumps']} jumps of a solution")
    st = lat.get("TA_Status")
    bits = []
    if st is not None:
        st = st[1]
        lines.append(f"  streams: INS1 {'alive' if st['INS1_Alive'] else 'SILENT'}, "
                     f"INS2 {'alive' if st['INS2_Alive'] else 'SILENT'}; filter "
                     f"{'healthy' if st['Healthy'] else 'NOT HEALTHY'}, model "
                     f"{'paper' if st['Model'] else 'dcm'}; {st['Epochs_Processed']} epochs, "
                     f"{st['Updates_Rejected']} updates rejected")
        bits += [b for b in STATUS_BITS if st.get(b)]
    else:
        lines.append("  streams: no TA_Status yet")
    if tm is not None:
        bits += [b for b in TIMING_BITS if tm.get(b)]
    lines.append("  status: " + (" ".join(b.upper() for b in bits) if bits else "no flag set"))
    if valid:
        word = can2est.MANOEUVRES[_v(unit, "TA_Guidance", "Next_Manoeuvre")]
        lines.append(f"  next manoeuvre: {MANOEUVRE_WORDS.get(word, word)}")
    else:
        lines.append("  next manoeuvre: not yet known" if "TA_Guidance" in lat
                     else "  next manoeuvre: - (no TA_Guidance on the bus)")
    lost = sum(unit.dec.res.lost.values())
    lines.append(f"  frames: {sum(unit.dec.res.frames.values())} received, {lost} lost "
                 "(rolling counters)")
    return lines


def screen_lines(units, t0, now, source, ended):
    out = [f"twinalign-monitor   {source}   elapsed {_clock(now - t0) if t0 is not None else '-'}"
           + ("   END OF CAPTURE" if ended else "")]
    for u in units:
        out.append("")
        out += unit_lines(u, now)
    out.append("")
    out.append("q quits (nothing is sent on the bus)")
    return out


def _clock(s):
    s = max(0, int(s))
    return f"{s // 3600:02d}:{s % 3600 // 60:02d}:{s % 60:02d}"


def summary(units, fmt):
    """What twinalign-export would write for each unit's last estimate (or why it would not)."""
    out = []
    for u in units:
        res = u.dec.close()
        out.append(f"unit at 0x{u.base:03X}:")
        if not res.rows:
            out.append("  no estimate received")
            continue
        # the last group with every message (a live bus may end inside one)
        width = max(len(r) for r in res.rows)
        rows = [r for r in res.rows if len(r) == width]
        est = {k: np.array([r[k] for r in rows], dtype=str if k == "next_manoeuvre" else float)
               for k in rows[-1]}
        i = len(rows) - 1
        try:
            why = export.problems(est, i)
            text, notes = export.render(export.calibration(est, i), fmt)
        except (export.ExportError, ValueError, KeyError) as e:
            out.append(f"  {e}")
            continue
        if why:
            out.append(f"  not for an INS yet (twinalign-export refuses it): {'; '.join(why)}; "
                       "the values as they stand:")
        out += ["  " + line for line in text.rstrip("\n").splitlines()]
        out += [f"  note: {n}" for n in notes]
    return "\n".join(out) + "\n"


class Source:
    """Messages from a capture (paced by its timestamps / speed; 0: as fast as read) or a live
    bus. next(timeout) returns a Message or None; .ended once a capture is exhausted."""

    def __init__(self, args):
        self.ended = False
        self.bus = None
        if args.log is not None:
            self.reader = iter(can.LogReader(str(args.log)))
            self.speed = args.speed
            self.wall0 = None
            self.cap0 = None
            self.name = f"capture {args.log.name}" + (f" at {args.speed:g}x" if args.speed > 0 else "")
            self.pending = None
        else:
            kw = {"interface": args.interface}
            if args.channel is not None:
                kw["channel"] = args.channel
            if args.bitrate is not None:
                kw["bitrate"] = args.bitrate
            # only twinalign's outputs, filtered where the interface can (the kernel, for
            # SocketCAN): the INSs' 1,800 frames/s would otherwise all pass through Python
            mask = 0x1FFFFFFF if args.extended else 0x7FF
            filters = [{"can_id": b + i, "can_mask": mask, "extended": args.extended}
                       for b in args.out_base for i in range(len(can2est.NAMES))]
            self.bus = can.Bus(receive_own_messages=False, can_filters=filters, **kw)
            self.name = f"{args.interface} {args.channel or ''}".strip()

    def next(self, timeout):
        if self.bus is not None:
            return self.bus.recv(timeout=timeout)
        if self.ended:
            time.sleep(timeout)
            return None
        if self.pending is None:
            self.pending = next(self.reader, None)
            if self.pending is None:
                self.ended = True
                return None
        m = self.pending
        if self.speed > 0:
            if self.wall0 is None:
                self.wall0, self.cap0 = time.monotonic(), m.timestamp
            due = self.wall0 + (m.timestamp - self.cap0) / self.speed
            wait = due - time.monotonic()
            if wait > 0:
                time.sleep(min(wait, timeout))
                if wait > timeout:
                    return None
        self.pending = None
        return m

    def close(self):
        if self.bus is not None:
            self.bus.shutdown()


def run(args, draw, poll_key):
    db = bus.load()
    units = [Unit(b, args.extended, db) for b in args.out_base]
    src = Source(args)
    t0 = t_now = None
    period = 1.0 / args.refresh
    next_draw = 0.0
    try:
        while True:
            wall = time.monotonic()
            deadline = wall + period
            while time.monotonic() < deadline:
                m = src.next(min(0.05, period))
                if m is None:
                    if src.ended:
                        break
                    continue
                t_now = m.timestamp
                t0 = t_now if t0 is None else t0
                for u in units:
                    u.dec.feed(m)
                if src.bus is None and src.speed <= 0 and time.monotonic() - wall > period:
                    break
            now = t_now if t_now is not None else 0.0
            if time.monotonic() >= next_draw or src.ended:
                draw(screen_lines(units, t0, now, src.name, src.ended), t_now)
                next_draw = time.monotonic() + period
            if poll_key():
                break
            if src.ended and args.exit_at_end:
                break
    finally:
        src.close()
    return units


def _curses_main(stdscr, args):
    curses.curs_set(0)
    stdscr.nodelay(True)

    def draw(lines, _t):
        stdscr.erase()
        h, w = stdscr.getmaxyx()
        for y, line in enumerate(lines[:h - 1]):
            stdscr.addnstr(y, 0, line, w - 1)
        stdscr.refresh()

    def key():
        k = stdscr.getch()
        return k in (ord("q"), ord("Q"))

    return run(args, draw, key)


def main(argv=None):
    p = argparse.ArgumentParser(prog="twinalign-monitor", description=__doc__.split(":", 1)[1].strip(),
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("-i", "--interface", default="socketcan",
                   help="python-can interface (default socketcan)")
    p.add_argument("-c", "--channel", help="its channel (e.g. can0, vcan0)")
    p.add_argument("-b", "--bitrate", type=int, help="bitrate, where the interface sets it")
    p.add_argument("--log", type=Path, help="read a capture (.log, .asc, .blf, ...) instead of a bus")
    p.add_argument("--speed", type=float, default=1.0,
                   help="--log: play it at this many times real time (0: as fast as it reads; "
                        "default 1)")
    p.add_argument("--out-base", type=lambda x: int(x, 0), action="append",
                   help="a unit's first output ID (repeatable: a block each; default 0x180)")
    p.add_argument("--extended", action="store_true", help="29-bit identifiers")
    p.add_argument("--refresh", type=float, default=4.0, help="screen refreshes a second (default 4)")
    p.add_argument("--format", default="json", choices=export.FORMATS,
                   help="the final summary's format (twinalign-export's; default json)")
    p.add_argument("--plain", action="store_true",
                   help="text lines, no full-screen view (also when stdout is not a terminal)")
    p.add_argument("--exit-at-end", action="store_true",
                   help="--log: quit at the end of the capture instead of waiting for q")
    args = p.parse_args(argv)
    if args.log is None and args.channel is None and args.interface == "socketcan":
        p.error("give -c/--channel (e.g. -c can0) or --log CAPTURE")
    if not 0 < args.refresh <= 50:
        p.error("--refresh: expected a rate in (0, 50]")
    if args.speed < 0:
        p.error("--speed: expected 0 or more")
    args.out_base = args.out_base or [0x180]
    if args.log is not None and not args.log.is_file():
        print(f"twinalign-monitor: error: {args.log}: no such file", file=sys.stderr)
        return 1
    try:
        if args.plain or not sys.stdout.isatty():
            last = [None]

            def draw(lines, t):
                if t is not None and (last[0] is None or t - last[0] >= 1.0):
                    last[0] = t
                    print("\n".join(lines), flush=True)

            if args.log is not None and not args.exit_at_end:
                args.exit_at_end = True      # nobody to press q
            units = run(args, draw, lambda: False)
        else:
            units = curses.wrapper(_curses_main, args)
    except (OSError, ValueError, can.CanError) as e:
        print(f"twinalign-monitor: error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        return 0
    sys.stdout.write(summary(units, args.format))
    return 0


if __name__ == "__main__":
    sys.exit(main())
