"""INS output CSV of docs/conventions.md: one row per INS epoch.

    t,lat_deg,lon_deg,alt_m,vel_e,vel_n,vel_u,roll_deg,pitch_deg,heading_deg
"""

import numpy as np

HEADER = "t,lat_deg,lon_deg,alt_m,vel_e,vel_n,vel_u,roll_deg,pitch_deg,heading_deg"
COLUMNS = HEADER.split(",")
# 1e-10 deg = 3.6e-7 arcsec for angles and ~1e-5 m for lat/lon; 1e-7 m/s; 0.1 mm height.
_FMT = ["%.6f", "%.10f", "%.10f", "%.4f", "%.7f", "%.7f", "%.7f", "%.10f", "%.10f", "%.10f"]


def write(path, t, lat_deg, lon_deg, alt_m, v_n, roll_deg, pitch_deg, heading_deg):
    cols = np.column_stack([t, lat_deg, lon_deg, alt_m, v_n[:, 0], v_n[:, 1], v_n[:, 2],
                            roll_deg, pitch_deg, heading_deg])
    # heading printed as 360.0000000000 after rounding would break the 0..360 range
    cols[:, 9] = np.where(np.round(cols[:, 9], 10) >= 360.0, 0.0, cols[:, 9])
    np.savetxt(path, cols, fmt=_FMT, delimiter=",", header=HEADER, comments="")


def read(path):
    """Read an INS CSV into a dict of column arrays; raises ValueError naming line/column."""
    with open(path) as f:
        header = f.readline().strip()
        if header != HEADER:
            raise ValueError(f"{path}:1: header must be '{HEADER}', got '{header}'")
        rows = []
        for lineno, line in enumerate(f, start=2):
            parts = line.strip().split(",")
            if parts == [""]:
                continue
            if len(parts) != len(COLUMNS):
                raise ValueError(f"{path}:{lineno}: expected {len(COLUMNS)} columns, got {len(parts)}")
            try:
                rows.append([float(x) for x in parts])
            except ValueError:
                col = next(i for i, x in enumerate(parts) if not _is_float(x))
                raise ValueError(f"{path}:{lineno}:{col + 1}: {COLUMNS[col]}: not a number: "
                                 f"{parts[col]!r}") from None
    data = np.array(rows, dtype=float).reshape(-1, len(COLUMNS))
    return {c: data[:, i] for i, c in enumerate(COLUMNS)}


def _is_float(x):
    try:
        float(x)
        return True
    except ValueError:
        return False
