"""The Python rotations follow conventions.md; the truth's body rate matches its attitude."""

import math

import numpy as np

from twinalign import earth, scenario, trajectory
from twinalign.rotation import (attitude_to_dcm, dcm_to_attitude, dcm_to_euler, dcm_to_quat,
                                dcm_to_rotvec, euler_to_dcm, misalignment_to_dcm, quat_to_dcm,
                                rotvec_to_dcm, rotvec_to_quat)


def test_heading_90_points_forward_east():
    c = attitude_to_dcm(0.0, 0.0, 90.0)
    assert np.allclose(c @ [0, 1, 0], [1, 0, 0], atol=1e-15)


def test_pitch_and_roll_signs():
    assert (attitude_to_dcm(0, 10, 0) @ [0, 1, 0])[2] > 0.17      # nose up
    assert (attitude_to_dcm(10, 0, 0) @ [1, 0, 0])[2] < -0.17     # right side down


def test_level_vehicle_misalignment_is_exact():
    mis = np.radians([0.1, -0.2, 0.3])
    for h in (0.0, 45.0, 181.0, 359.9):
        c2 = attitude_to_dcm(0, 0, h) @ misalignment_to_dcm(*mis)
        roll, pitch, heading = dcm_to_attitude(c2)
        assert math.isclose(pitch, 0.1, abs_tol=1e-12)
        assert math.isclose(roll, -0.2, abs_tol=1e-12)
        assert math.isclose(((heading - (h - 0.3)) + 180) % 360 - 180, 0.0, abs_tol=1e-10)


def test_round_trips():
    rng = np.random.default_rng(3)
    ang = rng.uniform([-np.pi, -1.4, -np.pi], [np.pi, 1.4, np.pi], size=(200, 3))
    c = euler_to_dcm(ang[:, 0], ang[:, 1], ang[:, 2])
    back = np.stack(dcm_to_euler(c), -1)
    assert np.allclose(back, ang, atol=1e-12)
    q = dcm_to_quat(c)
    assert np.allclose(quat_to_dcm(q), c, atol=1e-14)
    phi = rng.normal(size=(200, 3))
    phi *= (np.minimum(np.linalg.norm(phi, axis=1), 3.0) / np.linalg.norm(phi, axis=1))[:, None]
    assert np.allclose(dcm_to_rotvec(rotvec_to_dcm(phi)), phi, atol=1e-10)
    assert np.allclose(quat_to_dcm(rotvec_to_quat(phi)), rotvec_to_dcm(phi), atol=1e-14)


def test_scalar_and_vector_earth_models_agree():
    lat = np.radians(np.linspace(-80, 80, 17))
    for h in (-100.0, 0.0, 3000.0):
        rm, rn = earth.radii(lat)
        g = earth.gravity(lat, h)
        for i, la in enumerate(lat):
            assert earth.radii_scalar(la) == (rm[i], rn[i])
            assert earth.gravity_scalar(la, h) == g[i]
    assert math.isclose(earth.gravity(0.0, 0.0), 9.7803253359, rel_tol=1e-12)


def test_ecef_round_trip():
    lat, lon, h = np.radians(39.98), np.radians(116.34), 50.0
    r = earth.geodetic_to_ecef(lat, lon, h)
    back = earth.ecef_to_geodetic(r)
    assert abs(back[0] - lat) < 1e-14 and abs(back[1] - lon) < 1e-14 and abs(back[2] - h) < 1e-8


def test_body_rate_is_the_derivative_of_attitude():
    """w_nb^b from the Euler-rate formula equals C^T dC/dt, through turns, hills and roll."""
    sc = scenario.load("figure8")
    prof = sc.profile
    t = np.linspace(1.0, prof.duration - 1.0, 997)
    dt = 1e-5
    m = trajectory.motion(prof, t)
    cp = trajectory.motion(prof, t + dt)["C_bn"]
    cm = trajectory.motion(prof, t - dt)["C_bn"]
    w_fd = dcm_to_rotvec(np.swapaxes(cm, -1, -2) @ cp) / (2 * dt)
    assert np.max(np.abs(w_fd - m["w_nb_b"])) < 1e-9
    v_fd = (trajectory.motion(prof, t + dt)["v_n"] - trajectory.motion(prof, t - dt)["v_n"]) / (2 * dt)
    assert np.max(np.abs(v_fd - m["a_n"])) < 1e-6


def test_profile_integrals_match_the_segments():
    sc = scenario.load("paper")
    prof = sc.profile
    assert prof.duration == 600.0
    # the drive starts and ends standing still, heading wraps through north twice
    assert abs(prof.end_values["accel"]) < 1e-12
    ch = prof.evaluate(np.linspace(0, 600, 60001))
    heading = np.degrees(ch["heading_rate"][1]) % 360.0
    assert np.any(heading > 350) and np.any(heading < 10)
    assert np.min(ch["accel"][1]) >= -1e-12
