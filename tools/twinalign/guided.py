"""A guided calibration drive in the simulator: a driver who does what the calibration asks.

The drive starts as the paper's (10 s standing, 11 s accelerating to 10 m/s). Then, again and
again: the drive so far is simulated (twinalign-sim's engine, the paper's IMUs and
misalignment), calibrated by the C runner with its guidance trace (--guidance), and the
manoeuvre the last guidance cycle asked for is appended, as a car within its limits drives it
(MANOEUVRES below: a left and a right turn of 90 deg in 10 s each, accelerating 1.4 m/s^2 and
braking, a hill of 5 deg up and down, a short roll swing, or a few seconds driving on), until the
guidance says none (everything converged) or max_s. The whole drive is then simulated once more
with drive_on_s more of driving on, and calibrated: its estimate CSV is what the accuracy
tool scores against the paper drive's.

Each re-simulation draws its noise afresh (the prefix of a longer drive is not the same sample
path): the driver decides on one sample of the drive so far, the score is of another. That is
what a driver deciding on the live data of one run would see in distribution.
"""

import csv
import json
import subprocess
from pathlib import Path

from . import scenario, sim

# the start: the paper's first two segments
START = [{"type": "static", "duration_s": 10},
         {"type": "accelerate", "duration_s": 11, "speed_change_mps": 10}]
# each manoeuvre as a car drives it (docs/scenarios.md segments)
MANOEUVRES = {
    "turn": [{"type": "turn", "duration_s": 10, "angle_deg": -90},
             {"type": "turn", "duration_s": 10, "angle_deg": 90}],
    "accelerate": [{"type": "accelerate", "duration_s": 7, "speed_change_mps": 10},
                   {"type": "decelerate", "duration_s": 7, "speed_change_mps": 10}],
    "climb": [{"type": "pitch", "duration_s": 4, "angle_deg": 5},
              {"type": "cruise", "duration_s": 4},
              {"type": "pitch", "duration_s": 8, "angle_deg": -10},
              {"type": "cruise", "duration_s": 4},
              {"type": "pitch", "duration_s": 4, "angle_deg": 5}],
    "roll": [{"type": "roll", "duration_s": 2, "angle_deg": 2},
             {"type": "roll", "duration_s": 4, "angle_deg": -4},
             {"type": "roll", "duration_s": 2, "angle_deg": 2}],
    "drive": [{"type": "cruise", "duration_s": 5}],
}


def drive_length(segments):
    return sum(float(s["duration_s"]) for s in segments)


def _doc(base, segments, name):
    doc = json.loads(scenario.preset_text(base)) if isinstance(base, str) else json.loads(json.dumps(base))
    doc["name"] = name
    doc["segments"] = segments
    doc.pop("events", None)
    return doc


def _run(runner, d, extra=()):
    cmd = [str(runner), "--ins1", str(d / "ins1.csv"), "--ins2", str(d / "ins2.csv"),
           "--out", str(d / "est.csv"), "--guidance", str(d / "guide.csv"), "-q", *extra]
    subprocess.run(cmd, check=True, capture_output=True, text=True, timeout=600)


def _last_row(path):
    """The last row of a CSV (an estimate or a guidance trace), or None."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return rows[-1] if rows else None


def converged_all(row):
    return (int(row["converged"]) == 7 and int(row["conv_time"]) == 1 and
            int(row["conv_lever"]) == 1)


def guided_drive(runner, work, seed, base="paper", max_s=300.0, drive_on_s=60.0, extra=()):
    """Drive as the guidance asks, then drive on for drive_on_s; returns {"dir": folder of the
    final run (ins1/ins2/truth, est.csv, guide.csv), "timeline": [(t, manoeuvre asked, the
    guidance row)], "done_s": when the guidance said none (None: not within max_s),
    "length_s"}."""
    work = Path(work)
    segments = list(START)
    timeline = []
    step = 0
    done = None
    while True:
        d = work / f"step{step:02d}"
        res = sim.simulate(scenario.parse(_doc(base, segments, f"guided-{seed}")), seed=seed)
        sim.write_outputs(res, d)
        _run(runner, d, extra)
        t_end = drive_length(segments)
        last = _last_row(d / "guide.csv")
        asked = last["next_manoeuvre"] if last is not None else "drive"
        if asked == "none" and converged_all(_last_row(d / "est.csv")):
            done = t_end
            break
        if t_end >= max_s:
            break
        timeline.append((t_end, asked, last))
        segments = segments + json.loads(json.dumps(MANOEUVRES.get(asked, MANOEUVRES["drive"])))
        step += 1
    # then driving on (scored: the error must stay within its bound)
    segments = segments + [{"type": "cruise", "duration_s": float(drive_on_s)}]
    d = work / "final"
    res = sim.simulate(scenario.parse(_doc(base, segments, f"guided-{seed}")), seed=seed)
    sim.write_outputs(res, d)
    _run(runner, d, extra)
    return {"dir": d, "timeline": timeline, "done_s": done, "length_s": drive_length(segments)}


def eta_check(timeline, est_path, axes=("dtheta", "dgamma", "dpsi")):
    """For each manoeuvre asked with an angle not converged: the guidance's predicted seconds
    to converge it if the manoeuvre is driven (eta_asked_*), against the seconds from the
    manoeuvre's start to the angle's converged flag in the final run. [(t, manoeuvre, axis,
    predicted, actual)]."""
    with open(est_path, newline="") as f:
        rows = list(csv.DictReader(f))
    t = [float(r["t"]) for r in rows]
    conv = [int(r["converged"]) for r in rows]
    out = []
    for t0, asked, g in timeline:
        if g is None or asked in ("none", "drive"):
            continue
        for k, a in enumerate(axes):
            pred = float(g[f"eta_asked_{a}_s"])
            if pred <= 0:
                continue
            done = next((ti for ti, c in zip(t, conv) if ti >= t0 and c & (1 << k)), None)
            out.append((t0, asked, a, pred, None if done is None else done - t0))
    return out
