"""Never a confident wrong answer: the reproducers of tests/data/findings (copies of
shared/fuzz-findings) and the bad inputs around them, each a regression test.

A bad input ends with a clear error (file:line:col, exit status) or a status that says what is
known: no NaN ever leaves as an estimate, a jump in time keeps the estimate, a failed run leaves
no partial output, and a NaN state is never saved."""

import math
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from twinalign import estimate
from test_daemon_cli import run_briefly

ROOT = Path(__file__).resolve().parents[2]
RUNNER = ROOT / "build" / "twinalign"
F = ROOT / "tests" / "data" / "findings" / "cli"


def run(*args, prog=RUNNER, timeout=60):
    return subprocess.run([str(prog), *map(str, args)], capture_output=True, text=True,
                          timeout=timeout)


MANOEUVRES = ("none", "turn", "accelerate", "climb", "roll", "drive")


def rows(path):
    """The estimate CSV as an array (every column numeric; next_manoeuvre by its DBC value)."""
    lines = Path(path).read_text().splitlines()
    assert lines[0].startswith("t,dtheta_arcsec")
    return np.array([[float(MANOEUVRES.index(x)) if x in MANOEUVRES else float(x)
                      for x in l.split(",")] for l in lines[1:]])


def assert_never_confident_nan(a):
    """Every row finite; converged only where healthy and sigma below the 2 arcsec default."""
    assert np.isfinite(a).all()
    conv, healthy, sigma = a[:, 7].astype(int), a[:, 8].astype(int), a[:, 4:7]
    for axis in range(3):
        on = (conv >> axis) & 1 == 1
        assert (healthy[on] == 1).all()
        assert (sigma[on, axis] < 2.0).all()


def test_both_streams_jump_3e6_s(tmp_path):
    out, state = tmp_path / "e.csv", tmp_path / "s.state"
    r = run("--ins1", F / "ins1_jump3e6.csv", "--ins2", F / "ins2_jump3e6.csv", "--out", out,
            "--rate", "0", "--state-out", state)
    assert r.returncode == 0, r.stderr
    assert "1 gaps" in r.stdout and "healthy" in r.stdout and "NOT healthy" not in r.stdout
    a = rows(out)
    assert_never_confident_nan(a)
    assert (a[:, 8] == 1).all()
    jump = np.argmax(np.diff(a[:, 0]) > 1e6)
    assert jump > 0
    # the estimate is kept across the jump (one fusion later), not poisoned
    assert np.abs(a[jump + 1, 1:4] - a[jump, 1:4]).max() < 1.0
    # the saved state is a good one: the daemon resumes it
    rc, err, _ = run_briefly("-i", "vcan0", "--state-file", state)
    assert rc == 0 and "resumed from" in err, err


def test_the_same_jump_as_a_capture(tmp_path):
    out, log = tmp_path / "e.csv", tmp_path / "o.log"
    r = run("--log", F / "cap_jump3e6.log", "--out", out, "--out-log", log)
    assert r.returncode == 0, r.stderr
    assert_never_confident_nan(rows(out))
    dec = subprocess.run([str(ROOT / ".venv" / "bin" / "twinalign-can2est"), str(log), "--out",
                          str(tmp_path / "can.csv")], capture_output=True, text=True)
    assert dec.returncode == 0, dec.stderr
    est = estimate.read(tmp_path / "can.csv")
    assert len(est["t"]) > 10
    for axis, name in enumerate(("dtheta", "dgamma", "dpsi")):
        assert np.isfinite(est[f"{name}_arcsec"]).all()
        on = (est["converged"].astype(int) >> axis) & 1 == 1
        assert (est[f"sigma_{name}_arcsec"][on] < 2.0).all()
        assert (est[f"sigma_{name}_arcsec"] > 0).all()       # never "sigma 0"


def test_time_base_switches_to_unix_time(tmp_path):
    out = tmp_path / "e.csv"
    r = run("--ins1", F / "ins1_jump1p7e9.csv", "--ins2", F / "ins2_jump1p7e9.csv",
            "--rate", "0", "--out", out)
    assert r.returncode == 0, r.stderr
    a = rows(out)
    assert_never_confident_nan(a)
    assert a[-1, 0] > 1.6e9 and a[-1, 8] == 1


@pytest.mark.parametrize("ins1, ins2, where", [
    ("ins1_tneg9e12.csv", "ins2_tneg9e12.csv", "ins1_tneg9e12.csv:2:1: t: time -9e+12 out of range"),
    ("ins1_t1e300.csv", "ins2_ok.csv", "ins1_t1e300.csv:2:1: t: time 1e+300 out of range"),
])
def test_times_out_of_range_are_errors(tmp_path, ins1, ins2, where):
    r = run("--ins1", F / ins1, "--ins2", F / ins2, "--out", tmp_path / "o.csv", timeout=20)
    assert r.returncode == 1 and where in r.stderr, r.stderr
    assert not (tmp_path / "o.csv").exists() and not (tmp_path / "o.csv.tmp").exists()


def test_no_epoch_accepted_is_an_error(tmp_path):
    out = tmp_path / "o.csv"
    r = run("--ins1", F / "ins1_lat95.csv", "--ins2", F / "ins2_ok.csv", "--out", out)
    assert r.returncode == 1 and "no epoch accepted" in r.stderr, r.stderr
    assert not out.exists()


def test_a_failed_run_leaves_no_partial_output(tmp_path):
    bad = tmp_path / "bad.csv"
    lines = (F / "ins2_ok.csv").read_text().splitlines()
    lines[5] = "oops"
    bad.write_text("\n".join(lines) + "\n")
    out = tmp_path / "e.csv"
    out.write_text("an earlier result\n")
    r = run("--ins1", F / "ins1_ok.csv", "--ins2", bad, "--out", out, "--state-out",
            tmp_path / "s.state")
    assert r.returncode == 1 and "bad.csv:6:1" in r.stderr, r.stderr
    assert out.read_text() == "an earlier result\n"          # kept, not half overwritten
    assert not (tmp_path / "e.csv.tmp").exists() and not (tmp_path / "s.state").exists()


def test_outputs_never_overwrite_inputs(tmp_path):
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    shutil.copy(F / "ins1_ok.csv", a)
    shutil.copy(F / "ins2_ok.csv", b)
    before = a.read_bytes()
    r = run("--ins1", a, "--ins2", b, "--out", a)
    assert r.returncode == 2 and "--out" in r.stderr and "--ins1" in r.stderr
    r = run("--ins1", a, "--ins2", b, "--out", tmp_path / "e.csv", "--state-out", b)
    assert r.returncode == 2 and "--state-out" in r.stderr
    assert a.read_bytes() == before
    cap = tmp_path / "c.log"
    shutil.copy(F / "cap_jump3e6.log", cap)
    r = run("--log", cap, "--out-log", cap)
    assert r.returncode == 2 and "--out-log" in r.stderr
    assert cap.read_bytes() == (F / "cap_jump3e6.log").read_bytes()


# The findings are blobs of version 2 (before the time-offset and lever-arm states): every one is
# now "not a state of this build"; the same damage to a state of this build is named as such.
@pytest.mark.parametrize("name, why", [("corrupt.state", "not a state of this build"),
                                       ("trunc.state", "not a state of this build"),
                                       ("float.state", "not a state of this build"),
                                       ("nan.state", "not a state of this build")])
def test_bad_state_files_are_ignored(tmp_path, name, why):
    f = tmp_path / "x.state"
    shutil.copy(F / name, f)
    rc, err, _ = run_briefly("-i", "vcan0", "--state-file", f)
    assert rc == 0 and "ignored" in err and why in err, err
    assert f.read_bytes() == (F / name).read_bytes()


@pytest.mark.parametrize("damage, why", [("corrupt", "corrupt"), ("truncate", "truncated")])
def test_damaged_state_of_this_build_is_ignored(tmp_path, damage, why):
    good = tmp_path / "good.state"
    r = run("--ins1", F / "ins1_ok.csv", "--ins2", F / "ins2_ok.csv", "--out", tmp_path / "e.csv",
            "--state-out", good)
    assert r.returncode == 0, r.stderr
    blob = bytearray(good.read_bytes())
    if damage == "corrupt":
        blob[len(blob) // 2] ^= 0x40
    else:
        blob = blob[: len(blob) - 7]
    f = tmp_path / "x.state"
    f.write_bytes(bytes(blob))
    rc, err, _ = run_briefly("-i", "vcan0", "--state-file", f)
    assert rc == 0 and "ignored" in err and why in err, err
    assert f.read_bytes() == bytes(blob)


def test_daemon_cleans_a_stale_temporary_and_says_what_it_saved(tmp_path):
    state = tmp_path / "d.state"
    stale = tmp_path / "d.state.tmp"
    stale.write_bytes(b"half a state")
    rc, err, _ = run_briefly("-i", "vcan0", "--state-file", state)
    assert rc == 0 and not stale.exists() and "removed" in err, err
    assert "nothing to save" in err and "state saved" not in err


# ---- every setting at both ends of its range: never a NaN ----------------------------------

def real_keys():
    src = (ROOT / "src" / "core" / "settings" / "key_rows.h").read_text()
    return re.findall(r'REAL\((\w+), \d, \d+, "[^"]*", ([^,]+), ([^,]+), ([^,]+),', src)


@pytest.fixture(scope="module")
def drive30(tmp_path_factory):
    d = tmp_path_factory.mktemp("d30")
    from twinalign import scenario, sim
    sim.write_outputs(sim.simulate(scenario.load("paper"), seed=3), d)
    for name in ("ins1", "ins2"):
        lines = (d / f"{name}.csv").read_text().splitlines()[:6001]
        (d / f"{name}_30.csv").write_text("\n".join(lines) + "\n")
    return d


@pytest.mark.parametrize("scalar", ["float", "double"])
def test_every_setting_at_its_limits_gives_no_nan(drive30, tmp_path, scalar):
    prog = ROOT / "build" / f"twinalign-{scalar}"
    keys = real_keys()
    assert len(keys) >= 17
    for key, _, lo, hi in keys:
        for v in (lo, hi):
            extra = []
            if key == "rate_hz" and float(v) < 10:
                extra = ["--set", "max_gap_s=2"]        # the rule between the two
            if key == "max_gap_s" and float(v) < 0.005:
                extra = ["--set", "rate_hz=10000"]
            out = tmp_path / "e.csv"
            r = run("--ins1", drive30 / "ins1_30.csv", "--ins2", drive30 / "ins2_30.csv", "--out",
                    out, "--rate", "0", "--set", f"{key}={v}", *extra, prog=prog)
            assert r.returncode == 0, (key, v, r.stderr)
            a = rows(out)
            assert np.isfinite(a).all(), (key, v)
            assert (a[-1:, 8] == 1).all(), (key, v)
