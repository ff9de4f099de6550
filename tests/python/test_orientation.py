"""Transfer alignment in any mounting orientation (issue 29): the coarse stage
(src/core/transfer/orient.c) finds the slave's orientation before anything reads converged.

The bars, over 10 seeds of the simulated car drive (car_swing) in both scalar types, the slave
turned 90 deg in yaw, 180 deg in roll (upside down), 90 deg in pitch (on its nose, the Euler
form's singular point) and by a rotation drawn uniformly over the sphere per seed, on top of
the drive's 1 / -1.5 / 2 deg:
- the orientation found on every seed, everything converged at the end, NEES below its 95 %
  band's top (overconfidence) and above the bottom of its 99.5 % band (24 NEES figures per run of
  this file: one just under the 95 % band's bottom is what chance gives; the yaw turn's dpsi, 0.31
  for 0.32, pessimistic), no seed beyond 3.5 sigma at the end nor at the first row an axis reads
  converged;
- RMS at 100 s within 25 arcsec per axis (an unturned slave: 16 / 11 / 10; the turned one has
  the drive after the orientation is found, about 27 s in, to converge on);
- a straight level drive (car_straight), the slave sideways: never found, nothing converged,
  the angles' sigmas at their maximum (pi);
- a known bracket (tx.orientation = nominal and the tx.mount_* angles, or tx.axes = flu): no
  search, every axis converged sooner; a value that is not a mounting refused with the key's
  name (a left-handed or repeated axis set too).
"""

import subprocess

import numpy as np
import pytest

from twinalign import accuracy, estimate, scenario, transfer_accuracy as ta, transfer_sim

ROOT = accuracy.ROOT
SEEDS = range(1, 11)
PI_ARCSEC = 180.0 * 3600.0


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    return tmp_path_factory.mktemp("orientation")


@pytest.mark.parametrize("turn", ["yaw90", "roll180", "pitch90", "random"])
def test_turned_slave_on_the_car_drive(work, turn):
    doc = ta.scenario_doc("car_swing")
    runs = ta.evaluate(doc, SEEDS, work=work, turn=turn)
    res = {k: ta.summary(v) for k, v in runs.items()}
    print("\n" + ta.fmt(f"car_swing, slave turned {turn}", doc, res))
    for scalar, s in res.items():
        hi = s["nees_band"][1]
        lo = accuracy.nees_band(s["seeds"], z=2.807)[0]
        assert s["unoriented"] == 0, scalar
        assert s["converged_all"] == [1, 1, 1], scalar
        assert all(lo <= v <= hi for v in s["nees_end"]), (scalar, s["nees_end"])
        assert max(s["worst_z_end"]) <= 3.5, (scalar, s["worst_z_end"])
        assert max(s["worst_z_first_conv"]) <= 3.5, (scalar, s["worst_z_first_conv"])
        assert max(s["rms_100"]) <= 25.0, (scalar, s["rms_100"])
        assert s["false_mount_changes"] == 0 and s["healthy"] == 1


def test_straight_drive_cannot_fix_a_sideways_slave(work):
    doc = ta.scenario_doc("car_straight")
    dirs = ta.simulate_all(doc, [1, 2, 3], work, turn="yaw90")
    for scalar in ("double", "float"):
        for d in dirs:
            est = ta.run_one(d, scalar)
            assert not np.any(est["converged"]), (scalar, d)
            assert est["unoriented"][-1] == 1 and est["time_unaligned"][-1] == 1
            for ax in estimate.AXES:
                assert est[f"sigma_{ax}_arcsec"][-1] == pytest.approx(PI_ARCSEC, rel=1e-4)


def test_a_known_bracket_skips_the_search(work, tmp_path):
    doc = ta.turned(ta.scenario_doc("car_swing"), "yaw90", 1)
    d = tmp_path / "yaw90"
    transfer_sim.write_outputs(transfer_sim.simulate(scenario.parse(doc), seed=1), d)
    exe = str(ROOT / "build" / "twinalign")
    args = [exe, "--ins1", d / "ins1.csv", "--imu2", d / "imu2.csv"]
    r = subprocess.run(args + ["--out", d / "search.csv"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "orientation: found at" in r.stdout and "restarted from it 1 times" in r.stdout
    r = subprocess.run(args + ["--out", d / "nominal.csv", "--set", "tx.orientation=nominal",
                               "--set", "tx.mount_psi_deg=90"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "orientation: nominal" in r.stdout
    search, nominal = estimate.read(d / "search.csv"), estimate.read(d / "nominal.csv")
    assert not np.any(nominal["unoriented"])
    # the bracket known, every axis converges sooner, and one before the search has decided
    def first(est):
        conv = np.asarray(est["converged"]).astype(int)
        return np.array([est["t"][np.nonzero(conv & (1 << k))[0][0]] for k in range(3)])
    found = search["t"][np.nonzero(search["unoriented"] == 0)[0][0]]
    print(f"\nfirst converged with the bracket known: {first(nominal)} s; searched: found at "
          f"{found} s, converged at {first(search)} s")
    assert np.all(first(nominal) < first(search)) and first(nominal).min() < found
    truth = {"misalignment_arcsec": dict(zip(estimate.AXES, np.array(
        [doc["misalignment_deg"][k] for k in ("dtheta", "dgamma", "dpsi")]) * 3600.0))}
    for est in (search, nominal):
        err = ta.rotation_error(est, truth)[-1]
        sig = np.array([est[f"sigma_{ax}_arcsec"][-1] for ax in estimate.AXES])
        assert np.all(np.abs(err) <= 3.5 * sig), (err, sig)
    # the same bracket by its axes' names (x forward, y left, z up): the same run
    r = subprocess.run(args + ["--out", d / "axes.csv", "--set", "tx.axes=flu"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert (d / "axes.csv").read_bytes() == (d / "nominal.csv").read_bytes()
    for bad in ("tx.orientation=sideways", "tx.mount_theta_deg=120", "tx.axes=lfu", "tx.axes=ffu"):
        r = subprocess.run(args + ["--set", bad], capture_output=True, text=True)
        assert r.returncode == 2 and bad.split("=")[0] in r.stderr, (bad, r.stderr)


def test_through_the_bus_layer(tmp_path):
    """The slave turned upside down, its IMU2_A/IMU2_B frames and INS1's through `twinalign --log`
    with bus.ins2_profile = imu (the daemon's path): found there as from the CSVs, the estimate of
    the CSV run to the frames' resolution, the Timing message's Unoriented bit set until then;
    the state file holds the orientation found."""
    from twinalign import can2est, ins2can
    doc = ta.turned(ta.scenario_doc("car_swing"), "roll180", 2)
    transfer_sim.write_outputs(transfer_sim.simulate(scenario.parse(doc), seed=2), tmp_path)
    exe = str(ROOT / "build" / "twinalign")
    cap = tmp_path / "cap.log"
    ins2can.convert_imu(tmp_path / "ins1.csv", tmp_path / "imu2.csv", cap)
    subprocess.run([exe, "--ins1", tmp_path / "ins1.csv", "--imu2", tmp_path / "imu2.csv",
                    "--out", tmp_path / "csv.csv", "-q"], check=True)
    r = subprocess.run([exe, "--log", cap, "--set", "bus.ins2_profile=imu", "--out",
                        tmp_path / "log.csv", "--out-log", tmp_path / "out.log", "--state-out",
                        tmp_path / "s.state"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    a, b = estimate.read(tmp_path / "csv.csv"), estimate.read(tmp_path / "log.csv")
    for ax in estimate.AXES:
        assert abs(a[f"{ax}_arcsec"][-1] - b[f"{ax}_arcsec"][-1]) < 1.0, ax
    assert b["unoriented"][0] == 1 and b["unoriented"][-1] == 0
    rows = can2est.read(tmp_path / "out.log").rows
    assert rows[0]["unoriented"] == 1 and rows[-1]["unoriented"] == 0
    assert rows[0]["converged"] == 0
    r = subprocess.run([exe, "--show-state", tmp_path / "s.state"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    print("\n" + r.stdout)
    assert "orientation: found from the data" in r.stdout
