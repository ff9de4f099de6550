"""WGS-84 earth model: radii, earth rate, transport rate, normal gravity.

All angles in radians, lengths in metres, frames per docs/conventions (n = East-North-Up).
Every function accepts numpy arrays or Python floats (broadcasting), so the vectorised
truth generator and the scalar strapdown loop share one definition.
"""

import math

import numpy as np

A = 6378137.0                      # semi-major axis [m]
F = 1.0 / 298.257223563            # flattening
E2 = F * (2.0 - F)                 # first eccentricity squared
B = A * (1.0 - F)                  # semi-minor axis [m]
OMEGA_IE = 7.292115e-5             # earth rotation rate [rad/s]
GM = 3.986004418e14                # [m^3/s^2]
# Somigliana normal gravity (WGS-84)
GAMMA_E = 9.7803253359             # equatorial normal gravity [m/s^2]
K_SOMIGLIANA = 0.00193185265241
M_RATIO = OMEGA_IE**2 * A**2 * B / GM


def radii(lat):
    """Meridian (R_M) and prime-vertical (R_N) radii of curvature [m] at geodetic lat [rad]."""
    s2 = np.sin(lat) ** 2
    w = 1.0 - E2 * s2
    rn = A / np.sqrt(w)
    rm = rn * (1.0 - E2) / w
    return rm, rn


def gravity(lat, h):
    """Magnitude of WGS-84 normal gravity [m/s^2] at geodetic lat [rad], height h [m].

    The vector in n is (0, 0, -g): along the ellipsoid normal, the usual navigation model.
    """
    s2 = np.sin(lat) ** 2
    g0 = GAMMA_E * (1.0 + K_SOMIGLIANA * s2) / np.sqrt(1.0 - E2 * s2)
    return g0 * (1.0 - 2.0 / A * (1.0 + F + M_RATIO - 2.0 * F * s2) * h + 3.0 * h * h / (A * A))


def omega_ie_n(lat):
    """Earth rate in n [rad/s], shape (..., 3)."""
    lat = np.asarray(lat, dtype=float)
    z = np.zeros_like(lat)
    return np.stack([z, OMEGA_IE * np.cos(lat), OMEGA_IE * np.sin(lat)], axis=-1)


def omega_en_n(lat, h, v):
    """Transport rate in n [rad/s] for earth-relative velocity v (..., 3) in n."""
    rm, rn = radii(lat)
    ve, vn = v[..., 0], v[..., 1]
    return np.stack([-vn / (rm + h), ve / (rn + h), ve * np.tan(lat) / (rn + h)], axis=-1)


def geodetic_to_ecef(lat, lon, h):
    """Geodetic (rad, rad, m) -> ECEF (..., 3) [m]."""
    _, rn = radii(lat)
    cl, sl = np.cos(lat), np.sin(lat)
    return np.stack([(rn + h) * cl * np.cos(lon), (rn + h) * cl * np.sin(lon),
                     (rn * (1.0 - E2) + h) * sl], axis=-1)


def ecef_to_geodetic(r):
    """ECEF (..., 3) [m] -> geodetic (lat, lon, h); iterated to full double precision."""
    x, y, z = r[..., 0], r[..., 1], r[..., 2]
    lon = np.arctan2(y, x)
    p = np.hypot(x, y)
    lat = np.arctan2(z, p * (1.0 - E2))
    for _ in range(6):
        _, rn = radii(lat)
        h = p / np.cos(lat) - rn
        lat = np.arctan2(z, p * (1.0 - E2 * rn / (rn + h)))
    _, rn = radii(lat)
    h = p / np.cos(lat) - rn
    return lat, lon, h


def c_n_e(lat, lon):
    """Rotation n (ENU) -> ECEF, shape (..., 3, 3): columns are the E, N, U unit vectors."""
    sl, cl = np.sin(lat), np.cos(lat)
    so, co = np.sin(lon), np.cos(lon)
    z = np.zeros_like(np.asarray(lat, dtype=float))
    east = np.stack([-so, co, z], axis=-1)
    north = np.stack([-sl * co, -sl * so, cl], axis=-1)
    up = np.stack([cl * co, cl * so, sl], axis=-1)
    return np.stack([east, north, up], axis=-1)


# Scalar versions for the sequential strapdown loop, where numpy's per-call overhead
# would dominate. Same formulas as above; tests hold them equal.
def radii_scalar(lat):
    s = math.sin(lat)
    w = 1.0 - E2 * s * s
    rn = A / math.sqrt(w)
    return rn * (1.0 - E2) / w, rn


def gravity_scalar(lat, h):
    s2 = math.sin(lat) ** 2
    g0 = GAMMA_E * (1.0 + K_SOMIGLIANA * s2) / math.sqrt(1.0 - E2 * s2)
    return g0 * (1.0 - 2.0 / A * (1.0 + F + M_RATIO - 2.0 * F * s2) * h + 3.0 * h * h / (A * A))
