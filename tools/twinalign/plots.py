"""The simulator's figures: trajectory, attitude and speed (the paper's Figs. 6-8)."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import earth  # noqa: E402
from .rotation import dcm_to_attitude  # noqa: E402

_META = {"Software": None}   # no version stamp: same inputs, same bytes


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata=_META)
    plt.close(fig)


def simulation_figures(res, out_dir):
    """Write trajectory.png, attitude.png, speed.png; return their paths."""
    t = res.t_true
    run = res.ins1
    lat0, lon0 = run.true_lat[0], run.true_lon[0]
    rm, rn = earth.radii(lat0)
    north = (run.true_lat - lat0) * (rm + run.true_alt[0])
    east = (run.true_lon - lon0) * (rn + run.true_alt[0]) * np.cos(lat0)
    paths = []

    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4.5), gridspec_kw={"width_ratios": [1.3, 1]})
    ax.plot(east, north, lw=1.5)
    ax.plot(east[0], north[0], "go", label="start")
    ax.plot(east[-1], north[-1], "rs", label="end")
    ax.set_xlabel("east [m]")
    ax.set_ylabel("north [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend()
    ax.set_title(f"Vehicle trajectory ({res.scenario.name})")
    ax2.plot(t, run.true_alt, lw=1.2)
    ax2.set_xlabel("time [s]")
    ax2.set_ylabel("altitude [m]")
    ax2.grid(True, alpha=0.3)
    ax2.set_title("Altitude")
    paths.append(out_dir / "trajectory.png")
    _save(fig, paths[-1])

    roll, pitch, heading = dcm_to_attitude(run.true_C_bn)
    heading = heading.copy()
    heading[1:][np.abs(np.diff(heading)) > 180.0] = np.nan   # no vertical line at 0/360
    fig, axs = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
    for ax, y, name in zip(axs, (pitch, roll, heading), ("pitch [deg]", "roll [deg]", "heading [deg]")):
        ax.plot(t, y, lw=1.2)
        ax.set_ylabel(name)
        ax.grid(True, alpha=0.3)
    axs[0].set_title("Attitude of the vehicle")
    axs[-1].set_xlabel("time [s]")
    paths.append(out_dir / "attitude.png")
    _save(fig, paths[-1])

    fig, ax = plt.subplots(figsize=(9, 4.5))
    for i, name in enumerate(("east", "north", "up")):
        ax.plot(t, run.true_v_n[:, i], lw=1.2, label=f"V {name}")
    ax.plot(t, np.linalg.norm(run.true_v_n, axis=1), "k--", lw=1.0, label="speed")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("velocity [m/s]")
    ax.grid(True, alpha=0.3)
    ax.legend()
    ax.set_title("Vehicle speed")
    paths.append(out_dir / "speed.png")
    _save(fig, paths[-1])
    return paths
