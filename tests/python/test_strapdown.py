"""The strapdown mechanization and the error injection against INS error theory."""

import math

import numpy as np
import pytest

from twinalign import earth, ins_csv, scenario, sim
from twinalign.rotation import attitude_to_dcm, dcm_to_misalignment

from conftest import ARCSEC, attitude_error, position_error_m, preset_doc


def test_error_free_ins_tracks_truth_over_paper_scenario(paper_ideal):
    """Exact increments + coning/sculling: far below 0.01", 0.01 mm/s and 1 cm in 600 s."""
    for name, run in (("ins1", paper_ideal.ins1), ("ins2", paper_ideal.ins2)):
        att = np.max(np.linalg.norm(attitude_error(run), axis=1)) / ARCSEC
        vel = np.max(np.abs(run.out.v_n - run.true_v_n))
        pos = np.max(np.abs(position_error_m(run)))
        print(f"{name}: max attitude error {att:.2e} arcsec, velocity {vel * 1e3:.2e} mm/s, "
              f"position {pos * 1e2:.2e} cm")
        assert att < 0.01
        assert vel < 1e-5
        assert pos < 0.01


def test_ins2_against_ins1_reproduces_misalignment_at_every_epoch(paper_ideal, tmp_path):
    """Read back from the CSVs: C_b2^b1 = (C_b1^n)^T C_b2^n gives the configured angles."""
    sim.write_outputs(paper_ideal, tmp_path)
    a = ins_csv.read(tmp_path / "ins1.csv")
    b = ins_csv.read(tmp_path / "ins2.csv")
    assert np.array_equal(a["t"], b["t"])
    c1 = attitude_to_dcm(a["roll_deg"], a["pitch_deg"], a["heading_deg"])
    c2 = attitude_to_dcm(b["roll_deg"], b["pitch_deg"], b["heading_deg"])
    got = np.stack(dcm_to_misalignment(np.swapaxes(c1, -1, -2) @ c2), -1)
    want = np.radians(paper_ideal.scenario.misalignment_deg)
    err = np.max(np.abs(got - want), axis=0) / ARCSEC
    print(f"max misalignment error over {len(got)} epochs (dtheta, dgamma, dpsi): {err} arcsec")
    assert np.all(err < 0.01)
    # the drive really turns and climbs, so this is not a level-only check
    assert np.ptp(np.unwrap(np.radians(a["heading_deg"]))) > np.radians(150)
    assert np.ptp(a["pitch_deg"]) > 8.0


def _static_with_gyro_bias(bias_dph, seconds=120):
    doc = preset_doc("static")
    doc["segments"] = [{"type": "static", "duration_s": seconds}]
    doc["initial"]["heading_deg"] = 30.0
    for k in ("ins1", "ins2"):
        doc[k]["imu"] = {"gyro_bias_dph": list(bias_dph)}
    return scenario.parse(doc)


@pytest.mark.parametrize("axis", [0, 1, 2])
def test_single_gyro_bias_grows_errors_as_theory_says(axis):
    """Static INS, one gyro bias: phi' = phi x w_in + dw_in - eps^n, dv' = f x phi.

    Short-time closed form (t << Schuler period, w = w_ie^n, w_s^2 = g / R): the tilt feeds
    velocity errors, whose transport-rate terms dw_in = (-dv_N, dv_E, dv_E tan L) / R come back:
        phi(t) = -eps t + (w x eps) t^2 / 2 - w x (w x eps) t^3 / 6
                 + w_s^2 (eps_E, eps_N, eps_N tan L) t^3 / 6
    """
    bias = [0.0, 0.0, 0.0]
    bias[axis] = 0.5                                       # deg/h
    sc = _static_with_gyro_bias(bias)
    res = sim.simulate(sc, seed=0)
    run = res.ins1
    phi = attitude_error(run)
    t = res.t_true[:, None]
    eps = run.true_C_bn[0] @ (np.array(bias) * math.pi / 180 / 3600)
    w = np.array([0.0, earth.OMEGA_IE * math.cos(sc.initial.lat), earth.OMEGA_IE * math.sin(sc.initial.lat)])
    ws2 = earth.gravity(sc.initial.lat, sc.initial.alt) / (earth.A + sc.initial.alt)
    level = np.array([eps[0], eps[1], eps[1] * math.tan(sc.initial.lat)])
    pred = (-eps * t + np.cross(w, eps) * t**2 / 2 - np.cross(w, np.cross(w, eps)) * t**3 / 6
            + ws2 * level * t**3 / 6)
    err = np.abs(phi - pred) / ARCSEC
    scale = np.linalg.norm(eps) * t[-1, 0] / ARCSEC
    print(f"gyro axis {axis}: |phi| at {t[-1, 0]:.0f} s = {np.linalg.norm(phi[-1]) / ARCSEC:.3f}\", "
          f"max deviation from closed form {err.max():.2e}\"")
    # heading error (up) and level errors each grow as predicted; the truncated terms are
    # O((w t)^3) and O(ws^2 w t^4), below 1e-4 of the leading term over 120 s
    assert err.max() < 2e-4 * scale
    # and the leading term is what it is: -eps t
    assert np.allclose(phi[-1], -eps * t[-1, 0], rtol=0.02, atol=0.01 * ARCSEC * scale)


def test_gyro_bias_tilts_velocity_as_theory_says():
    """A level gyro bias makes the INS tilt; the tilt drives velocity dv_N = g phi_E t / 2."""
    sc = _static_with_gyro_bias([0.5, 0.0, 0.0], seconds=60)
    res = sim.simulate(sc, seed=0)
    run = res.ins1
    eps = run.true_C_bn[0] @ (np.array([0.5, 0.0, 0.0]) * math.pi / 180 / 3600)
    g = earth.gravity(sc.initial.lat, sc.initial.alt)
    t = res.t_true[-1]
    # dv' = f x phi with f = (0, 0, g): dv_E = -g phi_N, dv_N = g phi_E; phi = -eps t
    pred = np.array([g * eps[1], -g * eps[0]]) * t**2 / 2
    got = run.out.v_n[-1, :2] - run.true_v_n[-1, :2]
    assert np.allclose(got, pred, rtol=0.01)


def test_lever_arm_changes_ins2_position_and_still_tracks_its_truth():
    doc = preset_doc("figure8")
    doc["lever_arm_m"] = [0.5, 2.0, -0.3]
    for k in ("ins1", "ins2"):
        doc[k]["imu"] = {}
    doc["segments"] = doc["segments"][:6]
    sc = scenario.parse(doc)
    res = sim.simulate(sc, seed=0)
    r1, r2 = res.ins1, res.ins2
    # INS2 sits 2.1 m from INS1 (geometry), and its own mechanization follows it
    sep = np.linalg.norm(earth.geodetic_to_ecef(r2.out.lat, r2.out.lon, r2.out.alt)
                         - earth.geodetic_to_ecef(r1.out.lat, r1.out.lon, r1.out.alt), axis=1)
    assert np.allclose(sep, np.linalg.norm(doc["lever_arm_m"]), atol=1e-4)
    att = np.max(np.linalg.norm(attitude_error(r2), axis=1)) / ARCSEC
    vel = np.max(np.abs(r2.out.v_n - r2.true_v_n))
    pos = np.max(np.abs(position_error_m(r2)))
    print(f"lever arm INS2: attitude {att:.2e}\", velocity {vel:.2e} m/s, position {pos:.2e} m")
    assert att < 0.01 and vel < 1e-5 and pos < 0.01
    # in turns the lever arm shows in INS2's velocity: w x r, up to 2 m * 6 deg/s = 0.2 m/s
    dv = np.max(np.linalg.norm(r2.out.v_n - r1.out.v_n, axis=1))
    assert 0.1 < dv < 0.5


def test_time_offset_shifts_ins2_tags_only(tmp_path):
    doc = preset_doc("level")
    doc["time_offset_s"] = 0.0025
    doc["segments"] = doc["segments"][:4]
    res = sim.simulate(scenario.parse(doc), seed=2)
    assert np.allclose(res.ins2.t - res.ins1.t, 0.0025, atol=1e-12)
    sim.write_outputs(res, tmp_path)
    b = ins_csv.read(tmp_path / "ins2.csv")
    assert math.isclose(b["t"][0], 0.0025, abs_tol=1e-9)
    assert np.all(np.diff(b["t"]) > 0)


def test_initial_platform_error_is_applied_with_its_sign():
    doc = preset_doc("static")
    doc["segments"] = [{"type": "static", "duration_s": 1}]
    doc["ins1"] = {"imu": {}, "initial_attitude_error_arcsec": [10.0, -20.0, 30.0]}
    res = sim.simulate(scenario.parse(doc), seed=0)
    phi0 = attitude_error(res.ins1)[0] / ARCSEC
    assert np.allclose(phi0, [10.0, -20.0, 30.0], atol=1e-6)


def test_free_vertical_channel_diverges_and_damping_holds_it():
    doc = preset_doc("static")
    doc["segments"] = [{"type": "static", "duration_s": 300}]
    for k in ("ins1", "ins2"):
        doc[k]["imu"] = {"accel_bias_ug": [0.0, 0.0, 50.0]}
    damped = sim.simulate(scenario.parse(doc), seed=0)
    doc["vertical_damping"] = {"enabled": False}
    free = sim.simulate(scenario.parse(doc), seed=0)
    h_free = abs(free.ins1.out.alt[-1] - free.ins1.true_alt[-1])
    h_damped = abs(damped.ins1.out.alt[-1] - damped.ins1.true_alt[-1])
    # free: 0.5 * 50 ug * t^2 = 22 m (plus the unstable gravity feedback); damped: centimetres
    assert h_free > 20.0
    assert h_damped < 0.2
