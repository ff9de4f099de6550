"""Strapdown INS mechanization in n = ENU (WGS-84), the algorithm a real INS runs.

Per update (n_sub IMU samples): attitude by rotation vector with coning correction,
velocity with rotation and sculling compensation, earth-rate and transport-rate terms
taken at the extrapolated mid-interval, trapezoidal position, and an optional second-order
altitude damping loop on a reference altitude (a free vertical channel diverges).

The per-update body terms are computed vectorised; the recursion itself is a scalar loop on
Python floats, where numpy's per-call overhead would cost more than the arithmetic.
"""

import math
from dataclasses import dataclass

import numpy as np

from . import earth
from .rotation import dcm_to_quat, quat_to_dcm, rotvec_to_quat


@dataclass
class State:
    lat: float
    lon: float
    alt: float
    v_n: np.ndarray      # (3,)
    C_bn: np.ndarray     # (3, 3)


@dataclass
class Output:
    """Mechanization output at each output epoch (index 0 = initial state)."""
    lat: np.ndarray
    lon: np.ndarray
    alt: np.ndarray
    v_n: np.ndarray      # (N, 3)
    C_bn: np.ndarray     # (N, 3, 3)


def body_increments(dtheta, dvel, n_sub):
    """Coning-corrected rotation vector and compensated velocity increment per update.

    n_sub = 2: two-sample algorithms (phi = a1 + a2 + 2/3 a1 x a2; sculling 2/3(...)).
    n_sub = 1: one sample with the previous cycle's sample (1/12 terms).
    """
    if n_sub == 2:
        a = dtheta.reshape(-1, 2, 3)
        v = dvel.reshape(-1, 2, 3)
        a1, a2, v1, v2 = a[:, 0], a[:, 1], v[:, 0], v[:, 1]
        ang = a1 + a2
        vel = v1 + v2
        phi = ang + (2.0 / 3.0) * np.cross(a1, a2)
        scul = (2.0 / 3.0) * (np.cross(a1, v2) + np.cross(v1, a2))
    elif n_sub == 1:
        ang, vel = dtheta, dvel
        a0 = np.vstack([np.zeros((1, 3)), dtheta[:-1]])
        v0 = np.vstack([np.zeros((1, 3)), dvel[:-1]])
        phi = ang + np.cross(a0, ang) / 12.0
        scul = (np.cross(a0, vel) + np.cross(v0, ang)) / 12.0
    else:
        raise ValueError("n_sub must be 1 or 2")
    dv_sf = vel + 0.5 * np.cross(ang, vel) + scul
    return rotvec_to_quat(phi), dv_sf


def mechanize(dtheta, dvel, imu_dt, n_sub, decim, init, alt_ref=None, damping_tau=None):
    """Run the mechanization over all increments.

    dtheta, dvel: (K, 3) IMU increments in b [rad, m/s]; K a multiple of n_sub * decim.
    init: State at the first sample's start. alt_ref: reference altitude at every update
    epoch (K/n_sub + 1,) for the damping loop, with time constant damping_tau [s]
    (critically damped: k1 = 2/tau, k2 = 1/tau^2); None leaves the channel free.
    Returns Output at every decim-th update epoch.
    """
    qb, dvb = body_increments(dtheta, dvel, n_sub)
    m = qb.shape[0]
    t_up = imu_dt * n_sub
    qb = qb.tolist()
    dvb = dvb.tolist()
    damp = alt_ref is not None and damping_tau is not None
    k1 = 2.0 / damping_tau if damp else 0.0
    k2 = 1.0 / damping_tau**2 if damp else 0.0
    href = alt_ref.tolist() if damp else None

    q0, q1, q2, q3 = (float(x) for x in dcm_to_quat(init.C_bn))
    ve, vn, vu = (float(x) for x in init.v_n)
    lat, lon, h = float(init.lat), float(init.lon), float(init.alt)
    ve_p, vn_p, vu_p, lat_p, h_p = ve, vn, vu, lat, h
    om = earth.OMEGA_IE
    e2, a_e = earth.E2, earth.A
    sin, cos, sqrt = math.sin, math.cos, math.sqrt
    gravity = earth.gravity_scalar

    n_out = m // decim + 1
    out = np.empty((n_out, 10))
    out[0] = (lat, lon, h, ve, vn, vu, q0, q1, q2, q3)
    j = 1
    for k in range(m):
        # mid-interval navigation quantities, extrapolated from the last two epochs
        vem = 1.5 * ve - 0.5 * ve_p
        vnm = 1.5 * vn - 0.5 * vn_p
        latm = 1.5 * lat - 0.5 * lat_p
        hm = 1.5 * h - 0.5 * h_p
        sl, cl = sin(latm), cos(latm)
        w = 1.0 - e2 * sl * sl
        rn = a_e / sqrt(w)
        rm = rn * (1.0 - e2) / w
        wie_n, wie_u = om * cl, om * sl
        wen_e = -vnm / (rm + hm)
        wen_n = vem / (rn + hm)
        wen_u = wen_n * sl / cl
        ze, zn, zu = wen_e * t_up, (wie_n + wen_n) * t_up, (wie_u + wen_u) * t_up
        # specific-force increment into n: C_b^n(k-1) dv, then the half n-frame rotation
        bx, by, bz = dvb[k]
        tx = 2.0 * (q2 * bz - q3 * by)
        ty = 2.0 * (q3 * bx - q1 * bz)
        tz = 2.0 * (q1 * by - q2 * bx)
        dx = bx + q0 * tx + (q2 * tz - q3 * ty)
        dy = by + q0 * ty + (q3 * tx - q1 * tz)
        dz = bz + q0 * tz + (q1 * ty - q2 * tx)
        dx, dy, dz = (dx - 0.5 * (zn * dz - zu * dy),
                      dy - 0.5 * (zu * dx - ze * dz),
                      dz - 0.5 * (ze * dy - zn * dx))
        # gravity and Coriolis at mid-interval
        vum = 1.5 * vu - 0.5 * vu_p
        ce, cn, cu = wen_e, 2.0 * wie_n + wen_n, 2.0 * wie_u + wen_u
        g = gravity(latm, hm)
        ve_new = ve + dx - (cn * vum - cu * vnm) * t_up
        vn_new = vn + dy - (cu * vem - ce * vum) * t_up
        vu_new = vu + dz - (ce * vnm - cn * vem) * t_up - g * t_up
        dh = 0.0
        if damp:
            dh = h - href[k]
            vu_new -= k2 * dh * t_up
        # position, trapezoidal with mid-interval radii
        ve_a, vn_a, vu_a = 0.5 * (ve + ve_new), 0.5 * (vn + vn_new), 0.5 * (vu + vu_new)
        h_new = h + (vu_a - k1 * dh) * t_up
        h_mid = 0.5 * (h + h_new)
        lat_mid = lat + 0.5 * t_up * vn_a / (rm + h_mid)
        s_m = sin(lat_mid)
        w = 1.0 - e2 * s_m * s_m
        rn2 = a_e / sqrt(w)
        rm2 = rn2 * (1.0 - e2) / w
        lat_new = lat + t_up * vn_a / (rm2 + h_mid)
        lon += t_up * ve_a / ((rn2 + h_mid) * cos(lat_mid))
        ve_p, vn_p, vu_p, lat_p, h_p = ve, vn, vu, lat, h
        ve, vn, vu, lat, h = ve_new, vn_new, vu_new, lat_new, h_new
        # attitude: q = q(n(k-1) -> n(k)) * q * q(b(k) -> b(k-1))
        p0, p1, p2, p3 = qb[k]
        r0 = q0 * p0 - q1 * p1 - q2 * p2 - q3 * p3
        r1 = q0 * p1 + q1 * p0 + q2 * p3 - q3 * p2
        r2 = q0 * p2 - q1 * p3 + q2 * p0 + q3 * p1
        r3 = q0 * p3 + q1 * p2 - q2 * p1 + q3 * p0
        zz = ze * ze + zn * zn + zu * zu   # |zeta| < 1e-5 rad: series exact to 1e-30
        n0 = 1.0 - zz / 8.0
        hs = -(0.5 - zz / 48.0)
        n1, n2, n3 = hs * ze, hs * zn, hs * zu
        q0 = n0 * r0 - n1 * r1 - n2 * r2 - n3 * r3
        q1 = n0 * r1 + n1 * r0 + n2 * r3 - n3 * r2
        q2 = n0 * r2 - n1 * r3 + n2 * r0 + n3 * r1
        q3 = n0 * r3 + n1 * r2 - n2 * r1 + n3 * r0
        nq = 1.0 / sqrt(q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3)
        q0, q1, q2, q3 = q0 * nq, q1 * nq, q2 * nq, q3 * nq
        if (k + 1) % decim == 0:
            out[j] = (lat, lon, h, ve, vn, vu, q0, q1, q2, q3)
            j += 1
    return Output(lat=out[:, 0].copy(), lon=out[:, 1].copy(), alt=out[:, 2].copy(),
                  v_n=out[:, 3:6].copy(), C_bn=quat_to_dcm(out[:, 6:10]))
