"""Observability analysis and the evaluation report (issue "Observability analysis").

The SVD analysis of the stripped observability matrix (F and H read from the C core) and the
covariance verdict (the filter on an error-free copy of the drive) must agree with each other
and with what the filter does on noisy data: the axes called unobservable are the ones the
filter does not converge on.
"""

import subprocess
import sys

import numpy as np
import pytest

from twinalign import accuracy, model, observability, scenario, sim

EXPECTED_UNOBSERVABLE = {
    "paper": set(),
    "straight": {"dtheta"},                       # hills only: no rotation about the right axis
    "level": {"dtheta", "dgamma"},                # no turns, no hills
    "static": {"dtheta", "dgamma", "dpsi"},
}
ESTIMABILITY_SPLIT = 100.0   # SOM estimability (prior-sigma units) separating the two classes
# the time offset and the lever arm: which manoeuvres make them observable
EXPECTED_UNOBSERVABLE_EXTRA = {
    "paper": set(),
    # no yaw rate: a sideways lever arm is still; a forward one moves along the track as the pitch
    # rate turns it on a hill (sin(pitch) w_x r_y: 2 cm at the end), a vertical one too
    "straight": {"lever_x"},
    "level": {"lever_x", "lever_y", "lever_z"},    # no rotation at all; speed changes give dt
    "static": {"time_offset", "lever_x", "lever_y", "lever_z"},
}


@pytest.fixture(scope="module")
def analyses(tmp_path_factory):
    out = {}
    for name in EXPECTED_UNOBSERVABLE:
        work = tmp_path_factory.mktemp(f"obs-{name}")
        out[name] = observability.analyse(observability.drive_from_scenario(name, work))
    return out


def test_core_matrices_match_the_filters_structure():
    F = model.F(0.7, 50.0, [10.0, 5.0, 0.1], [0.3, -0.2, 9.8], np.eye(3))
    assert F.shape == (20, 20)
    assert np.all(F[7:] == 0)                     # static tail: drifts, biases, misalignment, dt, r
    assert F[0, 3] == pytest.approx(-9.8)         # dV_E' = -f_U phi_N
    H = model.H("dcm", np.eye(3), np.eye(3), np.eye(3))
    assert np.allclose(H[2:, 2:5], -np.eye(3)) and np.allclose(H[2:, 13:16], np.eye(3))
    assert np.all(H[:, 16:] == 0)                 # no motion: neither dt nor r is seen
    w, a = np.array([0.0, 0.0, 0.1]), np.array([1.0, -0.5, 0.0])   # a left turn, accelerating
    H = model.H("dcm", np.eye(3), np.eye(3), np.eye(3), w, a)
    assert np.allclose(H[:2, model.DT], -a[:2]) and np.allclose(H[2:, model.DT], -w)
    # v2 - v1 = w x r: a forward lever arm moves left in a left turn (E component -0.1 r_y)
    assert np.allclose(H[:2, 17:20], [[0.0, -0.1, 0.0], [0.1, 0.0, 0.0]])
    from twinalign.rotation import euler_to_dcm
    c = euler_to_dcm(0.3, np.pi / 2, 0.0)
    assert model.H("paper", c, c, np.eye(3)) is None   # pitch 90 deg: Euler model singular
    assert model.H("dcm", c, c, np.eye(3)) is not None


@pytest.mark.parametrize("name", list(EXPECTED_UNOBSERVABLE))
def test_verdict_matches_physics_and_svd(analyses, name):
    res = analyses[name]
    print(name, "rank", res["rank"][-1], observability.verdict_lines(res))
    unobs = {a for a, v in res["verdict"].items() if not v["observable"] and a in observability.AXES}
    assert unobs == EXPECTED_UNOBSERVABLE[name]
    extra = {a for a, v in res["verdict"].items() if not v["observable"] and a in observability.EXTRA}
    assert extra == EXPECTED_UNOBSERVABLE_EXTRA[name]
    est = np.array(res["estimability"][-1])
    for a, j in zip(observability.AXES, model.MU):
        assert (est[j] > ESTIMABILITY_SPLIT) == (a not in unobs), (name, a, est[j])


def test_rank(analyses):
    assert analyses["static"]["rank"][-1] < analyses["paper"]["rank"][-1]
    assert analyses["paper"]["rank"][-1] <= 20


@pytest.mark.parametrize("name", ["straight", "level"])
def test_filter_on_noisy_data_agrees(analyses, tmp_path, name):
    d = tmp_path / name
    sim.write_outputs(sim.simulate(scenario.load(name), seed=1), d)
    est = accuracy.run_one(d, "dcm", "double")
    conv = int(est["converged"][-1])
    for k, a in enumerate(observability.AXES):
        assert bool(conv & (1 << k)) == analyses[name]["verdict"][a]["observable"], (name, a)


def test_cli_writes_figure_and_json(tmp_path):
    r = subprocess.run([sys.executable, "-m", "twinalign.observability", "--scenario", "level",
                        "--out", tmp_path], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "dtheta not observable: add a turn" in r.stdout
    assert "dpsi observable from t =" in r.stdout
    assert "time_offset observable from t =" in r.stdout
    assert "lever_z not observable: add roll or pitch motion" in r.stdout
    png = (tmp_path / "observability.png").read_bytes()
    assert png[:4] == b"\x89PNG" and len(png) > 30000
    assert (tmp_path / "observability.json").stat().st_size > 1000
    r = subprocess.run([sys.executable, "-m", "twinalign.observability", "--scenario", "nowhere.json"],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "cannot read" in r.stderr and "Traceback" not in r.stderr


def test_report(tmp_path):
    d = tmp_path / "run"
    doc = scenario.load("paper")
    sim.write_outputs(sim.simulate(doc, seed=2), d)
    accuracy.run_one(d, "dcm", "double")
    out = tmp_path / "report"
    r = subprocess.run([sys.executable, "-m", "twinalign.report", "--est", d / "est-dcm-double.csv",
                        "--truth", d / "truth.json", "--ins1", d / "ins1.csv", "--ins2", d / "ins2.csv",
                        "--out", out], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    for f in ("convergence.png", "residual.png", "attitude_difference.png"):
        data = (out / f).read_bytes()
        assert data[:4] == b"\x89PNG" and len(data) > 30000, f
        assert f in (out / "index.html").read_text() and f in (out / "index.md").read_text()
    page = (out / "index.md").read_text()
    assert "| dpsi |" in page and "| yes |" in page
    # without truth or INS logs: the estimate alone
    r = subprocess.run([sys.executable, "-m", "twinalign.report", "--est", d / "est-dcm-double.csv",
                        "--out", tmp_path / "r2"], capture_output=True, text=True)
    assert r.returncode == 0 and (tmp_path / "r2" / "convergence.png").stat().st_size > 20000
    r = subprocess.run([sys.executable, "-m", "twinalign.report", "--est", tmp_path / "none.csv",
                        "--out", tmp_path / "r3"], capture_output=True, text=True)
    assert r.returncode == 1 and "Traceback" not in r.stderr


def test_compensation_removes_the_misalignment(tmp_path):
    from twinalign import report
    d = tmp_path / "ideal"
    sim.write_outputs(sim.simulate(scenario.load("figure8"), seed=0, ideal=True), d)
    t, before, after = report.attitude_differences(d / "ins1.csv", d / "ins2.csv", [360.0, 360.0, 360.0])
    assert np.ptp(before[:, 0]) > 10           # the raw difference moves with roll and turns
    assert np.max(np.abs(after)) < 0.01        # exactly compensated with the true angles


def test_what_noticing_a_change_needs(tmp_path):
    """--changes (issue 26): a slave turned 0.5 deg at 40 s of car_swing is found within 20 s
    (its manoeuvres go on to 68 s); one at 80 s, after the last manoeuvre, is noticed at once
    (nothing converged meanwhile) and not called a change or a jump, for no turn tells the two
    apart."""
    r = subprocess.run([sys.executable, "-m", "twinalign.observability", "--scenario", "car_swing",
                        "--changes", "40", "--out", str(tmp_path)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    import json
    ch = {c["t_s"]: c for c in json.loads((tmp_path / "observability.json").read_text())["changes"]}
    print("\n" + "\n".join(observability.change_lines(ch.values())))
    assert set(ch) == {40.0, 80.0}
    assert ch[40.0]["found_after_s"] is not None and ch[40.0]["found_after_s"] <= 20.0
    assert ch[80.0]["noticed_after_s"] is not None and ch[80.0]["noticed_after_s"] <= 5.0
    assert ch[80.0]["found_after_s"] is None and ch[80.0]["converged_after_s"] is None
    assert "a mounting change at    80 s: noticed" in r.stdout
    r = subprocess.run([sys.executable, "-m", "twinalign.observability", "--ins", "a", "b",
                        "--changes", "10"], capture_output=True, text=True)
    assert r.returncode == 2 and "--changes needs --scenario" in r.stderr


def test_report_shows_changes(tmp_path):
    """twinalign-report on a drive with a change: changes.png, the events and what the run made
    of them in the table, the truth column the mounting in force at the end."""
    d = tmp_path / "moved"
    subprocess.run([str(accuracy.ROOT / ".venv" / "bin" / "twinalign-sim"), "--seed", "2", "--no-plots",
                    "-q", "--event", "mount_step t_s=300 step_arcsec=108,-72,360", "--out", str(d)],
                   check=True)
    est = d / "est.csv"
    subprocess.run([str(accuracy.runner("double")), "--ins1", str(d / "ins1.csv"), "--ins2",
                    str(d / "ins2.csv"), "--out", str(est), "-q"], check=True)
    r = subprocess.run([sys.executable, "-m", "twinalign.report", "--est", str(est), "--truth",
                        str(d / "truth.json"), "--out", str(tmp_path / "rep")], capture_output=True,
                       text=True)
    assert r.returncode == 0, r.stderr
    md = (tmp_path / "rep" / "index.md").read_text()
    assert (tmp_path / "rep" / "changes.png").stat().st_size > 10000
    assert "| INS2's mounting turned | at 300.0 s |" in md and "| change found | at 30" in md
    assert "| dpsi | " in md and "| 720.000 |" in md     # 360 + 360: the new mounting
