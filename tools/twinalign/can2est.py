"""twinalign-can2est: the calibration outputs of a CAN capture -> the estimate CSV.

Reads any capture python-can reads (.log candump, .asc, .blf, ...), decodes twinalign's output
messages with cantools from dbc/twinalign.dbc, and writes one estimate row per output cycle
(TA_Estimate, TA_EstimatePsi and TA_Sigma with the same rolling counter): the seven columns
of docs/conventions.md, then converged (bit 0 dtheta, 1 dgamma, 2 dpsi) and healthy. The time
is TA_EstimatePsi's Time_Tag_ms (the INS1 time tag of the estimate; millisecond resolution).
Gaps in a message's 4-bit rolling counter are counted as lost frames and reported.
"""

import argparse
import sys
from pathlib import Path

import can

from . import bus

NAMES = ("TA_Estimate", "TA_EstimatePsi", "TA_Sigma", "TA_Status", "TA_CompAttitude", "TA_CompRoll")
HEADER = ("t,dtheta_arcsec,dgamma_arcsec,dpsi_arcsec,sigma_dtheta_arcsec,sigma_dgamma_arcsec,"
          "sigma_dpsi_arcsec,converged,healthy")


class Outputs:
    """The decoded output traffic of a capture."""

    def __init__(self):
        self.rows = []          # dicts, one per complete output cycle
        self.status = []        # (capture time, decoded TA_Status)
        self.comp = []          # (capture time, heading, pitch, roll) [deg]
        self.lost = {n: 0 for n in NAMES}
        self.frames = {n: 0 for n in NAMES}


def read(path, out_base=0x180, extended=False):
    """Decode the output frames of capture `path`; returns an Outputs."""
    db = bus.load()
    msgs = {out_base + i: db.get_message_by_name(n) for i, n in enumerate(NAMES)}
    res = Outputs()
    last_rc = {}
    pending = {}
    comp_att = None
    with can.LogReader(str(path)) as reader:
        for m in reader:
            if m.is_error_frame or m.is_remote_frame or bool(m.is_extended_id) != extended:
                continue
            spec = msgs.get(m.arbitration_id)
            if spec is None or len(m.data) != 8:
                continue
            v = spec.decode(bytes(m.data), decode_choices=False)
            name = spec.name
            rc = v["Rolling_Counter"]
            if name in last_rc and rc != (last_rc[name] + 1) % 16:
                res.lost[name] += (rc - last_rc[name] - 1) % 16
            last_rc[name] = rc
            res.frames[name] += 1
            if name == "TA_Status":
                res.status.append((m.timestamp, v))
            elif name == "TA_CompAttitude":
                comp_att = (rc, v)
            elif name == "TA_CompRoll":
                if comp_att is not None and comp_att[0] == rc:
                    res.comp.append((m.timestamp, comp_att[1]["Heading"], comp_att[1]["Pitch"],
                                     v["Roll"]))
            else:
                pending.setdefault(rc, {})[name] = v
                got = pending[rc]
                if len(got) == 3:
                    e, p, s = got["TA_Estimate"], got["TA_EstimatePsi"], got["TA_Sigma"]
                    res.rows.append({
                        "t": p["Time_Tag_ms"] / 1000.0,
                        "dtheta_arcsec": e["DTheta"], "dgamma_arcsec": e["DGamma"],
                        "dpsi_arcsec": p["DPsi"],
                        "sigma_dtheta_arcsec": s["Sigma_DTheta"],
                        "sigma_dgamma_arcsec": s["Sigma_DGamma"],
                        "sigma_dpsi_arcsec": s["Sigma_DPsi"],
                        "converged": e["Conv_Theta"] | (e["Conv_Gamma"] << 1) | (e["Conv_Psi"] << 2),
                        "healthy": e["Healthy"]})
                    del pending[rc]
    return res


def write_csv(rows, fp):
    fp.write(HEADER + "\n")
    for r in rows:
        fp.write(f"{r['t']:.3f},{r['dtheta_arcsec']:.2f},{r['dgamma_arcsec']:.2f},"
                 f"{r['dpsi_arcsec']:.2f},{r['sigma_dtheta_arcsec']:.2f},"
                 f"{r['sigma_dgamma_arcsec']:.2f},{r['sigma_dpsi_arcsec']:.2f},"
                 f"{r['converged']},{r['healthy']}\n")


def main(argv=None):
    p = argparse.ArgumentParser(prog="twinalign-can2est", description=__doc__.split(":", 1)[1].strip(),
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("capture", type=Path, help="CAN capture (.log, .asc, .blf, ...)")
    p.add_argument("--out", default="-", help="estimate CSV to write (default: stdout)")
    p.add_argument("--out-base", type=lambda x: int(x, 0), default=0x180,
                   help="first output ID (default 0x180)")
    p.add_argument("--extended", action="store_true", help="29-bit identifiers")
    args = p.parse_args(argv)
    try:
        res = read(args.capture, args.out_base, args.extended)
    except (OSError, ValueError) as e:
        print(f"twinalign-can2est: error: {args.capture}: {e}", file=sys.stderr)
        return 1
    if not res.rows:
        print(f"twinalign-can2est: error: {args.capture}: no twinalign output frames "
              f"(IDs from 0x{args.out_base:X}{', 29-bit' if args.extended else ''})", file=sys.stderr)
        return 1
    try:
        if args.out == "-":
            write_csv(res.rows, sys.stdout)
        else:
            with open(args.out, "w") as fp:
                write_csv(res.rows, fp)
    except OSError as e:
        print(f"twinalign-can2est: error: {e}", file=sys.stderr)
        return 1
    lost = sum(res.lost.values())
    print(f"twinalign-can2est: {len(res.rows)} estimates, {len(res.status)} status frames, "
          f"{lost} frames lost (rolling counters)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
