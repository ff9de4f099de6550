"""The offline runner `twinalign` and the calibration accuracy on simulated drives.

The accuracy bar (issue "Calibration core"): with the dcm model in double, per-axis RMS error
over 10 seeds of the paper scenario <= 0.3 arcsec at 300 s and below 1 arcsec from 100 s on,
with a sigma consistent with the errors, and the same with misalignments of 1-3 deg.
"""

import subprocess

import numpy as np
import pytest

from twinalign import accuracy, estimate, ins_csv, scenario, sim
from twinalign.rotation import attitude_to_dcm, dcm_to_attitude, dcm_to_rotvec, rotvec_to_dcm

from conftest import preset_doc

RUNNER = {s: accuracy.ROOT / "build" / f"twinalign-{s}" for s in ("float", "double")}
SEEDS = list(range(1, 11))


@pytest.fixture(scope="session")
def work(tmp_path_factory):
    return tmp_path_factory.mktemp("acc")


@pytest.fixture(scope="session")
def paper_results(work):
    return accuracy.evaluate(preset_doc("paper"), SEEDS, work=work)


@pytest.fixture(scope="session")
def large_results(work):
    return accuracy.evaluate(accuracy.large_misalignment_doc(), SEEDS[:4], models=("dcm",), work=work)


def _rms_after(results_key, work, name, seeds, t0=100.0):
    """Worst, over output times >= t0, of the per-axis RMS over seeds."""
    model, scalar = results_key
    per = []
    for s in seeds:
        d = work / f"{name}-seed{s}"
        est = estimate.read(d / f"est-{model}-{scalar}.csv")
        t, e, _ = estimate.errors(est, estimate.truth_angles(d / "truth.json"))
        per.append(e[t >= t0])
    n = min(len(p) for p in per)
    stack = np.array([p[:n] for p in per])
    return np.max(np.sqrt(np.mean(stack**2, axis=0)), axis=0)


def test_accuracy_bar_dcm_double(paper_results, work):
    m = paper_results[("dcm", "double")]
    print(accuracy.fmt_table(paper_results, "paper, 10 seeds (arcsec)"))
    assert np.all(np.array(m["rms"][300.0]) <= 0.3), m["rms"][300.0]
    worst = _rms_after(("dcm", "double"), work, "paper", SEEDS)
    print(f"worst per-axis RMS from 100 s on: {worst}")
    assert np.all(worst < 1.0)


# dpsi's sigma rests on the attitude differences, whose configured noise (1 arcsec, 1 mm/s: the
# filter never takes data to be better than configured) is far above the simulated outputs': its
# NEES sits below the band since the vertical velocity difference is a known input (0.16 over
# ten seeds; before, 0.44, the unmodelled coupling's error filling the gap). Pessimistic is
# allowed there; overconfident nowhere.
NEES_LOW = np.array([0.2, 0.2, 0.05])


def test_sigma_is_consistent_with_the_errors(paper_results):
    for key in (("dcm", "double"), ("dcm", "float")):
        nees = np.array(paper_results[key]["nees_after_100s"])
        assert np.all((nees > NEES_LOW) & (nees < 3.0)), (key, nees)


def test_paper_model_converges_and_its_gap_is_small_here(paper_results):
    dcm = np.array(paper_results[("dcm", "double")]["rms"][600.0])
    pap = np.array(paper_results[("paper", "double")]["rms"][600.0])
    print(f"RMS at 600 s, dcm {dcm}, paper {pap}, gap {pap - dcm}")
    assert np.all(pap < 0.5)
    assert np.all(np.abs(pap - dcm) < 0.1)     # a near-level drive: the two models agree


def test_the_batched_fusion_keeps_every_epochs_information(paper_results, work, tmp_path):
    """Issue 16: fusing averages of fuse_every epochs (the default) is as accurate as fusing
    every epoch: per-axis RMS within 1.1x at 200 s and 600 s, NEES in the 95 % band, and each
    seed's error within 0.015 arcsec of it. Before the propagation took C_b1^n at its interval's
    middle, a batch lagged it by half its length: 4 epochs were 0.08 arcsec off on seed 2."""
    runner = RUNNER["double"]
    base, every, truths = [], [], []
    for s in SEEDS:
        d = work / f"paper-seed{s}"
        out = tmp_path / f"every-{s}.csv"
        subprocess.run([str(runner), "--ins1", str(d / "ins1.csv"), "--ins2", str(d / "ins2.csv"),
                        "--out", str(out), "-q", "--set", "fuse_every=1"], check=True)
        base.append(estimate.read(d / "est-dcm-double.csv"))
        every.append(estimate.read(out))
        truths.append(estimate.truth_angles(d / "truth.json"))
    m_base = paper_results[("dcm", "double")]
    m_every = accuracy.score(every, truths)
    lo, hi = accuracy.nees_band(len(SEEDS))
    for t in (200.0, 600.0):
        b, e = np.array(m_base["rms"][t]), np.array(m_every["rms"][t])
        print(f"RMS at {t:.0f} s: default {b}, every epoch {e}")
        assert np.all(b <= 1.1 * e), (t, b, e)
        for est_b, est_e, truth in zip(base, every, truths):
            tb, eb, _ = estimate.errors(est_b, truth)
            te, ee, _ = estimate.errors(est_e, truth)
            gap = np.abs(estimate.at_time(tb, eb, t) - estimate.at_time(te, ee, t))
            assert np.all(gap < 0.015), (t, gap)
    nees = np.array(m_base["nees"][600.0])
    assert np.all((nees > np.array([lo, lo, NEES_LOW[2]])) & (nees < hi)), (nees, lo, hi)


def test_float_follows_double(work, paper_results):
    for s in SEEDS:
        d = work / f"paper-seed{s}"
        a = estimate.read(d / "est-dcm-double.csv")
        b = estimate.read(d / "est-dcm-float.csv")
        diff = max(abs(a[f"{k}_arcsec"][-1] - b[f"{k}_arcsec"][-1]) for k in estimate.AXES)
        assert diff < 0.3, (s, diff)


def test_large_misalignment_as_accurate(large_results):
    for key, m in large_results.items():
        print(key, m["rms"])
        assert np.all(np.array(m["rms"][300.0]) <= 0.3), (key, m["rms"][300.0])
        assert np.all(np.array(m["nees_after_100s"]) < 3.0)


@pytest.fixture(scope="session")
def level_run(work):
    d = work / "level-seed1"
    if not (d / "truth.json").is_file():
        sim.write_outputs(sim.simulate(scenario.load("level"), seed=1), d)
    est = accuracy.run_one(d, "dcm", "double")
    return est


def test_unobservable_axes_are_not_flagged_converged(level_run):
    conv = level_run["converged"].astype(int)
    assert not np.any(conv & 1), "dtheta flagged converged without turns or hills"
    assert not np.any(conv & 2), "dgamma flagged converged without turns or hills"
    assert level_run["sigma_dtheta_arcsec"][-1] > 5 and level_run["sigma_dgamma_arcsec"][-1] > 5


def _run(*args, scalar="double"):
    return subprocess.run([str(RUNNER[scalar]), *map(str, args)], capture_output=True, text=True)


@pytest.fixture(scope="session")
def short_data(tmp_path_factory):
    d = tmp_path_factory.mktemp("short")
    doc = preset_doc("paper")
    doc["segments"] = doc["segments"][:5]
    sim.write_outputs(sim.simulate(scenario.parse(doc), seed=3), d)
    return d


def test_runner_summary_and_output(short_data, tmp_path):
    out = tmp_path / "est.csv"
    r = _run("--ins1", short_data / "ins1.csv", "--ins2", short_data / "ins2.csv", "--out", out)
    assert r.returncode == 0, r.stderr
    assert "paired (" in r.stdout and "dpsi" in r.stdout
    est = estimate.read(out)
    assert list(est)[:7] == estimate.FIRST_COLUMNS
    assert np.allclose(np.diff(est["t"][:-1]), 0.1, atol=1e-6)    # 10 Hz by default
    n = len(est["t"])
    r = _run("--ins1", short_data / "ins1.csv", "--ins2", short_data / "ins2.csv", "--out", out, "--rate", "1")
    assert r.returncode == 0
    assert abs(len(estimate.read(out)["t"]) - n / 10) <= 2


def test_runner_interpolates_ins2_between_its_epochs(short_data, tmp_path):
    """INS2 logged half a period later than INS1: the runner brings it back by interpolation."""
    a = ins_csv.read(short_data / "ins2.csv")
    t = a["t"]
    tm = t[:-1] + 0.0025
    c = attitude_to_dcm(a["roll_deg"], a["pitch_deg"], a["heading_deg"])
    step = dcm_to_rotvec(np.swapaxes(c[:-1], -1, -2) @ c[1:])
    cm = c[:-1] @ rotvec_to_dcm(0.5 * step)
    roll, pitch, heading = dcm_to_attitude(cm)
    mid = {k: 0.5 * (a[k][:-1] + a[k][1:]) for k in ("lat_deg", "lon_deg", "alt_m", "vel_e", "vel_n", "vel_u")}
    path = tmp_path / "ins2_offset.csv"
    ins_csv.write(path, tm, mid["lat_deg"], mid["lon_deg"], mid["alt_m"],
                  np.column_stack([mid["vel_e"], mid["vel_n"], mid["vel_u"]]), roll, pitch, heading)
    ref, off = tmp_path / "ref.csv", tmp_path / "off.csv"
    assert _run("--ins1", short_data / "ins1.csv", "--ins2", short_data / "ins2.csv", "--out", ref, "-q").returncode == 0
    r = _run("--ins1", short_data / "ins1.csv", "--ins2", path, "--out", off)
    assert r.returncode == 0, r.stderr
    assert "interpolated" in r.stdout and " 0 interpolated" not in r.stdout
    e1, e2 = estimate.read(ref), estimate.read(off)
    for k in estimate.AXES:
        assert abs(e1[f"{k}_arcsec"][-1] - e2[f"{k}_arcsec"][-1]) < 0.05


def _write_bad(tmp_path, good, lineno, text):
    lines = good.read_text().splitlines()
    lines[lineno - 1] = text
    p = tmp_path / "bad.csv"
    p.write_text("\n".join(lines) + "\n")
    return p


@pytest.mark.parametrize("lineno, text, expect", [
    (1, "time,lat", ":1: header must be"),
    (5, "0.015000,39.98,116.34,50.0,0,0,0,0,0", ":5:10: expected 10 columns, got 9"),
    (6, "0.025000,39.98,116.34,50.0,0,0,0,0,zero,30", ":6:9: pitch_deg: not a finite number"),
    (7, "0.030000,39.98,116.34,50.0,0,0,0,0,0,30,7", ":7:11: more than 10 columns"),
    (8, "0.001000,39.98,116.34,50.0,0,0,0,0,0,30", ":8:1: t: time 0.001000 is not after"),
    (9, "0.040000,nan,116.34,50.0,0,0,0,0,0,30", ":9:2: lat_deg: not a finite number"),
])
def test_malformed_input_names_file_line_and_column(short_data, tmp_path, lineno, text, expect):
    bad = _write_bad(tmp_path, short_data / "ins2.csv", lineno, text)
    r = _run("--ins1", short_data / "ins1.csv", "--ins2", bad, "--out", tmp_path / "e.csv")
    assert r.returncode == 1
    assert f"{bad}{expect}" in r.stderr, r.stderr


def test_different_time_bases(short_data, tmp_path):
    a = ins_csv.read(short_data / "ins2.csv")
    p = tmp_path / "later.csv"
    ins_csv.write(p, a["t"] + 1000.0, a["lat_deg"], a["lon_deg"], a["alt_m"],
                  np.column_stack([a["vel_e"], a["vel_n"], a["vel_u"]]), a["roll_deg"], a["pitch_deg"], a["heading_deg"])
    r = _run("--ins1", short_data / "ins1.csv", "--ins2", p, "--out", tmp_path / "e.csv")
    assert r.returncode == 1 and "different time bases" in r.stderr
    # half overlapping: the rest is counted, not an error
    half = len(a["t"]) // 2
    ins_csv.write(p, a["t"][half:], a["lat_deg"][half:], a["lon_deg"][half:], a["alt_m"][half:],
                  np.column_stack([a["vel_e"], a["vel_n"], a["vel_u"]])[half:], a["roll_deg"][half:],
                  a["pitch_deg"][half:], a["heading_deg"][half:])
    r = _run("--ins1", short_data / "ins1.csv", "--ins2", p, "--out", tmp_path / "e.csv")
    assert r.returncode == 0 and f"{half} unpaired" in r.stdout, r.stdout


def test_configuration_errors(short_data, tmp_path):
    args = ["--ins1", short_data / "ins1.csv", "--ins2", short_data / "ins2.csv", "--out", tmp_path / "e.csv"]
    r = _run(*args, "--model", "ukf")
    assert r.returncode == 2 and "model: expected dcm or paper" in r.stderr
    r = _run(*args, "--set", "gyro_bias=3")
    assert r.returncode == 2 and "gyro_bias: unknown key" in r.stderr
    r = _run(*args, "--set", "vel_noise_mps=-1")
    assert r.returncode == 2 and "vel_noise_mps: value -1 out of range" in r.stderr
    cfg = tmp_path / "f.conf"
    cfg.write_text("# comment\nmodel = paper\n\nins2.gyro_bias_dph = 0.05\nconverged_sigma_arcsec = x\n")
    r = _run(*args, "--config", cfg)
    assert r.returncode == 1 and f"{cfg}:5: converged_sigma_arcsec: expected a number" in r.stderr
    cfg.write_text("model = paper\nins2.gyro_bias_dph = 0.05\n")
    r = _run("--config", cfg, "--print-config")
    assert r.returncode == 0 and "model = paper" in r.stdout and "ins2.gyro_bias_dph = 0.05" in r.stdout
    assert "ins1.gyro_bias_dph = 0.01" in r.stdout
    assert _run("--help").returncode == 0
    r = _run("--ins1", short_data / "ins1.csv")
    assert r.returncode == 2 and "required" in r.stderr
    r = _run(*args[:4], "--out", tmp_path / "no" / "dir" / "e.csv")
    assert r.returncode == 1 and "cannot write" in r.stderr
