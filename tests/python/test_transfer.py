"""Transfer alignment (issue 14): INS2 a raw MEMS IMU, its strapdown inside the filter.

The bars, over 10 seeds of the simulated car drive (100 s, three roll swings of 30 deg, slaloms;
a navigation-grade master; a MEMS slave of some 300 deg/h and 5 mg biases at a lever arm,
misaligned by 1, -1.5, 2 deg), both scalar types:
- master at 10 Hz, 15 ms late: within 1 arcmin per axis by 60 s, within 3 sigma at the end,
  NEES in its 95 % band, biases within 3 sigma;
- master at 200 Hz on time: within 0.5 arcmin by 100 s;
- a straight level drive: no axis reads converged;
- an error-free slave: the strapdown (coning, sculling, earth and transport rate, lever arm)
  leaves the estimate within a few arcseconds.
"""

import json
import subprocess

import numpy as np
import pytest

from twinalign import accuracy, transfer_accuracy as ta, transfer_sim

ROOT = accuracy.ROOT
SEEDS = range(1, 11)


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    return tmp_path_factory.mktemp("transfer")


def summaries(doc, work, extra=()):
    runs = ta.evaluate(doc, SEEDS, work=work, extra=extra)
    return {k: ta.summary(v) for k, v in runs.items()}


def test_car_master_10hz_15ms_late(work):
    doc = ta.scenario_doc("car_swing")
    res = summaries(doc, work)
    print("\n" + ta.fmt("car_swing", doc, res))
    for scalar, s in res.items():
        assert s["healthy"]
        assert max(s["worst_60"]) <= 60.0, (scalar, s["worst_60"])          # 1 arcmin by 60 s
        assert max(s["worst_z_end"]) <= 3.0, (scalar, s["worst_z_end"])
        lo, hi = s["nees_band"]
        assert all(lo <= v <= hi for v in s["nees_end"]), (scalar, s["nees_end"])
        assert s["worst_z_bg"] <= 3.0 and s["worst_z_ba"] <= 3.0, scalar
        assert s["dt_err_rms_ms"] < 0.5                         # the 15 ms latency found
        assert s["converged_all"] == [1, 1, 1]


def test_car_master_200hz_on_time(work):
    doc = ta.scenario_doc("car_swing", master_rate=200, latency=0.0)
    res = summaries(doc, work)
    print("\n" + ta.fmt("car_swing 200 Hz", doc, res))
    for scalar, s in res.items():
        assert max(s["worst_100"]) <= 30.0, (scalar, s["worst_100"])        # 0.5 arcmin
        assert max(s["worst_z_end"]) <= 3.0


def test_straight_level_drive_flags_what_it_cannot_see(work):
    doc = ta.scenario_doc("car_straight")
    res = summaries(doc, work)
    print("\n" + ta.fmt("car_straight", doc, res))
    for scalar, s in res.items():
        assert s["converged_any"] == [0, 0, 0], scalar          # no axis claims convergence
        assert min(s["mean_sigma_end"]) > 300.0                 # and sigma says why
        assert max(s["worst_z_end"]) <= 3.0                     # honest, not confident-wrong


def test_error_free_slave_checks_the_strapdown(work):
    doc = ta.scenario_doc("car_swing")
    doc["ins2"] = {"imu": {}}
    doc["name"] = "car_swing_ideal"
    runs = ta.evaluate(doc, [1], work=work)
    for scalar, (r,) in runs.items():
        e = np.abs(r["err"][100.0])
        print(f"\nerror-free slave, {scalar}: {e} arcsec at 100 s (sigma {r['sigma'][100.0]})")
        assert e.max() < 3.0


def test_imu_csv_and_runner_errors(tmp_path):
    from twinalign import scenario
    res = transfer_sim.simulate(scenario.load("car_swing"), seed=1)
    transfer_sim.write_outputs(res, tmp_path)
    imu = transfer_sim.read_imu_csv(tmp_path / "imu2.csv")
    assert imu["dang"].shape == (10000, 3) and np.all(np.diff(imu["t"]) > 0)
    truth = json.loads((tmp_path / "truth.json").read_text())
    assert truth["mode"] == "transfer" and abs(truth["time_offset_s"] + 0.015) < 1e-12
    exe = str(ROOT / "build" / "twinalign")

    def run(*args):
        return subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
    ok = run("--ins1", tmp_path / "ins1.csv", "--imu2", tmp_path / "imu2.csv", "--out",
             tmp_path / "est.csv")
    assert ok.returncode == 0, ok.stderr
    assert "transfer alignment:" in ok.stdout and "gyro bias" in ok.stdout
    header = (tmp_path / "est.csv").read_text().splitlines()[0]
    assert header.startswith("t,dtheta_arcsec,dgamma_arcsec,dpsi_arcsec,sigma_dtheta_arcsec")
    assert header.endswith("sigma_ba_x_mg,sigma_ba_y_mg,sigma_ba_z_mg,unoriented")
    r = run("--ins1", tmp_path / "ins1.csv", "--imu2", tmp_path / "imu2.csv", "--ins2",
            tmp_path / "ins1.csv", "--out", tmp_path / "x.csv")
    assert r.returncode == 2 and "--imu2 goes with --ins1" in r.stderr
    bad = tmp_path / "bad.csv"
    bad.write_text("t,gx,gy,gz,ax,ay,az\n0.01,0,0,0,0,0,9.8\n")
    r = run("--ins1", tmp_path / "ins1.csv", "--imu2", bad, "--out", tmp_path / "x.csv")
    assert r.returncode == 1 and "header must be 't,dang_x" in r.stderr
    nan = tmp_path / "nan.csv"
    nan.write_text(transfer_sim.IMU_HEADER + "\n0.01,nan,0,0,0,0,0.098\n")
    r = run("--ins1", tmp_path / "ins1.csv", "--imu2", nan, "--out", tmp_path / "x.csv")
    assert r.returncode == 1 and "dang_x: not a finite number" in r.stderr
    late = tmp_path / "late.csv"       # IMU samples before every INS1 record: nothing fused
    late.write_text(transfer_sim.IMU_HEADER + "\n" + "".join(
        f"{-10 + 0.01 * k:.6f},0,0,0,0,0,0.098\n" for k in range(1, 50)))
    r = run("--ins1", tmp_path / "ins1.csv", "--imu2", late, "--out", tmp_path / "x.csv")
    assert r.returncode == 1 and "no INS1 record was fused" in r.stderr
    assert not (tmp_path / "x.csv").exists()
    p = run("--print-config")
    assert "tx.gyro_bias_dph = 1000" in p.stdout and "tx.imu_rate_hz = 100" in p.stdout


def test_from_a_capture_through_the_bus_layer(tmp_path):
    """INS1's frames and the IMU's IMU2_A/IMU2_B pairs (twinalign-ins2can --imu2) through
    `twinalign --log` with bus.ins2_profile = imu: the estimate of the CSV run, to what the
    frames' resolution (2e-7 rad, 1e-4 m/s, carried) and the one sample before INS1's first
    record change; malformed IMU frames counted, never taken."""
    from twinalign import estimate, ins2can, scenario
    res = transfer_sim.simulate(scenario.load("car_swing"), seed=2)
    transfer_sim.write_outputs(res, tmp_path)
    exe = str(ROOT / "build" / "twinalign")
    cap = tmp_path / "cap.log"
    n = ins2can.convert_imu(tmp_path / "ins1.csv", tmp_path / "imu2.csv", cap)
    assert n == 2 * 10000 + sum(4 + 2 * (k % 4 == 0) for k in range(1001))
    subprocess.run([exe, "--ins1", tmp_path / "ins1.csv", "--imu2", tmp_path / "imu2.csv",
                    "--out", tmp_path / "csv.csv", "-q"], check=True)
    r = subprocess.run([exe, "--log", cap, "--set", "bus.ins2_profile=imu", "--out",
                        tmp_path / "log.csv"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    print("\n" + r.stdout)
    a, b = estimate.read(tmp_path / "csv.csv"), estimate.read(tmp_path / "log.csv")
    for ax in estimate.AXES:
        assert abs(a[f"{ax}_arcsec"][-1] - b[f"{ax}_arcsec"][-1]) < 1.0, ax
    assert "bg_x_dph" in b and abs(a["bg_x_dph"][-1] - b["bg_x_dph"][-1]) < 1.0
    # malformed: a short IMU2_A, an IMU2_B whose counter is not its A's
    lines = cap.read_text().splitlines(keepends=True)
    i = next(k for k, l in enumerate(lines) if " 118#" in l and k > 5000)
    bad = lines[:i] + [lines[i].replace("118#", "118#00")[:-9] + " R\n"] + lines[i:]
    j = next(k for k, l in enumerate(bad) if " 119#" in l and k > 8000)
    body = bad[j].split("#")[1]
    # the counter is byte 0's low nibble: the second hex digit
    bad[j] = (bad[j].split("#")[0] + "#" + body[0] + format((int(body[1], 16) + 1) % 16, "X") +
              body[2:])
    (tmp_path / "bad.log").write_text("".join(bad))
    r = subprocess.run([exe, "--log", tmp_path / "bad.log", "--set", "bus.ins2_profile=imu",
                        "--out", tmp_path / "bad.csv"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "1 wrong layout" in r.stdout and "incomplete" in r.stdout
    assert int(r.stdout.split("(")[2].split(" incomplete")[0]) >= 1
    # the calibration to a state file (ta_tx_save), from the capture and from the CSVs alike
    r = subprocess.run([exe, "--log", cap, "--set", "bus.ins2_profile=imu", "--state-out",
                        tmp_path / "s.state", "-q"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    blob = (tmp_path / "s.state").read_bytes()
    # header, 153 reals (34 settings, q, dt, r, two biases, 14 variances, 91 factor entries),
    # tx.orientation, 18 counters, the tag and the time shift; the change watch (12 reals, 5
    # words, and 12 reals and 5 words for each of the 4 changes kept); the orientation (the
    # start's and the found quaternions, its sigma, its state); CRC
    assert blob[:4] == b"TATX" and blob[4] == 4
    assert len(blob) == 8 + (153 + 12 + 12 * 4 + 9) * blob[6] + 4 * (1 + 22 + 5 + 5 * 4 + 1) + 4
    r = subprocess.run([exe, "--ins1", tmp_path / "ins1.csv", "--imu2", tmp_path / "imu2.csv",
                        "--out", tmp_path / "c2.csv", "--state-out", tmp_path / "c.state", "-q"],
                       capture_output=True, text=True)
    assert r.returncode == 0 and (tmp_path / "c.state").read_bytes()[:4] == b"TATX", r.stderr
    r = subprocess.run([exe, "--ins1", tmp_path / "ins1.csv", "--imu2", tmp_path / "imu2.csv",
                        "--out", tmp_path / "c3.csv", "--state-out", tmp_path / "imu2.csv"],
                       capture_output=True, text=True)
    assert r.returncode == 2
    r = subprocess.run([exe, "--log", cap, "--set", "bus.ins1_profile=imu"], capture_output=True,
                       text=True)
    assert r.returncode == 2


@pytest.fixture(scope="module")
def car2(tmp_path_factory):
    """The car drive of seed 2 (master at 10 Hz, 15 ms late) and its CSV-run estimate."""
    from twinalign import scenario
    d = tmp_path_factory.mktemp("car2")
    transfer_sim.write_outputs(transfer_sim.simulate(scenario.load("car_swing"), seed=2), d)
    subprocess.run([str(ROOT / "build" / "twinalign"), "--ins1", d / "ins1.csv", "--imu2",
                    d / "imu2.csv", "--out", d / "csv.csv", "-q"], check=True)
    return d


@pytest.mark.parametrize("profile", ["sbg", "xsens", "oxts"])
def test_vendor_master_beside_the_imu(car2, tmp_path, profile):
    """A vendor INS as the master (its own frames, clock and 1 ms transmit delay + jitter;
    twinalign-ins2can --profile1 P --imu2) and the MEMS IMU on IMU2_A/IMU2_B, tagged in GPS time,
    through `twinalign --log`: every master record fused, the misalignment within 1 arcmin and 3
    sigma of the truth. The time offset takes what the vendor's clock adds: OxTS's DateTime
    puts the master's records (15 ms late, off GPS's 10 ms grid) on that grid, 5 ms later."""
    from twinalign import estimate, ins2can
    cap = tmp_path / "cap.log"
    # SBG's default IDs reach 0x110's range: INS2 elsewhere
    ins2can.convert_imu(car2 / "ins1.csv", car2 / "imu2.csv", cap, bases=(0x100, 0x300),
                        profile1=profile, seed=3)
    r = subprocess.run([str(ROOT / "build" / "twinalign"), "--log", cap,
                        "--set", f"bus.ins1_profile={profile}", "--set", "bus.ins2_profile=imu",
                        "--set", "bus.ins2_base=0x300", "--out", tmp_path / "log.csv"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    print("\n" + r.stdout)
    assert "1001 INS1 epochs, 9999 IMU samples (0 incomplete, 1 without clock)" in r.stdout
    assert "1001 INS1 records: 1000 fused" in r.stdout and "healthy" in r.stdout
    est = estimate.read(tmp_path / "log.csv")
    truth = estimate.truth_angles(car2 / "truth.json")
    _, err, sig = estimate.errors(est, truth)
    assert np.all(np.abs(err[-1]) <= 60.0), err[-1]
    assert np.all(np.abs(err[-1]) <= 3 * sig[-1]), (err[-1], sig[-1])
    dt = est["time_offset_ms"][-1]
    assert abs(dt - (-20.0 if profile == "oxts" else -15.0)) < 1.0, dt


def test_ins2can_imu_takes_a_vendor_master_only(car2, tmp_path):
    import sys
    cmd = [sys.executable, "-m", "twinalign.ins2can", "--ins1", car2 / "ins1.csv", "--imu2",
           car2 / "imu2.csv", "--out", tmp_path / "c.log"]
    r = subprocess.run(cmd + ["--profile1", "xsens"], capture_output=True, text=True)
    assert r.returncode == 0 and "wrote 27009 frames" in r.stdout, r.stderr
    r = subprocess.run(cmd + ["--profile2", "sbg"], capture_output=True, text=True)
    assert r.returncode == 2 and "no --profile2" in r.stderr


def test_observability_for_the_transfer_mode(tmp_path):
    """twinalign-observability on a transfer scenario: the covariance analysis of the transfer
    filter on an error-free copy of the drive says which axes the drive shows, and when."""
    from twinalign import observability
    assert observability.main(["--scenario", "car_swing", "--out", str(tmp_path / "a")]) == 0
    res = json.loads((tmp_path / "a" / "observability.json").read_text())
    assert res["mode"] == "transfer"
    assert all(res["verdict"][a]["observable"] for a in ("dtheta", "dgamma", "dpsi"))
    assert all(res["verdict"][a]["from_s"] < 60 for a in ("dtheta", "dgamma", "dpsi"))
    assert (tmp_path / "a" / "observability.png").stat().st_size > 10000
    assert observability.main(["--scenario", "car_straight", "--out", str(tmp_path / "b")]) == 0
    res = json.loads((tmp_path / "b" / "observability.json").read_text())
    assert not any(res["verdict"][a]["observable"] for a in ("dtheta", "dgamma", "dpsi"))


def test_report_for_the_transfer_mode(tmp_path):
    """twinalign-report on a transfer estimate: the misalignment, time offset and lever arm rows
    and figures as for two INSs, and the slave's biases against the truth (biases.png)."""
    from twinalign import report, scenario
    transfer_sim.write_outputs(transfer_sim.simulate(scenario.load("car_swing"), seed=4), tmp_path)
    subprocess.run([str(ROOT / "build" / "twinalign"), "--ins1", tmp_path / "ins1.csv", "--imu2",
                    tmp_path / "imu2.csv", "--out", tmp_path / "est.csv", "-q"], check=True)
    assert report.main(["--est", str(tmp_path / "est.csv"), "--truth", str(tmp_path / "truth.json"),
                        "--out", str(tmp_path / "rep")]) == 0
    page = (tmp_path / "rep" / "index.md").read_text()
    assert "| gyro bias z [deg/h] |" in page and "| accel bias x [mg] |" in page
    assert "![biases](biases.png)" in page and (tmp_path / "rep" / "biases.png").stat().st_size > 10000


@pytest.mark.parametrize("clock_s", [0.65, -0.65, 1.5])
def test_raw_clocks_the_coarse_search_finds(tmp_path, clock_s):
    """The IMU's own clock, `clock_s` off INS1's (its tags moved by that: dt = clock_s and the
    master's 15 ms latency against it): within +-1 s the coarse search finds it to 5 ms, the
    calibration restarts on that time base and ends within 3 sigma, converged; beyond, the
    streams are flagged unaligned after tx.unaligned_after_s and nothing reads converged
    (before the search a clock 650 ms off gave 8-24 deg errors, "healthy")."""
    from twinalign import estimate, scenario
    res = transfer_sim.simulate(scenario.load("car_swing"), seed=4)
    transfer_sim.write_outputs(res, tmp_path)
    truth = json.loads((tmp_path / "truth.json").read_text())
    imu = (tmp_path / "imu2.csv").read_text().splitlines()
    shifted = [imu[0]] + [f"{float(l.split(',', 1)[0]) + clock_s:.6f}," + l.split(",", 1)[1]
                          for l in imu[1:]]
    (tmp_path / "imu_clock.csv").write_text("\n".join(shifted) + "\n")
    for scalar in ("float", "double"):
        out = tmp_path / f"e_{scalar}.csv"
        r = subprocess.run([ROOT / "build" / f"twinalign-{scalar}", "--ins1", tmp_path / "ins1.csv",
                            "--imu2", tmp_path / "imu_clock.csv", "--out", out],
                           capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        e = estimate.read(out)
        want_ms = (clock_s + truth["time_offset_s"]) * 1e3
        print(f"\nclock {clock_s:+.2f} s, {scalar}: time offset {e['time_offset_ms'][-1]:.3f} ms "
              f"(truth {want_ms:.3f}), unaligned {int(e['time_unaligned'][-1])}, converged "
              f"{int(e['converged'][-1])}, errors " +
              " ".join(f"{e[a + '_arcsec'][-1] - truth['misalignment_arcsec'][a]:.1f}"
                       f" ({abs(e[a + '_arcsec'][-1] - truth['misalignment_arcsec'][a]) / e['sigma_' + a + '_arcsec'][-1]:.1f} sigma)"
                       for a in estimate.AXES))
        if abs(clock_s) <= 1.0:
            assert abs(e["time_offset_ms"][-1] - want_ms) < 5.0
            assert e["time_unaligned"][-1] == 0 and int(e["converged"][-1]) == 7
            for a in estimate.AXES:
                err = e[a + "_arcsec"][-1] - truth["misalignment_arcsec"][a]
                assert abs(err) <= 3 * e["sigma_" + a + "_arcsec"][-1], a
        else:
            assert e["time_unaligned"][-1] == 1 and int(e["converged"][-1]) == 0
            assert e["conv_time"][-1] == 0 and e["conv_lever"][-1] == 0
