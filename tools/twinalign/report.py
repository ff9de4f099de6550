"""twinalign-report: the evaluation report of a calibration run, as figures and one page.

Takes an estimate CSV (twinalign --out) and, when there are, the simulator's truth.json and the
two INS CSVs, and writes into --out: convergence.png (estimates with +-1 sigma; the paper's
Fig. 9), residual.png (estimate - truth; Fig. 10), attitude_difference.png (INS2 against INS1
before and after compensating the final estimate; Fig. 14), time_lever.png (the time offset and
the lever arm with +-1 sigma, and their truth, when the estimate has them), biases.png (transfer
alignment, `twinalign --imu2`: the slave IMU's gyro and accelerometer bias estimates with +-1
sigma and the truth's constants), changes.png (when the drive had changes in service or the
run counted any: the error against the truth in force with +-1 sigma, the simulated changes and
jumps and when the run found or absorbed them), guidance.png (when the estimate has the
guidance columns: each angle's sigma against the manoeuvre the guidance asked, and, with the INS
CSVs, what was driven: heading rate, acceleration, pitch and roll), and index.md / index.html. With
changes in the truth, the table's truth is the one in force at the end.
"""

import argparse
import html
import sys
from pathlib import Path

import numpy as np

from . import estimate, ins_csv
from .events import truth_series
from .rotation import attitude_to_dcm, dcm_to_euler, misalignment_to_dcm

ARCSEC = 180.0 * 3600.0 / np.pi


def attitude_differences(ins1, ins2, angles_arcsec, step=20):
    """(t, before (N,3), after (N,3)): pitch, roll, heading of INS2 minus INS1 [arcsec], raw and
    with INS2 compensated into b1 by the estimate (C_b2^n C_hat^T), every step-th epoch."""
    a, b = ins_csv.read(ins1), ins_csv.read(ins2)
    n = min(len(a["t"]), len(b["t"]))
    if not np.allclose(a["t"][:n], b["t"][:n], atol=1e-6):
        raise ValueError(f"{ins1} and {ins2} do not share their time tags")
    sel = slice(0, n, step)
    c1 = attitude_to_dcm(a["roll_deg"][sel], a["pitch_deg"][sel], a["heading_deg"][sel])
    c2 = attitude_to_dcm(b["roll_deg"][sel], b["pitch_deg"][sel], b["heading_deg"][sel])
    c_hat = misalignment_to_dcm(*(np.asarray(angles_arcsec) / ARCSEC))

    def euler(c):
        psi, th, ga = dcm_to_euler(c)
        return np.column_stack([th, ga, -psi])        # pitch, roll, heading (rad)

    e1 = euler(c1)

    def diff(e):
        d = e - e1
        d[:, 1:] = (d[:, 1:] + np.pi) % (2 * np.pi) - np.pi
        return d * ARCSEC

    return a["t"][sel], diff(euler(c2)), diff(euler(c2 @ c_hat.T))


def figure_attitude(t, before, after, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(3, 2, figsize=(11, 7.5), sharex=True)
    for k, name in enumerate(("pitch", "roll", "heading")):
        axs[k, 0].plot(t, before[:, k], "C3", lw=1.0)
        axs[k, 0].set_ylabel(f"{name} [arcsec]")
        axs[k, 1].plot(t, after[:, k], "C2", lw=1.0)
        for ax in axs[k]:
            ax.grid(True, alpha=0.3)
        axs[k, 1].set_title(f"after: peak-to-peak {np.ptp(after[:, k]):.2f} arcsec", fontsize=9)
    axs[0, 0].set_title("INS2 - INS1 before compensation", fontsize=10)
    fig.suptitle("Attitude difference before and after compensating the estimate (Fig. 14)")
    axs[-1, 0].set_xlabel("time [s]")
    axs[-1, 1].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)
    return path


def figure_time_lever(est, truth_path, path):
    """Time offset [ms] and lever arm [m] with +-1 sigma (and the truth of truth.json)."""
    import json

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    dt_true, lever_true = None, None
    if truth_path is not None:
        doc = json.loads(Path(truth_path).read_text())
        dt_true = 1e3 * float(doc.get("time_offset_s", 0.0))
        lever_true = list(doc.get("lever_arm_m", [0.0, 0.0, 0.0]))
    t = est["t"]
    fig, axs = plt.subplots(4, 1, figsize=(9, 9), sharex=True)
    series = [("time_offset_ms", "sigma_time_offset_ms", "time offset [ms]", dt_true)]
    series += [(f"lever_{a}_m", f"sigma_lever_{a}_m", f"lever {a} [m]",
                lever_true[i] if lever_true else None) for i, a in enumerate("xyz")]
    for ax, (col, sig, label, true) in zip(axs, series):
        ax.plot(t, est[col], "C0", lw=1.2, label="estimate")
        ax.fill_between(t, est[col] - est[sig], est[col] + est[sig], color="C0", alpha=0.25,
                        label="+-1 sigma")
        if true is not None:
            ax.axhline(true, color="k", ls="--", lw=0.8, label="truth")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        lo, hi = np.percentile(est[col][len(t) // 10:], [1, 99]) if len(t) > 10 else (est[col].min(), est[col].max())
        pad = max(hi - lo, 1e-3) * 2
        ax.set_ylim(lo - pad, hi + pad)
    axs[0].legend(loc="upper right", fontsize=8)
    axs[0].set_title("INS2's time offset and lever arm (INS1's body frame)", fontsize=10)
    axs[-1].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)
    return path


def figure_biases(est, truth_path, path):
    """Transfer alignment: the slave's bias estimates with +-1 sigma, and the truth's constants."""
    import json

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    tdoc = json.loads(Path(truth_path).read_text()) if truth_path else None
    true = (tdoc or {}).get("ins2", {}).get("imu_errors", {})
    fig, axs = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    for ax, key, unit, tkey, scale in ((axs[0], "bg", "deg/h", "gyro_bias_dph", 1.0),
                                       (axs[1], "ba", "mg", "accel_bias_ug", 1e-3)):
        for k, c in enumerate("xyz"):
            v, s_ = est[f"{key}_{c}_{'dph' if key == 'bg' else 'mg'}"], est[f"sigma_{key}_{c}_{'dph' if key == 'bg' else 'mg'}"]
            ax.plot(est["t"], v, f"C{k}", lw=1.2, label=f"{c}")
            ax.fill_between(est["t"], v - s_, v + s_, color=f"C{k}", alpha=0.2)
            if tkey in true:
                ax.axhline(true[tkey][k] * scale, color=f"C{k}", ls="--", lw=0.8)
        ax.set_ylabel(f"{'gyro' if key == 'bg' else 'accelerometer'} bias [{unit}]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")
    axs[0].set_title("Slave IMU biases (+-1 sigma; dashed: the truth's constants)", fontsize=10)
    axs[1].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)
    return path


def truth_events(tdoc):
    """[(t_s, label)] of the simulated changes in service (truth.json)."""
    out = []
    for c in (tdoc.get("misalignment_changes") or [])[1:]:
        out.append((float(c["t_s"]), "INS2's mounting turned"))
    for c in (tdoc.get("lever_arm_changes") or [])[1:]:
        out.append((float(c["t_s"]), "INS2 moved (lever arm)"))
    for j in tdoc.get("ins_jumps") or []:
        out.append((float(j["t_s"]), f"INS{j['ins']}'s solution jumped"))
    return sorted(out)


def run_events(est):
    """[(t_s, label)] of the changes the run counted: the rows where a count went up."""
    out = []
    for col, label in (("mount_changes", "change found"), ("ins_jumps", "jump absorbed")):
        if col in est:
            for i in np.flatnonzero(np.diff(est[col]) > 0):
                out.append((float(est["t"][i + 1]), label))
    return sorted(out)


def figure_changes(est, tdoc, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = est["t"]
    fig, axes = plt.subplots(3, 1, figsize=(9, 6.5), sharex=True)
    truth = truth_series(tdoc, t)[0] if tdoc is not None else None
    for k, (ax, a) in enumerate(zip(axes, estimate.AXES)):
        v, sg = est[f"{a}_arcsec"], est[f"sigma_{a}_arcsec"]
        e = v - truth[:, k] if truth is not None else v - v[-1]
        ax.fill_between(t, -sg, sg, color="0.85", lw=0, label="+-1 sigma")
        ax.plot(t, e, "C0", lw=1.0, label="estimate - truth in force" if truth is not None
                else "estimate - final estimate")
        lim = max(3.0, 4 * float(np.nanmedian(sg[len(sg) // 2:])))
        ax.set_ylim(-lim, lim)
        ax.set_ylabel(f"{a} [arcsec]")
        ax.grid(True, alpha=0.3)
        for tt, label in truth_events(tdoc or {}):
            ax.axvline(tt, color="C3", ls="--", lw=1, label=label if k == 0 else None)
        for tt, label in run_events(est):
            ax.axvline(tt, color="C2" if label == "change found" else "C1", lw=1,
                       label=label if k == 0 else None)
    axes[0].legend(fontsize=7, loc="upper right", ncol=2)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle("Changes in service: what happened and what the run made of it", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)
    return path


GUIDE_COLOURS = {"turn": "C1", "accelerate": "C2", "climb": "C4", "roll": "C5", "drive": "0.85",
                 "none": "white"}


def asked_spans(t, asked):
    """[(t0, t1, manoeuvre)] of the runs of equal next_manoeuvre."""
    spans, k0 = [], 0
    for k in range(1, len(t) + 1):
        if k == len(t) or asked[k] != asked[k0]:
            spans.append((float(t[k0]), float(t[min(k, len(t) - 1)]), str(asked[k0])))
            k0 = k
    return spans


def figure_guidance(est, ins1, path):
    """The manoeuvres asked (shaded) against each angle's sigma, and what was driven."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = est["t"]
    n = 3 if ins1 is not None else 1
    fig, axs = plt.subplots(n, 1, figsize=(9, 3 + 2 * n), sharex=True, squeeze=False)
    axs = axs[:, 0]
    seen = set()
    for t0, t1, what in asked_spans(t, est["next_manoeuvre"]):
        for ax in axs:
            ax.axvspan(t0, t1, color=GUIDE_COLOURS.get(what, "0.5"), alpha=0.3, lw=0,
                       label=f"asked: {what}" if what not in seen and ax is axs[0] else None)
        seen.add(what)
    for k, a in enumerate(estimate.AXES):
        axs[0].semilogy(t, np.maximum(est[f"sigma_{a}_arcsec"], 1e-3), f"C{k}" if k else "k",
                        lw=1.2, label=f"sigma {a}")
    axs[0].axhline(1.0, color="k", ls=":", lw=0.8)
    axs[0].set_ylabel("sigma [arcsec]")
    axs[0].legend(loc="upper right", fontsize=7, ncol=2)
    axs[0].set_title("The manoeuvres asked (shaded) and the sigmas")
    if ins1 is not None:
        a = ins_csv.read(ins1)
        ti, step = a["t"], 20
        sel = slice(0, len(ti), step)
        hdg = np.unwrap(np.radians(a["heading_deg"]))
        hdg_rate = np.degrees(np.gradient(hdg, ti))
        speed = np.hypot(a["vel_e"], a["vel_n"])
        accel = np.gradient(speed, ti)
        axs[1].plot(ti[sel], hdg_rate[sel], "C1", lw=1, label="heading rate [deg/s]")
        axs[1].plot(ti[sel], accel[sel], "C2", lw=1, label="acceleration [m/s^2]")
        axs[1].legend(loc="upper right", fontsize=7)
        axs[1].set_ylabel("driven")
        axs[2].plot(ti[sel], a["pitch_deg"][sel], "C4", lw=1, label="pitch [deg]")
        axs[2].plot(ti[sel], a["roll_deg"][sel], "C5", lw=1, label="roll [deg]")
        axs[2].legend(loc="upper right", fontsize=7)
        axs[2].set_ylabel("driven")
    for ax in axs:
        ax.grid(True, alpha=0.3)
    axs[-1].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)
    return path


def write_page(out, rows, figures, title):
    md = [f"# {title}", "", "| axis | estimate [arcsec] | sigma [arcsec] | truth [arcsec] | error [arcsec] | converged |",
          "|---|---|---|---|---|---|"]
    for r in rows:
        md.append("| " + " | ".join(r) + " |")
    md.append("")
    for f in figures:
        md += [f"![{f.stem}]({f.name})", ""]
    (out / "index.md").write_text("\n".join(md))
    cells = "".join("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in r) + "</tr>" for r in rows)
    imgs = "".join(f'<p><img src="{html.escape(f.name)}" alt="{html.escape(f.stem)}"></p>' for f in figures)
    (out / "index.html").write_text(
        f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>"
        "<style>body{font-family:sans-serif;max-width:1150px;margin:auto}td,th{padding:4px 10px;"
        "border-bottom:1px solid #ddd}img{max-width:100%}</style></head><body>"
        f"<h1>{html.escape(title)}</h1><table><tr><th>axis</th><th>estimate [arcsec]</th>"
        "<th>sigma [arcsec]</th><th>truth [arcsec]</th><th>error [arcsec]</th><th>converged</th></tr>"
        f"{cells}</table>{imgs}</body></html>\n")


def main(argv=None):
    p = argparse.ArgumentParser(prog="twinalign-report", description=__doc__.split(":", 1)[1].strip(),
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--est", required=True, type=Path, help="estimate CSV")
    p.add_argument("--truth", type=Path, help="truth.json of twinalign-sim")
    p.add_argument("--ins1", type=Path, help="INS1 CSV (with --ins2: the Fig. 14 comparison)")
    p.add_argument("--ins2", type=Path)
    p.add_argument("--out", required=True, type=Path, help="report folder (created)")
    p.add_argument("--title", default="twinalign calibration report")
    args = p.parse_args(argv)
    if (args.ins1 is None) != (args.ins2 is None):
        p.error("--ins1 and --ins2 go together")
    try:
        est = estimate.read(args.est)
        if len(est["t"]) == 0:
            raise ValueError(f"{args.est}: no estimate rows")
        truth = estimate.truth_angles(args.truth) if args.truth else None
        import json
        tdoc = json.loads(args.truth.read_text()) if args.truth else None
        args.out.mkdir(parents=True, exist_ok=True)
        figures = []
        figures += estimate.figures(est, truth, args.out)
        changed = tdoc is not None and bool(truth_events(tdoc))
        if changed or run_events(est):
            figures.append(figure_changes(est, tdoc, args.out / "changes.png"))
        if changed:     # the table against the truth in force at the end
            truth = truth_series(tdoc, est["t"][-1:])[0][0]
        final = np.array([est[f"{a}_arcsec"][-1] for a in estimate.AXES])
        if args.ins1:
            t, before, after = attitude_differences(args.ins1, args.ins2, final)
            figures.append(figure_attitude(t, before, after, args.out / "attitude_difference.png"))
        if "time_offset_ms" in est:
            figures.append(figure_time_lever(est, args.truth, args.out / "time_lever.png"))
        if "bg_x_dph" in est:
            figures.append(figure_biases(est, args.truth, args.out / "biases.png"))
        if "next_manoeuvre" in est:
            figures.append(figure_guidance(est, args.ins1, args.out / "guidance.png"))
    except (OSError, ValueError, KeyError) as e:
        print(f"twinalign-report: error: {e}", file=sys.stderr)
        return 1
    conv = int(est["converged"][-1]) if "converged" in est else 0
    rows = []
    for k, a in enumerate(estimate.AXES):
        rows.append([a, f"{final[k]:.3f}", f"{est[f'sigma_{a}_arcsec'][-1]:.3f}",
                     f"{truth[k]:.3f}" if truth is not None else "-",
                     f"{final[k] - truth[k]:+.3f}" if truth is not None else "-",
                     "yes" if conv & (1 << k) else "no"])
    if "time_offset_ms" in est:
        import json
        tdoc = json.loads(args.truth.read_text()) if args.truth else None
        items = [("time offset [ms]", "time_offset_ms", "sigma_time_offset_ms", "conv_time",
                  1e3 * float(tdoc.get("time_offset_s", 0.0)) if tdoc else None)]
        items += [(f"lever {a} [m]", f"lever_{a}_m", f"sigma_lever_{a}_m", "conv_lever",
                   float(tdoc.get("lever_arm_m", [0, 0, 0])[i]) if tdoc else None) for i, a in enumerate("xyz")]
        for label, col, sig, flag, true in items:
            v = est[col][-1]
            rows.append([label, f"{v:.4f}", f"{est[sig][-1]:.4f}", f"{true:.4f}" if true is not None else "-",
                         f"{v - true:+.4f}" if true is not None else "-",
                         "yes" if flag in est and est[flag][-1] else "no"])
    if "bg_x_dph" in est:      # transfer alignment: the slave's biases
        import json
        true = (json.loads(args.truth.read_text()) if args.truth else {}).get("ins2", {}).get("imu_errors", {})
        for key, unit, tkey, scale in (("bg", "dph", "gyro_bias_dph", 1.0), ("ba", "mg", "accel_bias_ug", 1e-3)):
            for k, c in enumerate("xyz"):
                v, sg = est[f"{key}_{c}_{unit}"][-1], est[f"sigma_{key}_{c}_{unit}"][-1]
                tv = true[tkey][k] * scale if tkey in true else None
                rows.append([f"{'gyro' if key == 'bg' else 'accel'} bias {c} [{'deg/h' if key == 'bg' else 'mg'}]",
                             f"{v:.3f}", f"{sg:.3f}", f"{tv:.3f}" if tv is not None else "-",
                             f"{v - tv:+.3f}" if tv is not None else "-", "-"])
    if changed or run_events(est):
        for tt, label in truth_events(tdoc or {}) + run_events(est):
            rows.append([label, f"at {tt:.1f} s", "-", "-", "-", "-"])
    write_page(args.out, rows, figures, args.title)
    for f in figures + [args.out / "index.html"]:
        print(f"wrote {f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
