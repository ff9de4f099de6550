"""The bus contract (dbc/twinalign.dbc) seen from Python: loading, bus load, the signal table.

Worst-case bit stuffing (classic CAN, Davis et al. 2007): a frame of n data bytes takes
g + 8n + 13 + floor((g + 8n - 1) / 4) bit times, g = 34 for 11-bit and 54 for 29-bit IDs.
"""

from pathlib import Path

import cantools

ROOT = Path(__file__).resolve().parents[2]
DBC = ROOT / "dbc" / "twinalign.dbc"


def load(path=DBC):
    return cantools.database.load_file(str(path), strict=True)


def frame_bits(n_bytes, extended):
    g = 54 if extended else 34
    return g + 8 * n_bytes + 13 + (g + 8 * n_bytes - 1) // 4


def bus_load(db, bitrate=1_000_000, extended=False):
    """Fraction of the bus the DBC's cyclic messages take at their GenMsgCycleTime."""
    bits = sum(1000.0 / m.cycle_time * frame_bits(m.length, extended)
               for m in db.messages if m.cycle_time)
    return bits / bitrate


def signal_table(db):
    """Markdown table of every message and signal (dbc/README.md holds it)."""
    rows = ["| ID | message | period | signal | bits | LSB | unit | range |",
            "|---|---|---|---|---|---|---|---|"]
    for m in sorted(db.messages, key=lambda m: m.frame_id):
        for i, s in enumerate(m.signals):
            head = (f"0x{m.frame_id:03X}", m.name, f"{m.cycle_time} ms") if i == 0 else ("", "", "")
            sign = "s" if s.is_signed else "u"
            rows.append(f"| {head[0]} | {head[1]} | {head[2]} | {s.name} | {s.start}:{s.length}{sign} | "
                        f"{s.scale:g} | {s.unit or ''} | {s.minimum:.12g} .. {s.maximum:.12g} |")
    return "\n".join(rows) + "\n"
