"""twinalign-sim as a user meets it: outputs, determinism, errors that name the field."""

import json
import subprocess
import sys

import numpy as np
import pytest

from twinalign import imu, ins_csv, scenario, sim, sim_cli

from conftest import preset_doc

SHORT = [{"type": "static", "duration_s": 2}, {"type": "accelerate", "duration_s": 3, "accel_mps2": 1.0},
         {"type": "turn", "duration_s": 4, "angle_deg": 20}, {"type": "cruise", "duration_s": 1}]


def _short_scenario(tmp_path, **changes):
    doc = preset_doc("paper")
    doc["segments"] = SHORT
    doc["name"] = "short"
    doc.update(changes)
    path = tmp_path / "short.json"
    path.write_text(json.dumps(doc))
    return path


def _run(*args):
    return subprocess.run([sys.executable, "-m", "twinalign.sim_cli", *map(str, args)],
                          capture_output=True, text=True)


def test_outputs_and_formats(tmp_path):
    scen = _short_scenario(tmp_path)
    out = tmp_path / "o"
    r = _run("--scenario", scen, "--seed", 4, "--out", out)
    assert r.returncode == 0, r.stderr
    for f in ("ins1.csv", "ins2.csv", "truth.csv", "truth.json", "trajectory.png", "attitude.png", "speed.png"):
        assert (out / f).stat().st_size > 0, f
    assert (out / "ins1.csv").read_text().splitlines()[0] == ins_csv.HEADER
    d = ins_csv.read(out / "ins1.csv")
    assert len(d["t"]) == 10 * 200 + 1 and np.all(np.diff(d["t"]) > 0)
    assert np.all((d["heading_deg"] >= 0) & (d["heading_deg"] < 360))
    truth = json.loads((out / "truth.json").read_text())
    assert truth["misalignment_arcsec"] == pytest.approx({"dtheta": 360.0, "dgamma": 360.0, "dpsi": 360.0})
    assert truth["seed"] == 4 and truth["scenario"] == "short"
    assert len(truth["ins1"]["imu_errors"]["gyro_bias_dph"]) == 3
    assert truth["ins1"]["imu_errors"]["gyro_bias_dph"] != truth["ins2"]["imu_errors"]["gyro_bias_dph"]
    png = (out / "attitude.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 20000   # a drawn figure, not a blank


def test_same_seed_same_bytes_and_different_seeds_differ(tmp_path):
    scen = _short_scenario(tmp_path)
    for name, seed in (("a", 7), ("b", 7), ("c", 8)):
        assert _run("--scenario", scen, "--seed", seed, "--out", tmp_path / name).returncode == 0
    for f in ("ins1.csv", "ins2.csv", "truth.csv", "truth.json", "attitude.png"):
        assert (tmp_path / "a" / f).read_bytes() == (tmp_path / "b" / f).read_bytes(), f
    for f in ("ins1.csv", "ins2.csv", "truth.json"):
        assert (tmp_path / "a" / f).read_bytes() != (tmp_path / "c" / f).read_bytes(), f
    assert (tmp_path / "a" / "truth.csv").read_bytes() == (tmp_path / "c" / "truth.csv").read_bytes()


def test_the_two_ins_draw_independent_noise():
    sc = scenario.parse({**preset_doc("static"), "segments": [{"type": "static", "duration_s": 20}]})
    res = sim.simulate(sc, seed=3)
    v1 = np.diff(res.ins1.out.v_n[:, 0])
    v2 = np.diff(res.ins2.out.v_n[:, 0])
    assert abs(np.corrcoef(v1, v2)[0, 1]) < 0.05


def test_noise_and_bias_have_the_configured_size():
    rng = np.random.default_rng(0)
    n, dt = 200000, 0.0025
    zeros = np.zeros((n, 3))
    err = imu.ImuErrors(gyro_bias_dph=[0.0, 0.0, 1.0], gyro_arw_dpsh=0.01,
                        accel_bias_ug=[50.0, 0.0, 0.0], accel_vrw_ugpshz=10.0)
    dth, dv, real = imu.apply(zeros, zeros, dt, err, rng)
    # angle random walk: std per sample = ARW * sqrt(dt)
    assert np.std(dth[:, 0]) == pytest.approx(0.01 * imu.DPSH * np.sqrt(dt), rel=0.01)
    assert np.mean(dth[:, 2]) / dt == pytest.approx(imu.DPH, rel=0.01)
    assert np.std(dv[:, 1]) == pytest.approx(10.0 * imu.UGPSHZ * np.sqrt(dt), rel=0.01)
    assert np.mean(dv[:, 0]) / dt == pytest.approx(50.0 * imu.UG, rel=0.02)
    assert real["gyro_bias_dph"] == [0.0, 0.0, 1.0]


def test_gauss_markov_has_its_sigma_and_correlation():
    rng = np.random.default_rng(1)
    n, dt = 2000000, 0.05            # 10^4 correlation times: ~1 % statistical scatter
    zeros = np.zeros((n, 3))
    err = imu.ImuErrors(gyro_gm_sigma_dph=2.0, gyro_gm_tau_s=10.0)
    dth, _, _ = imu.apply(zeros, zeros, dt, err, rng)
    x = dth / dt / imu.DPH
    assert np.std(x) == pytest.approx(2.0, rel=0.03)
    lag = int(10.0 / dt)
    rho = np.mean([np.corrcoef(x[:-lag, i], x[lag:, i])[0, 1] for i in range(3)])
    assert rho == pytest.approx(np.exp(-1.0), abs=0.03)
    # the closed-form blocks equal the plain recursion
    short = imu._gauss_markov(1.0, 0.5, 0.01, 1000, np.random.default_rng(5))
    r = np.random.default_rng(5)
    a = np.exp(-0.02)
    drive = r.standard_normal((1000, 3)) * np.sqrt(1 - a * a)
    ref, xk = np.empty((1000, 3)), r.standard_normal(3)
    for k in range(1000):
        xk = a * xk + drive[k]
        ref[k] = xk
    assert np.allclose(short, ref, atol=1e-12)


def test_yaml_scenario(tmp_path):
    yaml = pytest.importorskip("yaml")
    doc = preset_doc("paper")
    doc["segments"] = SHORT
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(doc))
    assert _run("--scenario", path, "--out", tmp_path / "o", "--no-plots").returncode == 0
    assert not (tmp_path / "o" / "speed.png").exists()


@pytest.mark.parametrize("change, field", [
    ({"segments": [{"type": "turn", "duration_s": 10, "angle_deg": "ninety"}]}, "segments[0].angle_deg"),
    ({"segments": [{"type": "hover", "duration_s": 10}]}, "segments[0].type"),
    ({"segments": [{"type": "turn", "duration_s": 10}]}, "segments[0]"),
    ({"segments": [{"type": "cruise", "duration_s": -5}]}, "segments[0].duration_s"),
    ({"segments": [{"type": "cruise", "duration_s": 5, "ramp_s": 4}]}, "segments[0].ramp_s"),
    ({"segments": [{"type": "decelerate", "duration_s": 5, "decel_mps2": 1}]}, "segments[0]"),
    ({"segments": [{"type": "cruise", "duration_s": 5, "speed": 3}]}, "segments[0].speed"),
    ({"misalignment_deg": {"dtheta": 0.1, "dgamma": 0.1}}, "misalignment_deg.dpsi"),
    ({"lever_arm_m": [1, 2]}, "lever_arm_m"),
    ({"output_rate_hz": 150}, "output_rate_hz"),
    ({"initial": {"lat_deg": 95, "lon_deg": 0}}, "initial.lat_deg"),
    ({"ins2": {"imu": {"gyro_bias_dph": "big"}}}, "ins2.imu.gyro_bias_dph"),
    ({"ins1": {"imu": {"gyro_bias": 0.1}}}, "ins1.imu.gyro_bias"),
    ({"vertical_damping": {"enabled": "yes"}}, "vertical_damping.enabled"),
    ({"colour": "red"}, "colour"),
])
def test_bad_scenario_names_the_field(tmp_path, change, field):
    path = _short_scenario(tmp_path, **change)
    r = _run("--scenario", path, "--out", tmp_path / "o")
    assert r.returncode == 2
    assert "Traceback" not in r.stderr
    assert f"{field}:" in r.stderr, r.stderr


def test_unreadable_and_malformed_files(tmp_path):
    r = _run("--scenario", tmp_path / "missing.json", "--out", tmp_path / "o")
    assert r.returncode == 2 and "cannot read" in r.stderr and "Traceback" not in r.stderr
    bad = tmp_path / "bad.json"
    bad.write_text('{"segments": [\n  {"type": "static",, }]}')
    r = _run("--scenario", bad, "--out", tmp_path / "o")
    assert r.returncode == 2 and "line 2" in r.stderr and "Traceback" not in r.stderr


def test_help_list_and_show(capsys):
    with pytest.raises(SystemExit) as e:
        sim_cli.main(["--help"])
    assert e.value.code == 0
    assert "--scenario" in capsys.readouterr().out
    assert sim_cli.main(["--list"]) == 0
    listing = capsys.readouterr().out
    for name in scenario.PRESETS:
        assert name in listing
    assert sim_cli.main(["--show", "level"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert all(s["type"] in ("static", "accelerate", "decelerate", "cruise") for s in doc["segments"])
    assert sim_cli.main([]) == 2          # --out missing: a clear error, not a traceback


def test_every_preset_loads_and_has_the_motion_it_claims():
    for name in scenario.PRESETS:
        sc = scenario.load(name)
        kinds = {s.kind for s in sc.segments}
        # the dual-INS drives last 600 s; the transfer ones (INS2 a raw IMU) 100 s, the drone 90
        assert sc.profile.duration == (600.0 if sc.transfer is None else 90.0 if name == "drone"
                                       else 100.0)
        if name == "drone":     # a flight controller's solution as the master, a clock 0.68 s off
            assert {"roll", "pitch", "turn"} <= kinds and sc.time_offset_s == 0.68
            assert sc.transfer.master_att_noise_deg == 0.1 and sc.transfer.master_alt_lsb_m == 0.1
            assert sc.transfer.master_heading_wander_deg == 0.5
        if name == "car_swing":
            assert sum(s.kind == "roll" for s in sc.segments) == 6     # three swings out and back
            assert sc.transfer.master_rate_hz == 10 and sc.transfer.master_latency_s == 0.015
        if name == "car_straight":
            assert kinds == {"cruise"}
        if name == "paper":
            assert {"turn", "pitch", "accelerate", "decelerate", "cruise"} <= kinds
        if name == "straight":
            assert "turn" not in kinds and "pitch" in kinds
        if name == "level":
            assert not kinds & {"turn", "pitch", "roll"}
        if name == "static":
            assert kinds == {"static"}


def test_repo_conventions_copy_matches_the_shared_contract():
    from pathlib import Path
    root = Path(__file__).resolve().parents[2]
    shared = root.parent / "shared" / "docs" / "conventions.md"
    if not shared.is_file():
        pytest.skip("no shared/ beside this checkout")
    ours = (root / "docs" / "conventions.md").read_text()
    assert shared.read_text() in ours
