"""twinalign-can2est: the calibration outputs of a CAN capture -> the estimate CSV.

Reads any capture python-can reads (.log candump, .asc, .blf, ...), decodes twinalign's output
messages with cantools from dbc/twinalign.dbc, and writes one estimate row per output cycle
(TA_Estimate, TA_EstimatePsi and TA_Sigma with the same rolling counter): the seven columns
of docs/conventions.md, then converged (bit 0 dtheta, 1 dgamma, 2 dpsi) and healthy, and, when
the capture carries TA_Timing, TA_Lever and TA_LeverSigma, the time offset and lever arm columns
of docs/conventions.md (time_offset_ms ... sigma_lever_z_m) and conv_time, conv_lever,
time_unaligned, as twinalign's estimate CSV has them (at the bus's resolution), and last
inconsistent: TA_Status's Inconsistent bit as last received before the row (0 before any), with
TA_Timing's Change_Pending (a jump being told apart: inconsistent too), and with TA_Timing
mount_changes and ins_jumps (its saturating counts of changes in service) and unoriented
(transfer alignment: the slave's orientation not yet found), and, when the capture carries
TA_Guidance, next_manoeuvre,eta_dtheta_s,eta_dgamma_s,eta_dpsi_s as last received before the
row (drive and -1 before the first prediction, as twinalign's rows have them). The time
is TA_EstimatePsi's Time_Tag_ms (the INS1 time tag of the estimate; millisecond resolution).
Gaps in a message's 4-bit rolling counter are counted as lost frames and reported.
"""

import argparse
import sys
from pathlib import Path

import can

from . import bus

NAMES = ("TA_Estimate", "TA_EstimatePsi", "TA_Sigma", "TA_Status", "TA_CompAttitude", "TA_CompRoll",
         "TA_Timing", "TA_Lever", "TA_LeverSigma", "TA_Guidance")
GUIDE_COLUMNS = ("next_manoeuvre", "eta_dtheta_s", "eta_dgamma_s", "eta_dpsi_s")
# Next_Manoeuvre's words, by value, from the DBC's VAL_ table
MANOEUVRES = tuple(str(c) for _, c in sorted(
    bus.load().get_message_by_name("TA_Guidance").get_signal_by_name("Next_Manoeuvre").choices.items()))
BASE = ("TA_Estimate", "TA_EstimatePsi", "TA_Sigma")
TIMING = ("TA_Timing", "TA_Lever", "TA_LeverSigma")
HEADER = ("t,dtheta_arcsec,dgamma_arcsec,dpsi_arcsec,sigma_dtheta_arcsec,sigma_dgamma_arcsec,"
          "sigma_dpsi_arcsec,converged,healthy")
TIMING_COLUMNS = ("time_offset_ms", "sigma_time_offset_ms", "lever_x_m", "lever_y_m", "lever_z_m",
                  "sigma_lever_x_m", "sigma_lever_y_m", "sigma_lever_z_m", "conv_time", "conv_lever",
                  "time_unaligned")


class Outputs:
    """The decoded output traffic of a capture."""

    def __init__(self):
        self.rows = []          # dicts, one per complete output cycle
        self.status = []        # (capture time, decoded TA_Status)
        self.comp = []          # (capture time, heading, pitch, roll) [deg]
        self.lost = {n: 0 for n in NAMES}
        self.inconsistent = 0   # TA_Status's Inconsistent bit, as last received
        self.frames = {n: 0 for n in NAMES}
        self.guidance = None    # TA_Guidance as last received (None: none in the capture)


class Decoder:
    """The output frames of one twinalign unit (base ID out_base), fed one python-can Message at
    a time: rows, status and the rest accumulate in .res (an Outputs); .latest holds each
    message's last decoded signals (what a live view shows)."""

    def __init__(self, out_base=0x180, extended=False, db=None):
        db = db or bus.load()
        self.msgs = {out_base + i: db.get_message_by_name(n) for i, n in enumerate(NAMES)}
        self.extended = extended
        self.res = Outputs()
        self.latest = {}
        self.last_rc = {}
        self.pending = {}
        self.comp_att = None

    def feed(self, m):
        """Take one message; returns the name of the twinalign message it was, or None."""
        res = self.res
        if m.is_error_frame or m.is_remote_frame or bool(m.is_extended_id) != self.extended:
            return None
        spec = self.msgs.get(m.arbitration_id)
        if spec is None or len(m.data) != 8:
            return None
        v = spec.decode(bytes(m.data), decode_choices=False)
        name = spec.name
        rc = v["Rolling_Counter"]
        if name in self.last_rc and rc != (self.last_rc[name] + 1) % 16:
            res.lost[name] += (rc - self.last_rc[name] - 1) % 16
        self.last_rc[name] = rc
        res.frames[name] += 1
        self.latest[name] = (m.timestamp, v)
        if name == "TA_Status":
            res.status.append((m.timestamp, v))
            res.inconsistent = v["Inconsistent"]
        elif name == "TA_Guidance":
            res.guidance = v
        elif name == "TA_CompAttitude":
            self.comp_att = (rc, v)
        elif name == "TA_CompRoll":
            if self.comp_att is not None and self.comp_att[0] == rc:
                res.comp.append((m.timestamp, self.comp_att[1]["Heading"],
                                 self.comp_att[1]["Pitch"], v["Roll"]))
        else:
            if name == "TA_Estimate":      # a new group: the ones before it are complete
                for k in [k for k in self.pending if k != rc]:
                    _finish(res, self.pending.pop(k))
            self.pending.setdefault(rc, {})[name] = v
        return name

    def close(self):
        """The groups still open are complete: finish them. Returns .res."""
        for k in list(self.pending):
            _finish(self.res, self.pending.pop(k))
        return self.res


def read(path, out_base=0x180, extended=False):
    """Decode the output frames of capture `path`; returns an Outputs."""
    dec = Decoder(out_base, extended)
    with can.LogReader(str(path)) as reader:
        for m in reader:
            dec.feed(m)
    return dec.close()


def _finish(res, got):
    """One output group -> an estimate row (only with its three estimate frames)."""
    if not all(n in got for n in BASE):
        return
    e, p, s = got["TA_Estimate"], got["TA_EstimatePsi"], got["TA_Sigma"]
    row = {"t": p["Time_Tag_ms"] / 1000.0,
           "dtheta_arcsec": e["DTheta"], "dgamma_arcsec": e["DGamma"], "dpsi_arcsec": p["DPsi"],
           "sigma_dtheta_arcsec": s["Sigma_DTheta"], "sigma_dgamma_arcsec": s["Sigma_DGamma"],
           "sigma_dpsi_arcsec": s["Sigma_DPsi"],
           "converged": e["Conv_Theta"] | (e["Conv_Gamma"] << 1) | (e["Conv_Psi"] << 2),
           "healthy": e["Healthy"], "inconsistent": res.inconsistent}
    if all(n in got for n in TIMING):
        tm, lv, ls = got["TA_Timing"], got["TA_Lever"], got["TA_LeverSigma"]
        row.update({"time_offset_ms": tm["Time_Offset"], "sigma_time_offset_ms": tm["Sigma_Time_Offset"],
                    "lever_x_m": lv["Lever_X"], "lever_y_m": lv["Lever_Y"], "lever_z_m": lv["Lever_Z"],
                    "sigma_lever_x_m": ls["Sigma_Lever_X"], "sigma_lever_y_m": ls["Sigma_Lever_Y"],
                    "sigma_lever_z_m": ls["Sigma_Lever_Z"], "conv_time": tm["Conv_Time"],
                    "conv_lever": tm["Conv_Lever"], "time_unaligned": tm["Time_Unaligned"],
                    "mount_changes": tm["Mount_Changes"], "ins_jumps": tm["INS_Jumps"],
                    "unoriented": tm.get("Unoriented", 0)})
        row["inconsistent"] |= tm["Change_Pending"]
    if res.guidance is not None:
        g = res.guidance
        row.update({"next_manoeuvre": MANOEUVRES[g["Next_Manoeuvre"]] if g["Guidance_Valid"]
                    else "drive", "eta_dtheta_s": g["Eta_DTheta"] if g["Guidance_Valid"] else -1,
                    "eta_dgamma_s": g["Eta_DGamma"] if g["Guidance_Valid"] else -1,
                    "eta_dpsi_s": g["Eta_DPsi"] if g["Guidance_Valid"] else -1})
    res.rows.append(row)


def write_csv(rows, fp):
    timing = any("time_offset_ms" in r for r in rows)
    guided = any("next_manoeuvre" in r for r in rows)
    fp.write(HEADER + ("," + ",".join(TIMING_COLUMNS) if timing else "") + ",inconsistent" +
             (",mount_changes,ins_jumps,unoriented" if timing else "") +
             ("," + ",".join(GUIDE_COLUMNS) if guided else "") + "\n")
    for r in rows:
        line = (f"{r['t']:.3f},{r['dtheta_arcsec']:.2f},{r['dgamma_arcsec']:.2f},"
                f"{r['dpsi_arcsec']:.2f},{r['sigma_dtheta_arcsec']:.2f},"
                f"{r['sigma_dgamma_arcsec']:.2f},{r['sigma_dpsi_arcsec']:.2f},"
                f"{r['converged']},{r['healthy']}")
        if timing:
            if "time_offset_ms" in r:
                line += (f",{r['time_offset_ms']:.3f},{r['sigma_time_offset_ms']:.3f}," +
                         ",".join(f"{r[c]:.4f}" for c in TIMING_COLUMNS[2:8]) +
                         f",{r['conv_time']},{r['conv_lever']},{r['time_unaligned']}")
            else:
                line += ",nan" * 8 + ",0,0,0"
        line += f",{r['inconsistent']}"
        if timing:
            line += f",{r.get('mount_changes', 0)},{r.get('ins_jumps', 0)},{r.get('unoriented', 0)}"
        if guided:
            line += (f",{r.get('next_manoeuvre', 'drive')},{r.get('eta_dtheta_s', -1)},"
                     f"{r.get('eta_dgamma_s', -1)},{r.get('eta_dpsi_s', -1)}")
        fp.write(line + "\n")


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
