"""The estimate CSV of docs/conventions.md: reading it, scoring it against a truth.json, and
the convergence figures (the paper's Figs. 9 and 10).

    t,dtheta_arcsec,dgamma_arcsec,dpsi_arcsec,sigma_dtheta_arcsec,sigma_dgamma_arcsec,sigma_dpsi_arcsec[,...]
"""

import csv
import json

import numpy as np

AXES = ("dtheta", "dgamma", "dpsi")
FIRST_COLUMNS = ["t"] + [f"{a}_arcsec" for a in AXES] + [f"sigma_{a}_arcsec" for a in AXES]


# text columns (docs/conventions.md, guidance): kept as arrays of str
TEXT_COLUMNS = ("next_manoeuvre",)


def read(path):
    """Estimate CSV -> dict of column arrays (every column, the seven first ones checked);
    numbers as floats, the text columns (next_manoeuvre) as str."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows or rows[0][:7] != FIRST_COLUMNS:
        raise ValueError(f"{path}:1: header must start with {','.join(FIRST_COLUMNS)}")
    header = rows[0]
    body = rows[1:]
    for k, r in enumerate(body, start=2):
        if len(r) != len(header):
            raise ValueError(f"{path}:{k}: {len(r)} fields, the header has {len(header)}")
    out = {}
    for i, name in enumerate(header):
        col = [r[i] for r in body]
        if name in TEXT_COLUMNS:
            out[name] = np.array(col, dtype=str)
            continue
        try:
            out[name] = np.array([float(x) for x in col], dtype=float)
        except ValueError as e:
            raise ValueError(f"{path}: not a number: {e}") from None
    return out


def truth_angles(truth_path):
    """Misalignment (dtheta, dgamma, dpsi) in arcsec from a simulator truth.json."""
    with open(truth_path) as f:
        doc = json.load(f)
    m = doc["misalignment_arcsec"]
    return np.array([m[a] for a in AXES])


def errors(est, truth):
    """(t, error (N, 3), sigma (N, 3)) in seconds and arcsec."""
    t = est["t"]
    err = np.column_stack([est[f"{a}_arcsec"] for a in AXES]) - truth[None, :]
    sig = np.column_stack([est[f"sigma_{a}_arcsec"] for a in AXES])
    return t, err, sig


def at_time(t, values, when):
    """Row of values at the last estimate not after `when` (NaN before the first)."""
    i = np.searchsorted(t, when + 1e-9, side="right") - 1
    return values[i] if i >= 0 else np.full(values.shape[1:], np.nan)


def settle_time(t, err, bound):
    """Per axis, the first time after which |error| stays within bound (inf if never)."""
    out = []
    for k in range(err.shape[1]):
        outside = np.nonzero(np.abs(err[:, k]) > bound)[0]
        if len(outside) == 0:
            out.append(float(t[0]))
        elif outside[-1] == len(t) - 1:
            out.append(float("inf"))
        else:
            out.append(float(t[outside[-1] + 1]))
    return np.array(out)


def figures(est, truth, out_dir, title=""):
    """convergence.png (estimate +- 1 sigma, against the truth when there is one) and, with a
    truth, residual.png; return their paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = est["t"]
    value = np.column_stack([est[f"{a}_arcsec"] for a in AXES])
    sig = np.column_stack([est[f"sigma_{a}_arcsec"] for a in AXES])
    centre = value[-1] if truth is None else truth
    paths = []
    fig, axs = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    for k, ax in enumerate(axs):
        ax.fill_between(t, value[:, k] - sig[:, k], value[:, k] + sig[:, k], color="C0", alpha=0.25,
                        label="estimate +- 1 sigma")
        ax.plot(t, value[:, k], "C0", lw=1.2, label="estimate")
        if truth is not None:
            ax.axhline(truth[k], color="k", ls="--", lw=1.0, label="truth")
        late = value[len(t) // 4:, k] - centre[k]
        spread = np.abs(late) if truth is not None else sig[len(t) // 4:, k]
        span = max(5.0, 3 * float(np.nanmax(spread)))
        ax.set_ylim(centre[k] - span, centre[k] + span)
        ax.set_ylabel(f"{AXES[k]} [arcsec]")
        ax.grid(True, alpha=0.3)
    axs[0].legend(loc="upper right", fontsize=8)
    axs[0].set_title(f"Misalignment estimates {title}".strip())
    axs[-1].set_xlabel("time [s]")
    fig.tight_layout()
    paths.append(out_dir / "convergence.png")
    fig.savefig(paths[-1], dpi=110, metadata={"Software": None})
    plt.close(fig)
    if truth is None:
        return paths

    err = value - truth[None, :]
    fig, ax = plt.subplots(figsize=(9, 4.5))
    for k in range(3):
        ax.plot(t, err[:, k], lw=1.2, label=AXES[k])
    ax.set_yscale("symlog", linthresh=1.0)
    ax.axhspan(-1, 1, color="0.9", label="+-1 arcsec")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("estimate - truth [arcsec]")
    ax.grid(True, alpha=0.3)
    ax.legend()
    ax.set_title(f"Residual misalignment error {title}".strip())
    fig.tight_layout()
    paths.append(out_dir / "residual.png")
    fig.savefig(paths[-1], dpi=110, metadata={"Software": None})
    plt.close(fig)
    return paths
