"""The calibration drive, live (issue 28): the guidance, its columns, the bus, the guided drive and
the monitor as a person sees it.

The hint must be right where the answer is known: the observability analysis
(tests/python/test_observability.py) says which manoeuvre each axis lacks on the level and the
straight drives; once everything has converged the guide says none. Over 10 seeds each.
"""

import csv
import json
import shutil
import subprocess
import time

import numpy as np
import pytest

from twinalign import accuracy, estimate, guided, scenario

RUNNER = accuracy.ROOT / "build" / "twinalign-double"
VENV = accuracy.ROOT / ".venv" / "bin"
SEEDS = list(range(1, 11))
WORDS = {"none", "turn", "accelerate", "climb", "roll", "drive"}


def truncated(name, seconds):
    """A preset drive cut after its first segments that reach `seconds`."""
    doc = json.loads(scenario.preset_text(name))
    keep, t = [], 0.0
    for s in doc["segments"]:
        if t >= seconds:
            break
        keep.append(s)
        t += float(s["duration_s"])
    doc["segments"] = keep
    doc["name"] = f"{name}-{int(seconds)}s"
    return doc


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def run(d, *extra):
    """The runner with its guidance trace: (estimate rows, guidance cycles)."""
    subprocess.run([str(RUNNER), "--ins1", str(d / "ins1.csv"), "--ins2", str(d / "ins2.csv"),
                    "--out", str(d / "est.csv"), "--guidance", str(d / "guide.csv"), "-q", *extra],
                   check=True, capture_output=True, text=True, timeout=300)
    return rows(d / "est.csv"), rows(d / "guide.csv")


@pytest.fixture(scope="module")
def drives(tmp_path_factory):
    work = tmp_path_factory.mktemp("guidance")
    out = {}
    for name, seconds in (("level", 60), ("straight", 40), ("paper", 150)):
        dirs = accuracy.simulate_all(truncated(name, seconds), SEEDS, work, jobs=2)
        out[name] = [run(d) for d in dirs]
    return out


def test_columns_and_values(drives):
    for est, guide in drives["paper"]:
        assert list(est[0])[-4:] == ["next_manoeuvre", "eta_dtheta_s", "eta_dgamma_s", "eta_dpsi_s"]
        for r in est:
            assert r["next_manoeuvre"] in WORDS
            for a in ("dtheta", "dgamma", "dpsi"):
                eta = float(r[f"eta_{a}_s"])
                assert eta == -1 or eta >= 0
                if int(r["converged"]) & (1 << ("dtheta", "dgamma", "dpsi").index(a)):
                    assert eta == 0
        assert all(g["next_manoeuvre"] in WORDS for g in guide)


def test_level_asks_a_turn_for_dtheta_and_dgamma(drives):
    """No turn and no hill (the level drive's first 60 s): dtheta and dgamma stay at their prior
    whatever the speed does (the
    observability analysis: "add a turn"). The guide asks a turn for both, in every cycle after
    the first seconds, says the present motion never gets there, and that accelerating would
    not help them."""
    for est, guide in drives["level"]:
        late = [g for g in guide if float(g["t"]) >= 15]
        assert late
        for g in late:
            assert g["next_manoeuvre"] == "turn"
            assert g["best_dtheta"] == "turn" and g["best_dgamma"] == "turn"
            assert float(g["gain_turn_dtheta"]) > 1                # a turn would converge it
            assert float(g["gain_accelerate_dtheta"]) < 0.1
        assert float(est[-1]["eta_dtheta_s"]) == -1 and float(est[-1]["eta_dgamma_s"]) == -1
        assert int(est[-1]["converged"]) & 3 == 0


def test_straight_asks_a_turn_while_dpsi_lacks(drives):
    """Before the straight drive's first acceleration has made dpsi observable the guide asks a
    turn; for dpsi itself a turn, an acceleration or a hill would all do (each predicted to
    converge it within the horizon), driving on would not."""
    for est, guide in drives["straight"]:
        early = [g for g in guide if g["best_dpsi"] not in ("none", "drive") and float(g["t"]) < 15]
        assert early, "dpsi converged before the guide's first cycle"
        for g in early:
            assert g["next_manoeuvre"] == "turn"
            assert g["best_dpsi"] in ("turn", "accelerate", "climb")
            assert float(g["gain_turn_dpsi"]) > 1
            assert float(g["gain_drive_dpsi"]) < 1


def test_converged_says_none(drives):
    """The paper drive's first 150 s converge everything (angles, time offset, lever arm): the
    guide then says none; before the first turn it asked one."""
    for est, guide in drives["paper"]:
        last = est[-1]
        assert int(last["converged"]) == 7 and int(last["conv_time"]) and int(last["conv_lever"])
        assert last["next_manoeuvre"] == "none"
        assert all(float(last[f"eta_{a}_s"]) == 0 for a in ("dtheta", "dgamma", "dpsi"))
        before_turn = [g for g in guide if 15 <= float(g["t"]) < 45]
        assert before_turn and all(g["next_manoeuvre"] == "turn" for g in before_turn)


def test_guided_drive_is_shorter(tmp_path):
    """A slice of the bench's 10 seeds (twinalign-accuracy --guided --seeds 10): the guided drive
    reaches 1 arcsec on every axis before the paper drive does, and the predicted seconds to
    converge by the manoeuvre asked are within a factor of 2 of what then happens."""
    got = accuracy.evaluate_guided([1, 2], work=tmp_path, jobs=2)
    print(accuracy.fmt_guided(got))
    for r in got:
        assert r["guided_1as_s"] < r["paper_1as_s"]
        assert r["asked"] and r["asked"][0][1] == "turn"
        for t, asked, axis, pred, took in r["eta"]:
            assert took is not None and 0.5 <= took / pred <= 2.0, (t, asked, axis, pred, took)


def test_guidance_option_refused_for_transfer(tmp_path):
    r = subprocess.run([str(RUNNER), "--ins1", "x.csv", "--imu2", "y.csv", "--out",
                        str(tmp_path / "e.csv"), "--guidance", str(tmp_path / "g.csv")],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "no guide" in r.stderr


@pytest.fixture(scope="module")
def capture(tmp_path_factory):
    """The first 150 s of the paper drive as a CAN capture, through the runner's bus path: its
    estimate CSV, its output capture."""
    work = tmp_path_factory.mktemp("guidance-bus")
    d = accuracy.simulate_all(truncated("paper", 150), [1], work, jobs=1)[0]
    subprocess.run([str(VENV / "twinalign-ins2can"), "--ins1", str(d / "ins1.csv"), "--ins2",
                    str(d / "ins2.csv"), "--out", str(d / "in.log")], check=True,
                   capture_output=True, timeout=300)
    r = subprocess.run([str(RUNNER), "--log", str(d / "in.log"), "--out", str(d / "est.csv"),
                        "--out-log", str(d / "out.log")], check=True, capture_output=True,
                       text=True, timeout=300)
    assert "guidance: next none" in r.stdout
    return d


def test_bus_carries_the_guidance(capture):
    """TA_Guidance on the bus says what the estimate CSV says (can2est's columns, as last
    received: the frame goes with each 1 Hz status)."""
    d = capture
    subprocess.run([str(VENV / "twinalign-can2est"), str(d / "out.log"), "--out", str(d / "c.csv")],
                   check=True, capture_output=True, timeout=120)
    a, b = rows(d / "est.csv"), rows(d / "c.csv")
    assert list(b[0])[-4:] == ["next_manoeuvre", "eta_dtheta_s", "eta_dgamma_s", "eta_dpsi_s"]
    assert len(a) == len(b)
    same = sum(x["next_manoeuvre"] == y["next_manoeuvre"] for x, y in zip(a, b))
    assert same >= 0.97 * len(a)
    assert b[-1]["next_manoeuvre"] == "none" and a[-1]["next_manoeuvre"] == "none"


def _tmux(*args):
    return subprocess.run(["tmux", "-L", "twinalign-test", *args], capture_output=True, text=True,
                          timeout=30)


@pytest.mark.skipif(shutil.which("tmux") is None, reason="tmux missing (tools/setup installs it)")
def test_monitor_under_tmux(capture):
    """As a person sees it: twinalign-monitor on the capture in a terminal (tmux), its screen at
    the end of the capture against the last row of the estimate CSV; q quits and leaves what
    twinalign-export would write."""
    d = capture
    last = rows(d / "est.csv")[-1]
    _tmux("kill-server")
    try:
        _tmux("new-session", "-d", "-s", "mon", "-x", "140", "-y", "50",
              f"{VENV / 'twinalign-monitor'} --log {d / 'out.log'} --speed 0; sleep 60")
        screen = ""
        for _ in range(120):
            time.sleep(0.5)
            screen = _tmux("capture-pane", "-p", "-t", "mon").stdout
            if "END OF CAPTURE" in screen:
                break
        print(screen)
        assert "END OF CAPTURE" in screen
        for a in ("dtheta", "dgamma", "dpsi"):
            line = next(l for l in screen.splitlines() if l.strip().startswith(a + " "))
            value, sigma = (float(x.rstrip('"')) for x in line.split()[1:3])
            assert value == pytest.approx(float(last[f"{a}_arcsec"]), abs=0.006)
            assert sigma == pytest.approx(float(last[f"sigma_{a}_arcsec"]), abs=0.006)
            assert "CONVERGED" in line and line.rstrip().endswith("converged")
        assert "next manoeuvre: none" in screen
        assert "status: no flag set" in screen
        assert "0 lost" in screen
        _tmux("send-keys", "-t", "mon", "q")
        for _ in range(40):
            time.sleep(0.5)
            after = _tmux("capture-pane", "-p", "-S", "-", "-t", "mon").stdout
            if '"t_s"' in after:
                break
        assert '"t_s"' in after and "dtheta_arcsec" in after
    finally:
        _tmux("kill-server")


def test_report_has_the_timeline(capture, tmp_path):
    d = capture
    r = subprocess.run([str(VENV / "twinalign-report"), "--est", str(d / "est.csv"), "--truth",
                        str(d / "truth.json"), "--ins1", str(d / "ins1.csv"), "--ins2",
                        str(d / "ins2.csv"), "--out", str(tmp_path)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "guidance.png").stat().st_size > 10000
    est = estimate.read(d / "est.csv")
    assert est["next_manoeuvre"].dtype.kind == "U" and np.all(np.isfinite(est["eta_dpsi_s"]))


def test_monitor_plain_on_a_capture_cut_mid_group(capture, tmp_path):
    """Without a terminal it prints the view as text and, at the end, the export summary of the
    last complete output group, also when the capture ends inside one (a live bus does)."""
    lines = (capture / "out.log").read_text().splitlines(keepends=True)
    cut = tmp_path / "cut.log"
    cut.write_text("".join(lines[:-3]))
    r = subprocess.run([str(VENV / "twinalign-monitor"), "--log", str(cut), "--speed", "0"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert "twinalign unit at 0x180" in r.stdout and '"t_s"' in r.stdout
    assert "END OF CAPTURE" in r.stdout


@pytest.mark.parametrize("key,value,says", [
    ("guide.manoeuvres", "turn,bogus", "expected a list of turn, accelerate, climb, roll"),
    ("guide.step_s", "15", "out of range"),
    ("guide.turn_rate_dps", "fast", "expected a number"),
    ("guide.nonsense", "1", "unknown key"),
])
def test_guide_keys_refused_clearly(tmp_path, key, value, says):
    r = subprocess.run([str(RUNNER), "--ins1", "a.csv", "--ins2", "b.csv", "--out",
                        str(tmp_path / "e.csv"), "--set", f"{key}={value}"],
                       capture_output=True, text=True)
    assert r.returncode == 2 and says in r.stderr, r.stderr


def test_guide_step_longer_than_half_the_horizon_refused(tmp_path):
    r = subprocess.run([str(RUNNER), "--print-config", "--set", "guide.horizon_s=4",
                        "--set", "guide.step_s=3"], capture_output=True, text=True)
    assert r.returncode == 2 and "guide.step_s" in r.stderr, r.stderr
