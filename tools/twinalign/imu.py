"""IMU error model of the paper's Eqs. 6-7, applied to ideal increments.

    gyro:  w_meas = (I + S_g) w + eps_b + eps_r + w_g,    d(eps_r)/dt = -eps_r / tau_G + w_gr
    accel: f_meas = (I + S_a) f + nab_b + nab_r + w_a,    d(nab_r)/dt = -nab_r / tau_A + w_ar

eps_b, nab_b: random constants; eps_r, nab_r: first-order Gauss-Markov with steady-state
sigma and correlation time; w_g, w_a: white (angle / velocity random walk); S: diagonal
scale-factor errors. A constant given as one number is the 1-sigma of a per-axis draw
(so Monte Carlo seeds vary it); given as three numbers it is used as is.
"""

import math
from dataclasses import dataclass

import numpy as np

DEG = math.pi / 180.0
DPH = DEG / 3600.0                 # deg/h -> rad/s
DPSH = DEG / 60.0                  # deg/sqrt(h) -> rad/sqrt(s)
G0 = 9.80665
UG = 1e-6 * G0                     # micro-g -> m/s^2
UGPSHZ = UG                        # ug/sqrt(Hz) -> (m/s^2)/sqrt(Hz) = m/s/sqrt(s)
PPM = 1e-6


@dataclass(frozen=True)
class ImuErrors:
    """Error parameters, in the units of their names (as in the scenario file)."""
    gyro_bias_dph: object = 0.0          # float (1-sigma) or 3 floats (fixed)
    gyro_arw_dpsh: float = 0.0
    gyro_gm_sigma_dph: float = 0.0
    gyro_gm_tau_s: float = 3600.0
    gyro_sf_ppm: object = 0.0
    accel_bias_ug: object = 0.0
    accel_vrw_ugpshz: float = 0.0
    accel_gm_sigma_ug: float = 0.0
    accel_gm_tau_s: float = 3600.0
    accel_sf_ppm: object = 0.0


def _constant(spec, rng):
    if np.ndim(spec) == 0:
        return float(spec) * rng.standard_normal(3)
    return np.asarray(spec, dtype=float).copy()


def _gauss_markov(sigma, tau, dt, n, rng):
    """Discrete first-order Gauss-Markov sequence (n, 3), started in steady state.

    x_i = a x_(i-1) + d_i, evaluated in closed form per block as
    x_i = a^i (a x + sum_(j<=i) a^-j d_j), blocks short enough that a^-j stays below 1e3
    (so no digits are lost) and the recursion costs numpy calls per block, not per sample.
    """
    out = np.zeros((n, 3))
    if sigma <= 0.0:
        return out
    a = math.exp(-dt / tau)
    drive = rng.standard_normal((n, 3)) * (sigma * math.sqrt(1.0 - a * a))
    x = rng.standard_normal(3) * sigma
    block = max(1, int(math.log(1e3) * tau / dt))
    for s in range(0, n, block):
        d = drive[s:s + block]
        i = np.arange(d.shape[0])[:, None]
        out[s:s + block] = a**i * (a * x + np.cumsum(a ** (-i) * d, axis=0))
        x = out[s + d.shape[0] - 1]
    return out


def apply(dtheta, dvel, dt, errors, rng):
    """Corrupt ideal increments (K, 3) sampled every dt seconds.

    Returns (dtheta_meas, dvel_meas, realised) where realised is a JSON-ready dict of the
    drawn constants in the scenario's units. Draw order is fixed, so a seed reproduces all.
    """
    n = dtheta.shape[0]
    gb = _constant(errors.gyro_bias_dph, rng)
    ab = _constant(errors.accel_bias_ug, rng)
    gsf = _constant(errors.gyro_sf_ppm, rng)
    asf = _constant(errors.accel_sf_ppm, rng)
    wg = rng.standard_normal((n, 3)) * (errors.gyro_arw_dpsh * DPSH * math.sqrt(dt))
    wa = rng.standard_normal((n, 3)) * (errors.accel_vrw_ugpshz * UGPSHZ * math.sqrt(dt))
    gm_g = _gauss_markov(errors.gyro_gm_sigma_dph * DPH, errors.gyro_gm_tau_s, dt, n, rng)
    gm_a = _gauss_markov(errors.accel_gm_sigma_ug * UG, errors.accel_gm_tau_s, dt, n, rng)
    dth = dtheta * (1.0 + gsf * PPM) + (gb * DPH + gm_g) * dt + wg
    dv = dvel * (1.0 + asf * PPM) + (ab * UG + gm_a) * dt + wa
    realised = {
        "gyro_bias_dph": gb.tolist(),
        "accel_bias_ug": ab.tolist(),
        "gyro_sf_ppm": gsf.tolist(),
        "accel_sf_ppm": asf.tolist(),
        "gyro_arw_dpsh": errors.gyro_arw_dpsh,
        "accel_vrw_ugpshz": errors.accel_vrw_ugpshz,
        "gyro_gm_sigma_dph": errors.gyro_gm_sigma_dph,
        "gyro_gm_tau_s": errors.gyro_gm_tau_s,
        "accel_gm_sigma_ug": errors.accel_gm_sigma_ug,
        "accel_gm_tau_s": errors.accel_gm_tau_s,
    }
    return dth, dv, realised
