"""Noticing change in service (issue 26): a mounting that moves, an INS solution that jumps, a
unit refitted while the daemon was off.

One paper drive per case (seed 2), the event at 300 s, simulated with twinalign-sim's events;
the runner in both scalar types. The bars here are a slice of the benchmark's
(twinalign-change-accuracy over ten seeds, docs/results.md): a mounting step is counted and the
estimate ends within 1 arcsec of the new mounting, never reading converged on the old one after
the count; a solution jump counts no change and leaves the mounting within 0.3 arcsec and the
lever arm within 5 cm; a state saved before a change and resumed on the data after it finds it.
"""

import json
import subprocess

import numpy as np
import pytest

from twinalign import accuracy, events, scenario

ROOT = accuracy.ROOT
SIM = ROOT / ".venv" / "bin" / "twinalign-sim"
AXES = ("dtheta", "dgamma", "dpsi")
CASES = {
    "mount": "mount_step t_s=300 step_arcsec=108,-72,360",
    "psi30": "mount_step t_s=300 step_arcsec=0,0,30",
    "lever": "lever_step t_s=300 step_m=0.5,0,0",
    "heading": "ins_jump ins=2 t_s=300 att_arcsec=0,0,360",
    "tilt": "ins_jump ins=2 t_s=300 att_arcsec=60,-40,0",
    "ins1": "ins_jump ins=1 t_s=300 att_arcsec=0,0,360",
}


@pytest.fixture(scope="module")
def drives(tmp_path_factory):
    d = tmp_path_factory.mktemp("changes")
    for name, ev in CASES.items():
        subprocess.run([SIM, "--seed", "2", "--no-plots", "-q", "--event", ev, "--out", d / name],
                       check=True)
    return d


def run(exe, d, out, *extra, ins1="ins1.csv", ins2="ins2.csv"):
    r = subprocess.run([exe, "--ins1", d / ins1, "--ins2", d / ins2, "--out", out, *extra],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return np.genfromtxt(out, delimiter=",", names=True), r.stdout


def truth_now(d, t):
    return events.truth_series(json.loads((d / "truth.json").read_text()), t)[0]


@pytest.mark.parametrize("scalar", ["float", "double"])
@pytest.mark.parametrize("case", list(CASES))
def test_change_or_jump(drives, tmp_path, case, scalar):
    d = drives / case
    est, out = run(ROOT / "build" / f"twinalign-{scalar}", d, tmp_path / "e.csv")
    last = est[-1]
    truth = truth_now(d, est["t"])
    err = np.array([last[a + "_arcsec"] for a in AXES]) - truth[-1]
    sig = np.array([last["sigma_" + a + "_arcsec"] for a in AXES])
    lever = np.array([last[f"lever_{a}_m"] for a in "xyz"])
    print(f"\n{case} {scalar}: " + next(s for s in out.splitlines() if s.startswith("changes:")) +
          "; errors " + " ".join(f"{v:.3f}" for v in err) + " arcsec (" +
          " ".join(f"{v:.1f}" for v in np.abs(err) / sig) + " sigma), lever " +
          " ".join(f"{v:.3f}" for v in lever))
    assert int(last["converged"]) == 7 and last["inconsistent"] == 0
    if case in ("mount", "psi30", "lever"):
        assert last["mount_changes"] == 1 and last["ins_jumps"] == 0
        assert np.all(np.abs(err) < 1.0)
        found = np.nonzero(est["mount_changes"] > 0)[0][0]
        assert est["t"][found] < 320 + 30          # within 30 s of the next turn (from 320 s)
        old = truth_now(d, np.array([299.0]))[0]
        changed = np.abs(truth[-1] - old) > 1.0
        for i, a in enumerate(AXES):               # never converged on the old value after
            conv = ((est["converged"].astype(int) >> i) & 1)[found:] == 1
            near_old = np.abs(est[a + "_arcsec"][found:] - old[i]) < 3.0
            assert not (changed[i] and np.any(conv & near_old)), a
        assert "(re-estimating)" not in out
        if case == "lever":
            assert abs(lever[0] - 0.5) < 0.05
    else:
        assert last["mount_changes"] == 0
        assert np.all(np.abs(err) < 0.3)
        assert np.all(np.abs(lever) < 0.05)


@pytest.mark.parametrize("case", ["mount", "heading"])
def test_resumed_against_a_changed_unit(drives, tmp_path, case):
    """A calibration saved before 299 s, resumed (--state-in, as twinalignd resumes at start)
    on the data from 310 s: the unit turned while the daemon was off is found; an INS whose
    heading jumped meanwhile is no change (and no jump is counted for a resume)."""
    d = drives / case
    for part, keep in (("a", lambda t: t < 299.0), ("b", lambda t: t >= 310.0)):
        for n in ("ins1", "ins2"):
            lines = (d / f"{n}.csv").read_text().splitlines()
            rows = [r for r in lines[1:] if keep(float(r.split(",", 1)[0]))]
            (tmp_path / f"{n}_{part}.csv").write_text("\n".join([lines[0]] + rows) + "\n")
    exe = ROOT / "build" / "twinalign-double"
    state = tmp_path / "state"
    run(exe, tmp_path, tmp_path / "a.csv", "--state-out", state, ins1="ins1_a.csv", ins2="ins2_a.csv")
    est, out = run(exe, tmp_path, tmp_path / "b.csv", "--state-in", state, ins1="ins1_b.csv",
                   ins2="ins2_b.csv")
    last = est[-1]
    truth = truth_now(d, np.array([600.0]))[0]
    err = np.array([last[a + "_arcsec"] for a in AXES]) - truth
    print(f"\nresumed {case}: " + next(s for s in out.splitlines() if s.startswith("changes:")) +
          "; errors " + " ".join(f"{v:.3f}" for v in err))
    assert last["mount_changes"] == (1 if case == "mount" else 0)
    assert last["ins_jumps"] == 0
    assert np.all(np.abs(err) < 1.0) and int(last["converged"]) == 7


def test_state_in_refuses_other_settings(drives, tmp_path):
    d = drives / "heading"
    exe = ROOT / "build" / "twinalign-double"
    state = tmp_path / "state"
    run(exe, d, tmp_path / "a.csv", "--state-out", state)
    r = subprocess.run([exe, "--ins1", d / "ins1.csv", "--ins2", d / "ins2.csv", "--out",
                        tmp_path / "b.csv", "--state-in", state, "--set", "fuse_every=4"],
                       capture_output=True, text=True)
    assert r.returncode == 1 and "--state-in" in r.stderr and "other filter settings" in r.stderr
    r = subprocess.run([exe, "--ins1", d / "ins1.csv", "--ins2", d / "ins2.csv", "--out",
                        tmp_path / "b.csv", "--state-in", tmp_path / "none"], capture_output=True,
                       text=True)
    assert r.returncode == 1 and "no such file" in r.stderr


def test_event_spec_and_errors():
    ev = scenario.event_spec("mount_step t_s=300 step_arcsec=108,-72,360")
    assert ev == {"type": "mount_step", "t_s": 300.0, "step_arcsec": [108.0, -72.0, 360.0]}
    sc = scenario.load("paper", [ev, scenario.event_spec("ins_jump ins=1 t_s=100 vel_mps=0.1,0,0")])
    assert [e.kind for e in sc.events] == ["ins_jump", "mount_step"]   # by time
    assert events.misalignments(sc)[1][1] == pytest.approx((0.13, 0.08, 0.2))
    bad = [("mount_step t_s=300 step=1,2,3", "events[0].step"),
           ("turn t_s=300", "events[0].type"),
           ("mount_step t_s=9999 step_arcsec=1,2,3", "events[0].t_s"),
           ("ins_jump ins=3 t_s=10", "events[0].ins"),
           ("mount_step t_s=300 step_arcsec=1,2", "events[0].step_arcsec")]
    for spec, where in bad:
        with pytest.raises(scenario.ScenarioError) as e:
            scenario.load("paper", [scenario.event_spec(spec)])
        assert e.value.where == where, spec
    with pytest.raises(scenario.ScenarioError) as e:
        scenario.load("car_swing", [scenario.event_spec("ins_jump ins=2 t_s=10 vel_mps=1,0,0")])
    assert e.value.where == "events[0].ins"
    with pytest.raises(scenario.ScenarioError):
        scenario.event_spec("mount_step t_s=abc")


def test_simulated_change_is_what_it_says(drives):
    """The simulator's mounting step turns INS2's attitude output by the step in its body (its
    velocity unchanged); a heading jump turns it about Up in n."""
    from twinalign.rotation import attitude_to_dcm, dcm_to_misalignment
    d = drives / "mount"
    one = np.loadtxt(d / "ins1.csv", delimiter=",", skiprows=1)
    two = np.loadtxt(d / "ins2.csv", delimiter=",", skiprows=1)
    k0, k1 = np.searchsorted(two[:, 0], [299.995, 300.0])

    def relative(k):         # C_b2^b1 as the two INSs' outputs give it
        return attitude_to_dcm(*one[k, 7:10]).T @ attitude_to_dcm(*two[k, 7:10])
    tj = json.loads((d / "truth.json").read_text())
    new = [tj["misalignment_changes"][1]["misalignment_arcsec"][x] for x in AXES]
    assert np.allclose(new, [468.0, 288.0, 720.0])
    turn = np.degrees(dcm_to_misalignment(relative(k0).T @ relative(k1))) * 3600
    assert np.allclose(turn, [108, -72, 360], atol=2.0)
    v = two[k1, 4:7] - two[k0, 4:7]            # its velocity: no step (5 ms of driving)
    assert np.all(np.abs(v) < 0.05)


def test_export_refuses_a_changed_mounting_until_it_reconverged(drives, tmp_path):
    """twinalign-export refuses a row whose mounting was found changed and has not re-converged
    (it reads not converged, the reason names the change), and takes the re-converged one."""
    d = drives / "psi30"
    est, _ = run(ROOT / "build" / "twinalign-double", d, tmp_path / "e.csv")
    k = np.nonzero((est["mount_changes"] == 1) & (est["converged"] != 7))[0]
    assert len(k) > 0
    exe = ROOT / ".venv" / "bin" / "twinalign-export"
    r = subprocess.run([exe, "--est", tmp_path / "e.csv", "--format", "quat", "--at",
                        f"{est['t'][k[0]]:.6f}"], capture_output=True, text=True)
    assert r.returncode == 1 and "mounting changed" in r.stderr, r.stderr
    r = subprocess.run([exe, "--est", tmp_path / "e.csv", "--format", "quat"], capture_output=True,
                       text=True)
    assert r.returncode == 0, r.stderr


def test_transfer_slave_turned_or_master_jumped(tmp_path):
    """Transfer alignment (car_swing twice over, 200 s, seeds 1-3; twinalign-change-accuracy's
    transfer cases): a slave turned by 0.5 deg in yaw at 50 s is found on every seed within 20 s
    (the slave is kept, its errors and the mounting re-opened: its gyros saw the turn) and ends
    at the usual accuracy against the new mounting, never converged on the old one; INS1's
    heading jumping 0.1 deg counts no change, the jump absorbed; no event: nothing counted."""
    from twinalign import change_accuracy as ca
    base = json.loads(scenario.preset_text("car_swing"))
    base["name"], base["segments"] = "car_swing2", base["segments"] * 2
    cases = [c for c in ca.TX_CASES if c[0] in ("none", "slave yaw 0.5 deg", "INS1 heading 0.1 deg")]
    res = ca.evaluate(base, [1, 2, 3], 50.0, tmp_path, jobs=2, cases=cases)
    print("\n" + ca.fmt(res, 3, 50.0, "car_swing x2, seeds 1-3"))
    none, turned, jump = (res[c[0]] for c in cases)
    assert sum(none["found"]) == 0 and sum(none["ins_jumps"]) == 0
    assert all(n > 0 for n in turned["found"]) and max(turned["latency_s"]) <= 20.0
    assert turned["old_converged_rows"] == 0
    # at the end as accurate as the drive without a change (within 2 of its sigmas, ~10-15")
    assert np.all(np.array(turned["max_err"]) <= 40.0) and np.all(np.array(turned["nees"]) <= 3.0)
    assert sum(jump["found"]) == 0 and all(n > 0 for n in jump["ins_jumps"])
    assert np.all(np.array(jump["max_err"]) <= 40.0)


def test_no_change_claimed_on_data_that_do_not_fit(tmp_path):
    """The aided preset (two GNSS-aided INSs whose headings wander: correlated errors the model
    treats as white, inconsistent on every run): on seeds 3 and 10 the change test once read the
    wandering as a mounting change (its calibration's sigmas unsupported). No test is opened
    while the windows are mostly out of band (TA_WATCH_MAX_OUT_RATE): nothing counted."""
    doc = json.loads(scenario.preset_text("aided"))
    for d in accuracy.simulate_all(doc, [3, 10], tmp_path, jobs=2):
        est = accuracy.run_one(d, "dcm", "double")
        assert est["mount_changes"][-1] == 0 and est["ins_jumps"][-1] == 0
        assert est["inconsistent"].mean() > 0.9      # and it says the data do not fit
