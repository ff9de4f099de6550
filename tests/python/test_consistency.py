"""The consistency monitor and the noise learnt (issue 25, items 1-3), on data that do not fit
the model.

Each case runs the same simulated drive twice, as simulated and with one INS's outputs made far
noisier than the filter is told (white noise added to the CSV, so the model's own simulator
is not what is tested): a navigation INS's noise on INS2 (30 arcsec, 2 cm/s against 1 arcsec and
1 mm/s) in the dual filter, a flight controller's on the master (300 arcsec, 5 cm/s against 5
arcsec and 5 mm/s) in transfer alignment. The bars: as simulated, never inconsistent and
converged; noisier, the noise learnt within 15 % of what was added and every axis within 3
sigma at the end; noisier with the learning off (noise_learn_max = 1), inconsistent by the end
and nothing converged; and in every run no row that reads converged with an axis more than 5
sigma from the truth (before this both noisier runs ended "converged" thousands of arcseconds
off).
"""

import json
import subprocess

import numpy as np
import pytest

from twinalign import accuracy

ROOT = accuracy.ROOT
SIM = ROOT / ".venv" / "bin" / "twinalign-sim"
AXES = ("dtheta", "dgamma", "dpsi")


def noisier(src, dst, att_arcsec, vel_mps, seed):
    """src's INS CSV with white noise added to its attitude and velocity."""
    rng = np.random.default_rng(seed)
    lines = src.read_text().splitlines()
    cols = lines[0].split(",")
    data = np.loadtxt(src, delimiter=",", skiprows=1)
    for c in ("roll_deg", "pitch_deg", "heading_deg"):
        data[:, cols.index(c)] += rng.normal(0, att_arcsec / 3600.0, len(data))
    for c in ("vel_e", "vel_n", "vel_u"):
        data[:, cols.index(c)] += rng.normal(0, vel_mps, len(data))
    data[:, cols.index("heading_deg")] %= 360.0
    np.savetxt(dst, data, delimiter=",", header=lines[0], comments="",
               fmt=["%.6f", "%.10f", "%.10f", "%.4f"] + ["%.6f"] * 3 + ["%.10f"] * 3)


def estimate(path):
    return np.genfromtxt(path, delimiter=",", names=True)


def confident_and_wrong(est, truth, z=5.0):
    """Rows that read an axis converged while it is more than z sigma from the truth."""
    bad = 0
    for i, a in enumerate(AXES):
        conv = (est["converged"].astype(int) >> i) & 1
        err = np.abs(est[a + "_arcsec"] - truth[a])
        bad += int(np.sum((conv == 1) & (err > z * est["sigma_" + a + "_arcsec"])))
    return bad


@pytest.fixture(scope="module")
def drives(tmp_path_factory):
    d = tmp_path_factory.mktemp("consistency")
    subprocess.run([SIM, "--scenario", "paper", "--seed", "3", "--no-plots", "-q", "--out", d / "paper"],
                   check=True)
    subprocess.run([SIM, "--scenario", "car_swing", "--seed", "3", "--no-plots", "-q", "--out", d / "car"],
                   check=True)
    noisier(d / "paper" / "ins2.csv", d / "paper" / "ins2_noisy.csv", 30, 0.02, 5)
    noisier(d / "car" / "ins1.csv", d / "car" / "ins1_noisy.csv", 300, 0.05, 6)
    return d


@pytest.mark.parametrize("scalar", ["float", "double"])
@pytest.mark.parametrize("mode", ["dual", "transfer"])
def test_noisier_than_configured(drives, tmp_path, mode, scalar):
    exe = ROOT / "build" / f"twinalign-{scalar}"
    if mode == "dual":
        d, added = drives / "paper", (0.02, 30.0)
        cases = {"as simulated": ["--ins1", d / "ins1.csv", "--ins2", d / "ins2.csv"],
                 "noisier": ["--ins1", d / "ins1.csv", "--ins2", d / "ins2_noisy.csv"]}
        off = ["--set", "noise_learn_max=1"]
    else:
        d, added = drives / "car", (0.05, 300.0)
        cases = {"as simulated": ["--ins1", d / "ins1.csv", "--imu2", d / "imu2.csv"],
                 "noisier": ["--ins1", d / "ins1_noisy.csv", "--imu2", d / "imu2.csv"]}
        off = ["--set", "tx.noise_learn_max=1"]
    cases["noisier, not learnt"] = cases["noisier"] + off
    truth = json.loads((d / "truth.json").read_text())["misalignment_arcsec"]
    for name, args in cases.items():
        out = tmp_path / f"{name.replace(' ', '_').replace(',', '')}.csv"
        r = subprocess.run([exe, *args, "--out", out], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        est = estimate(out)
        last = est[-1]
        line = next(s for s in r.stdout.splitlines() if s.startswith("consistency:"))
        z = [abs(last[a + "_arcsec"] - truth[a]) / last["sigma_" + a + "_arcsec"] for a in AXES]
        print(f"\n{mode} {scalar} {name}: {line}; noise {last['noise_vel_mps']:.4f} m/s "
              f"{last['noise_att_arcsec']:.1f}\"; converged {int(last['converged'])}, errors " +
              " ".join(f"{last[a + '_arcsec'] - truth[a]:.1f}" for a in AXES) +
              " (" + " ".join(f"{v:.1f}" for v in z) + " sigma)")
        assert confident_and_wrong(est, truth) == 0, name
        assert not np.any((est["inconsistent"] == 1) & (est["converged"] != 0)), name
        if name == "as simulated":
            assert last["inconsistent"] == 0 and int(last["converged"]) == 7
            assert np.all(est["inconsistent"] == 0) and " 0 windows out of band" in line
        elif name == "noisier":      # the noise learnt, the estimate honest
            assert last["inconsistent"] == 0
            assert abs(last["noise_vel_mps"] / added[0] - 1) < 0.15
            assert abs(last["noise_att_arcsec"] / added[1] - 1) < 0.15
            assert max(z) <= 3.0
        else:                        # not learnt: said, nothing converged
            assert last["inconsistent"] == 1 and int(last["converged"]) == 0
            assert last["conv_time"] == 0 and last["conv_lever"] == 0
            assert max(last["nis_vel"], last["nis_att"]) > 1.5
            assert "INCONSISTENT" in r.stdout


def test_drone_flight_controller_master(tmp_path):
    """The drone preset (a flight controller's solution as the master: 0.1 deg attitude noise,
    a heading wandering 0.5 deg, 5 cm/s; a consumer IMU whose clock is 0.68 s off), default
    settings but the slave's grade: the clock found within 5 ms, the noise learnt, no row
    converged with an axis 5 sigma off; with INS1's heading error as a state
    (tx.master_heading_sigma_deg = 0.5) every axis ends within 3.5 sigma. The bars over ten seeds
    are bench figures (twinalign-transfer-accuracy --scenario drone, docs/results.md)."""
    from twinalign import scenario, transfer_sim
    res = transfer_sim.simulate(scenario.load("drone"), seed=2)
    transfer_sim.write_outputs(res, tmp_path)
    truth = json.loads((tmp_path / "truth.json").read_text())
    mis = truth["misalignment_arcsec"]
    exe = ROOT / "build" / "twinalign-double"
    for extra in ([], ["--set", "tx.master_heading_sigma_deg=0.5"]):
        out = tmp_path / f"e{len(extra)}.csv"
        r = subprocess.run([exe, "--ins1", tmp_path / "ins1.csv", "--imu2", tmp_path / "imu2.csv",
                            "--out", out, "--set", "tx.slave_grade=consumer", *extra],
                           capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        est = estimate(out)
        last = est[-1]
        z = [abs(last[a + "_arcsec"] - mis[a]) / last["sigma_" + a + "_arcsec"] for a in AXES]
        print(f"\ndrone {extra}: time offset {last['time_offset_ms']:.2f} ms (truth "
              f"{truth['time_offset_s'] * 1e3:.2f}), noise {last['noise_vel_mps']:.3f} m/s "
              f"{last['noise_att_arcsec']:.0f}\", z " + " ".join(f"{v:.2f}" for v in z))
        assert abs(last["time_offset_ms"] - truth["time_offset_s"] * 1e3) < 5.0
        assert abs(last["noise_att_arcsec"] / 360.0 - 1) < 0.3
        assert confident_and_wrong(est, mis) == 0
        if extra:
            assert max(z) <= 3.5


def test_aided_inss_are_said_inconsistent(tmp_path):
    """Two GNSS-aided INSs (the aided preset: output attitude errors of 20 arcsec wandering and
    stepping at each 1 Hz correction), which the filter's free-inertial error model does not
    hold: its sigmas are far too small (docs/results.md), and the status says so: inconsistent at
    the end, no row reading an axis converged."""
    subprocess.run([SIM, "--scenario", "aided", "--seed", "1", "--no-plots", "-q", "--out", tmp_path],
                   check=True)
    truth = json.loads((tmp_path / "truth.json").read_text())["misalignment_arcsec"]
    out = tmp_path / "e.csv"
    r = subprocess.run([ROOT / "build" / "twinalign", "--ins1", tmp_path / "ins1.csv", "--ins2",
                        tmp_path / "ins2.csv", "--out", out], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    est = estimate(out)
    print("\naided: " + next(s for s in r.stdout.splitlines() if s.startswith("consistency:")))
    assert est["inconsistent"][-1] == 1 and "INCONSISTENT" in r.stdout
    assert np.all(est["converged"] == 0)
    assert confident_and_wrong(est, truth) == 0
