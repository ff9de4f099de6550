"""Reference trajectory and ideal IMU output, vectorised over the whole drive.

The motion is defined by smooth channel profiles (forward acceleration, heading, pitch and
roll rates), one plateau per segment with raised-cosine ramps, so every channel is C1 and
its integral (speed, angles) is closed-form. Attitude and velocity are therefore exact at
any instant; position is integrated on WGS-84 by Gauss-Legendre collocation, and the IMU
increments are Gauss-Legendre integrals of the exact body rate and specific force. That
"exact-increment truth" is what lets the strapdown test demand 0.01 arcsec.

The vehicle moves along its forward axis (no side slip); roll does not steer.
"""

from dataclasses import dataclass

import numpy as np

from . import earth
from .rotation import euler_to_dcm

# Gauss-Legendre nodes and weights on [0, 1]; degree-5 exact.
_GL_X, _GL_W = np.polynomial.legendre.leggauss(3)
GL_X = 0.5 * (_GL_X + 1.0)
GL_W = 0.5 * _GL_W


def _collocation_matrix(x):
    """A[i, j] = integral from 0 to x[i] of the Lagrange basis polynomial L_j."""
    n = len(x)
    vander = np.vander(x, n, increasing=True)            # V[i, m] = x_i^m
    coef = np.linalg.inv(vander)                          # L_j(s) = sum_m coef[m, j] s^m
    powers = np.arange(1, n + 1)
    integ = x[:, None] ** powers[None, :] / powers[None, :]  # int_0^x_i s^m ds
    return integ @ coef


GL_A = _collocation_matrix(GL_X)


@dataclass(frozen=True)
class Segment:
    """One maneuver: plateau values of each channel (SI units, rad) over duration, ramp."""
    kind: str
    duration: float
    ramp: float
    accel: float = 0.0          # forward acceleration [m/s^2]
    heading_rate: float = 0.0   # [rad/s], positive turns right (heading grows)
    pitch_rate: float = 0.0     # [rad/s], positive nose up
    roll_rate: float = 0.0      # [rad/s], positive right side down


@dataclass(frozen=True)
class Initial:
    lat: float      # rad
    lon: float      # rad
    alt: float      # m
    heading: float  # rad
    pitch: float    # rad
    roll: float     # rad
    speed: float    # m/s


CHANNELS = ("accel", "heading_rate", "pitch_rate", "roll_rate")


def _plateau(tau, dur, ramp):
    """Unit plateau s, its integral S and derivative ds at local time tau in [0, dur]."""
    up = tau < ramp
    down = tau > dur - ramp
    k = np.pi / ramp
    u = np.where(down, dur - tau, tau)
    s_r = 0.5 * (1.0 - np.cos(k * u))
    ds_r = 0.5 * k * np.sin(k * u)
    integ_r = 0.5 * u - 0.5 / k * np.sin(k * u)
    ramped = up | down
    s = np.where(ramped, s_r, 1.0)
    ds = np.where(up, ds_r, np.where(down, -ds_r, 0.0))
    integ = np.where(up, integ_r, np.where(down, (dur - ramp) - integ_r, 0.5 * ramp + (tau - ramp)))
    return s, integ, ds


class Profile:
    """The four channel profiles of a segment list, evaluated at arbitrary times."""

    def __init__(self, segments, initial):
        self.segments = list(segments)
        self.initial = initial
        dur = np.array([s.duration for s in self.segments])
        self.start = np.concatenate([[0.0], np.cumsum(dur)])[:-1]
        self.duration = float(np.sum(dur))
        self.dur = dur
        self.ramp = np.array([s.ramp for s in self.segments])
        self.amp = {c: np.array([getattr(s, c) for s in self.segments]) for c in CHANNELS}
        init = {"accel": initial.speed, "heading_rate": initial.heading,
                "pitch_rate": initial.pitch, "roll_rate": initial.roll}
        self.base = {}
        for c in CHANNELS:
            gain = self.amp[c] * (dur - self.ramp)     # integral of each segment
            self.base[c] = init[c] + np.concatenate([[0.0], np.cumsum(gain)])[:-1]
        self.end_values = {c: self.base[c][-1] + self.amp[c][-1] * (dur[-1] - self.ramp[-1])
                           for c in CHANNELS}

    def evaluate(self, t):
        """Channel values at t: dict c -> (value, integral, derivative)."""
        t = np.asarray(t, dtype=float)
        i = np.clip(np.searchsorted(self.start, t, side="right") - 1, 0, len(self.segments) - 1)
        tau = np.clip(t - self.start[i], 0.0, self.dur[i])
        s, integ, ds = _plateau(tau, self.dur[i], self.ramp[i])
        out = {}
        for c in CHANNELS:
            a = self.amp[c][i]
            out[c] = (a * s, self.base[c][i] + a * integ, a * ds)
        return out


def motion(profile, t):
    """Exact attitude, body rate w.r.t. n, and velocity (with its rate) at times t.

    Returns dict with C_bn (...,3,3), w_nb_b (...,3), v_n (...,3), a_n (...,3) = dv_n/dt,
    and the Euler angles heading, pitch, roll [rad].
    """
    ch = profile.evaluate(t)
    accel, speed, _ = ch["accel"]
    hdot, heading, _ = ch["heading_rate"]
    thdot, theta, _ = ch["pitch_rate"]
    gdot, gamma, _ = ch["roll_rate"]
    psi, psidot = -heading, -hdot
    c_bn = euler_to_dcm(psi, theta, gamma)
    st, ct = np.sin(theta), np.cos(theta)
    sg, cg = np.sin(gamma), np.cos(gamma)
    # w_nb^b = Ry(g)^T Rx(th)^T (0,0,psidot) + Ry(g)^T (thdot,0,0) + (0,gdot,0)
    w_nb_b = np.stack([cg * thdot - sg * ct * psidot,
                       st * psidot + gdot,
                       sg * thdot + cg * ct * psidot], axis=-1)
    sh, chh = np.sin(heading), np.cos(heading)
    u = np.stack([ct * sh, ct * chh, st], axis=-1)
    du_dth = np.stack([-st * sh, -st * chh, ct], axis=-1)
    du_dh = np.stack([ct * chh, -ct * sh, np.zeros_like(ct)], axis=-1)
    v_n = speed[..., None] * u
    a_n = accel[..., None] * u + speed[..., None] * (du_dth * thdot[..., None] + du_dh * hdot[..., None])
    return {"C_bn": c_bn, "w_nb_b": w_nb_b, "v_n": v_n, "a_n": a_n,
            "heading": heading, "pitch": theta, "roll": gamma, "speed": speed}


def _integrate(y0, g_nodes, dt):
    """Collocation integral of y' = g given at GL nodes of each interval (K, 3 nodes).

    Returns (values at the K+1 interval boundaries, values at the nodes (K, 3)).
    """
    per_interval = dt * (g_nodes @ GL_W)
    bnd = np.concatenate([[y0], y0 + np.cumsum(per_interval)])
    nodes = bnd[:-1, None] + dt * (g_nodes @ GL_A.T)
    return bnd, nodes


@dataclass
class Truth:
    """The reference trajectory at IMU interval boundaries and the ideal increments."""
    dt: float                 # IMU interval [s]
    t: np.ndarray             # (K+1,) boundary times
    lat: np.ndarray           # (K+1,) rad
    lon: np.ndarray
    alt: np.ndarray
    v_n: np.ndarray           # (K+1, 3)
    C_bn: np.ndarray          # (K+1, 3, 3)
    w_ib_b: np.ndarray        # (K+1, 3) body rate w.r.t. inertial space at the boundaries
    dtheta: np.ndarray        # (K, 3) ideal angular increments in b [rad]
    dvel: np.ndarray          # (K, 3) ideal velocity increments in b [m/s]
    w_ie_n: np.ndarray        # (K+1, 3)
    # node data kept for the lever-arm increments of INS2
    node_w_ib_b: np.ndarray   # (K, 3 nodes, 3)
    node_C_bn: np.ndarray     # (K, 3 nodes, 3, 3)
    node_lat: np.ndarray      # (K, 3 nodes)
    node_alt: np.ndarray


def _position(profile_motion_nodes, init, dt):
    """Geodetic position at boundaries and nodes from the exact velocity."""
    vn_nodes = profile_motion_nodes["v_n"]
    h_b, h_n = _integrate(init.alt, vn_nodes[..., 2], dt)
    lat_n = np.full(h_n.shape, init.lat)
    for _ in range(4):
        rm, _rn = earth.radii(lat_n)
        lat_b, lat_n_new = _integrate(init.lat, vn_nodes[..., 1] / (rm + h_n), dt)
        done = np.max(np.abs(lat_n_new - lat_n)) < 1e-16
        lat_n = lat_n_new
        if done:
            break
    _rm, rn = earth.radii(lat_n)
    lon_b, _ = _integrate(init.lon, vn_nodes[..., 0] / ((rn + h_n) * np.cos(lat_n)), dt)
    return lat_b, lon_b, h_b, lat_n, h_n


def generate(profile, imu_rate_hz):
    """Reference trajectory and ideal IMU increments for the whole profile."""
    dt = 1.0 / imu_rate_hz
    k = int(round(profile.duration * imu_rate_hz))
    t_b = np.arange(k + 1) * dt
    t_nodes = t_b[:-1, None] + dt * GL_X[None, :]
    mn = motion(profile, t_nodes)
    mb = motion(profile, t_b)
    lat_b, lon_b, h_b, lat_n, h_n = _position(mn, profile.initial, dt)

    def inertial(m, lat, h):
        w_ie = earth.omega_ie_n(lat)
        w_en = earth.omega_en_n(lat, h, m["v_n"])
        g = np.zeros_like(m["v_n"])
        g[..., 2] = -earth.gravity(lat, h)
        f_n = m["a_n"] + np.cross(2.0 * w_ie + w_en, m["v_n"]) - g
        c_nb = np.swapaxes(m["C_bn"], -1, -2)
        f_b = np.einsum("...ij,...j->...i", c_nb, f_n)
        w_ib_b = m["w_nb_b"] + np.einsum("...ij,...j->...i", c_nb, w_ie + w_en)
        return f_b, w_ib_b, w_ie

    f_b_n, w_ib_n, _ = inertial(mn, lat_n, h_n)
    _, w_ib_bnd, w_ie_bnd = inertial(mb, lat_b, h_b)
    dtheta = dt * np.einsum("kjc,j->kc", w_ib_n, GL_W)
    dvel = dt * np.einsum("kjc,j->kc", f_b_n, GL_W)
    return Truth(dt=dt, t=t_b, lat=lat_b, lon=lon_b, alt=h_b, v_n=mb["v_n"], C_bn=mb["C_bn"],
                 w_ib_b=w_ib_bnd, dtheta=dtheta, dvel=dvel, w_ie_n=w_ie_bnd,
                 node_w_ib_b=w_ib_n, node_C_bn=mn["C_bn"], node_lat=lat_n, node_alt=h_n)


def gravity_gradient_n(lat, h):
    """Gradient of gravitation in n for a spherical earth [1/s^2], shape (..., 3, 3).

    G(p + r) - G(p) ~ Gamma r; it is 0.3 ug per metre of lever arm, kept so that INS2's
    increments are those of a rigid body on the real field, not an approximation of them.
    """
    g = earth.gravity(lat, h)
    r = earth.A + h
    d = np.zeros(np.shape(lat) + (3, 3))
    d[..., 0, 0] = -g / r
    d[..., 1, 1] = -g / r
    d[..., 2, 2] = 2.0 * g / r
    return d


def lever_arm(truth, r_b):
    """INS2 at lever arm r_b (metres in b1): its position, velocity and IMU increments in b1.

    Rigid body: f2 = f1 + dw/dt x r + w x (w x r) - Gamma r, with w = w_ib. The dw/dt term
    integrates exactly to (w_k - w_{k-1}) x r.
    """
    r_b = np.asarray(r_b, dtype=float)
    w = truth.node_w_ib_b
    centripetal = np.cross(w, np.cross(w, r_b))
    c_bn = truth.node_C_bn
    r_n = np.einsum("...ij,j->...i", c_bn, r_b)
    grad = gravity_gradient_n(truth.node_lat, truth.node_alt)
    gr_b = np.einsum("...ji,...j->...i", c_bn, np.einsum("...ij,...j->...i", grad, r_n))
    dv_extra = truth.dt * np.einsum("kjc,j->kc", centripetal - gr_b, GL_W)
    dv_extra += np.cross(truth.w_ib_b[1:] - truth.w_ib_b[:-1], r_b)
    dvel2 = truth.dvel + dv_extra
    # position and velocity of the INS2 point
    r_n_b = np.einsum("...ij,j->...i", truth.C_bn, r_b)
    p1 = earth.geodetic_to_ecef(truth.lat, truth.lon, truth.alt)
    p2 = p1 + np.einsum("...ij,...j->...i", earth.c_n_e(truth.lat, truth.lon), r_n_b)
    lat2, lon2, alt2 = earth.ecef_to_geodetic(p2)
    w_eb_b = truth.w_ib_b - np.einsum("...ji,...j->...i", truth.C_bn, truth.w_ie_n)
    v2_n1 = truth.v_n + np.einsum("...ij,...j->...i", truth.C_bn, np.cross(w_eb_b, r_b))
    # express in INS2's own n frame (differs by r/R ~ 1e-7 rad: kept for exactness)
    c_e_n2 = np.swapaxes(earth.c_n_e(lat2, lon2), -1, -2)
    c_n1_n2 = c_e_n2 @ earth.c_n_e(truth.lat, truth.lon)
    v2 = np.einsum("...ij,...j->...i", c_n1_n2, v2_n1)
    c_bn2 = c_n1_n2 @ truth.C_bn
    return dvel2, lat2, lon2, alt2, v2, c_bn2
