"""Rotations in the conventions of docs/conventions.md (shared/docs/conventions.md).

C_b^n = Rz(psi) Rx(theta) Ry(gamma), psi = -heading, frames n = ENU, b = Right-Forward-Up.
C_b2^b1 = Rz(dpsi) Rx(dtheta) Ry(dgamma).
Arrays: angles (...,), matrices (..., 3, 3), vectors (..., 3), quaternions (..., 4) scalar first.
"""

import numpy as np


def rz(a):
    a = np.asarray(a, dtype=float)
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    return np.stack([np.stack([c, -s, z], -1), np.stack([s, c, z], -1), np.stack([z, z, o], -1)], -2)


def rx(a):
    a = np.asarray(a, dtype=float)
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    return np.stack([np.stack([o, z, z], -1), np.stack([z, c, -s], -1), np.stack([z, s, c], -1)], -2)


def ry(a):
    a = np.asarray(a, dtype=float)
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    return np.stack([np.stack([c, z, s], -1), np.stack([z, o, z], -1), np.stack([-s, z, c], -1)], -2)


def euler_to_dcm(psi, theta, gamma):
    """C = Rz(psi) Rx(theta) Ry(gamma) (radians; psi is yaw = -heading)."""
    return rz(psi) @ rx(theta) @ ry(gamma)


def dcm_to_euler(c):
    """Inverse of euler_to_dcm: (psi, theta, gamma) in radians, theta in [-pi/2, pi/2]."""
    theta = np.arcsin(np.clip(c[..., 2, 1], -1.0, 1.0))
    gamma = np.arctan2(-c[..., 2, 0], c[..., 2, 2])
    psi = np.arctan2(-c[..., 0, 1], c[..., 1, 1])
    return psi, theta, gamma


def attitude_to_dcm(roll_deg, pitch_deg, heading_deg):
    """INS attitude in degrees (conventions) -> C_b^n."""
    return euler_to_dcm(-np.radians(heading_deg), np.radians(pitch_deg), np.radians(roll_deg))


def dcm_to_attitude(c):
    """C_b^n -> (roll_deg, pitch_deg, heading_deg), heading in [0, 360)."""
    psi, theta, gamma = dcm_to_euler(c)
    heading = np.mod(-np.degrees(psi), 360.0)
    return np.degrees(gamma), np.degrees(theta), heading


def misalignment_to_dcm(dtheta, dgamma, dpsi):
    """C_b2^b1 from the misalignment angles (radians)."""
    return euler_to_dcm(dpsi, dtheta, dgamma)


def dcm_to_misalignment(c):
    """C_b2^b1 -> (dtheta, dgamma, dpsi) in radians."""
    psi, theta, gamma = dcm_to_euler(c)
    return theta, gamma, psi


def skew(v):
    v = np.asarray(v, dtype=float)
    z = np.zeros_like(v[..., 0])
    return np.stack([np.stack([z, -v[..., 2], v[..., 1]], -1),
                     np.stack([v[..., 2], z, -v[..., 0]], -1),
                     np.stack([-v[..., 1], v[..., 0], z], -1)], -2)


def rotvec_to_dcm(phi):
    """Exact exponential map: C = exp([phi x])."""
    phi = np.asarray(phi, dtype=float)
    a = np.linalg.norm(phi, axis=-1)[..., None, None]
    k = skew(phi)
    small = a < 1e-8
    a_safe = np.where(small, 1.0, a)
    s = np.where(small, 1.0 - a**2 / 6.0, np.sin(a_safe) / a_safe)
    c = np.where(small, 0.5 - a**2 / 24.0, (1.0 - np.cos(a_safe)) / a_safe**2)
    return np.eye(3) + s * k + c * (k @ k)


def dcm_to_rotvec(c):
    """Logarithm map of a rotation matrix (angle < pi): phi with exp([phi x]) = C."""
    c = np.asarray(c, dtype=float)
    v = 0.5 * np.stack([c[..., 2, 1] - c[..., 1, 2], c[..., 0, 2] - c[..., 2, 0],
                        c[..., 1, 0] - c[..., 0, 1]], -1)
    s = np.linalg.norm(v, axis=-1)
    cos_a = 0.5 * (np.trace(c, axis1=-2, axis2=-1) - 1.0)
    a = np.arctan2(s, cos_a)
    small = s < 1e-12
    f = np.where(small, 1.0 + a**2 / 6.0, a / np.where(small, 1.0, s))
    return v * f[..., None]


def rotvec_to_quat(phi):
    """Quaternion (scalar first) of the rotation vector phi, exact, small angles by series."""
    phi = np.asarray(phi, dtype=float)
    a2 = np.sum(phi * phi, axis=-1)
    a = np.sqrt(a2)
    small = a < 1e-6
    a_safe = np.where(small, 1.0, a)
    half_sinc = np.where(small, 0.5 - a2 / 48.0, np.sin(0.5 * a_safe) / a_safe)
    w = np.where(small, 1.0 - a2 / 8.0 + a2 * a2 / 384.0, np.cos(0.5 * a_safe))
    return np.concatenate([w[..., None], phi * half_sinc[..., None]], axis=-1)


def quat_to_dcm(q):
    q = np.asarray(q, dtype=float)
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1)], -2)


def dcm_to_quat(c):
    """Rotation matrix -> unit quaternion (scalar first, w >= 0); Shepperd's method."""
    c = np.asarray(c, dtype=float)
    tr = np.trace(c, axis1=-2, axis2=-1)
    cand = np.stack([tr, c[..., 0, 0], c[..., 1, 1], c[..., 2, 2]], -1)
    i = np.argmax(cand, axis=-1)
    q = np.empty(c.shape[:-2] + (4,))
    # four branches, each well conditioned where it is chosen
    for k in range(4):
        m = i == k
        if not np.any(m):
            continue
        cm = c[m]
        if k == 0:
            s = 2.0 * np.sqrt(1.0 + tr[m])
            qk = np.stack([0.25 * s, (cm[:, 2, 1] - cm[:, 1, 2]) / s,
                           (cm[:, 0, 2] - cm[:, 2, 0]) / s, (cm[:, 1, 0] - cm[:, 0, 1]) / s], -1)
        elif k == 1:
            s = 2.0 * np.sqrt(1.0 + cm[:, 0, 0] - cm[:, 1, 1] - cm[:, 2, 2])
            qk = np.stack([(cm[:, 2, 1] - cm[:, 1, 2]) / s, 0.25 * s,
                           (cm[:, 0, 1] + cm[:, 1, 0]) / s, (cm[:, 0, 2] + cm[:, 2, 0]) / s], -1)
        elif k == 2:
            s = 2.0 * np.sqrt(1.0 - cm[:, 0, 0] + cm[:, 1, 1] - cm[:, 2, 2])
            qk = np.stack([(cm[:, 0, 2] - cm[:, 2, 0]) / s, (cm[:, 0, 1] + cm[:, 1, 0]) / s,
                           0.25 * s, (cm[:, 1, 2] + cm[:, 2, 1]) / s], -1)
        else:
            s = 2.0 * np.sqrt(1.0 - cm[:, 0, 0] - cm[:, 1, 1] + cm[:, 2, 2])
            qk = np.stack([(cm[:, 1, 0] - cm[:, 0, 1]) / s, (cm[:, 0, 2] + cm[:, 2, 0]) / s,
                           (cm[:, 1, 2] + cm[:, 2, 1]) / s, 0.25 * s], -1)
        q[m] = qk
    q *= np.where(q[..., :1] < 0.0, -1.0, 1.0)
    return q
