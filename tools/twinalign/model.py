"""The C core's error model (F) and measurement matrix (H), through libtwinalign_model.so.

The observability analysis must use exactly the matrices the filter uses; rather than a
second implementation, this loads them from the core: the library named by the environment
variable TWINALIGN_MODEL_LIB, else the one tools/setup builds into build/, else an installed
one (`cmake --install` puts it in <prefix>/lib; found beside this Python or by the loader).
"""

import ctypes
import ctypes.util
import os
import sys
from functools import lru_cache
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
STATES = ("dV_E", "dV_N", "phi_E", "phi_N", "phi_U", "dlon", "dlat", "eps_x", "eps_y", "eps_z",
          "nab_x", "nab_y", "nab_z", "mu_theta", "mu_gamma", "mu_psi", "dt", "r_x", "r_y", "r_z")
MU = (13, 14, 15)
DT = 16
LEVER = (17, 18, 19)
MODELS = {"dcm": 0, "paper": 1}


LIB_NAME = "libtwinalign_model.so"


def library_path():
    """Where the model library is: $TWINALIGN_MODEL_LIB, build/, or an installed copy."""
    env = os.environ.get("TWINALIGN_MODEL_LIB")
    if env:
        if not Path(env).is_file():
            raise FileNotFoundError(f"TWINALIGN_MODEL_LIB={env}: no such file")
        return str(env)
    places = [ROOT / "build" / LIB_NAME, Path(sys.prefix) / "lib" / LIB_NAME,
              Path("/usr/local/lib") / LIB_NAME, Path("/usr/lib") / LIB_NAME]
    for p in places:
        if p.is_file():
            return str(p)
    found = ctypes.util.find_library("twinalign_model")
    if found:
        return found
    raise FileNotFoundError(f"{LIB_NAME} not found (TWINALIGN_MODEL_LIB, {places[0]}, an installed "
                            "copy): build first (tools/setup) or cmake --install")


@lru_cache(maxsize=1)
def _lib():
    lib = ctypes.CDLL(library_path())
    dp = np.ctypeslib.ndpointer(dtype=np.float64, flags="C_CONTIGUOUS")
    lib.ta_export_F.argtypes = [ctypes.c_double, ctypes.c_double, dp, dp, dp, dp]
    lib.ta_export_H.argtypes = [ctypes.c_int, dp, dp, dp, dp, dp, dp]
    lib.ta_export_H.restype = ctypes.c_int
    lib.ta_export_prior.argtypes = [dp, dp]
    if lib.ta_export_nx() != len(STATES):
        raise RuntimeError("the core's state vector does not match model.STATES")
    return lib


def _c(a):
    return np.ascontiguousarray(a, dtype=np.float64)


def F(lat, alt, vel, f_n, c_b1n):
    """Continuous-time error dynamics (n x n, n = len(STATES)) at INS1's state (SI, rad)."""
    out = np.zeros((len(STATES), len(STATES)))
    _lib().ta_export_F(float(lat), float(alt), _c(vel), _c(f_n), _c(np.reshape(c_b1n, 9)), out)
    return out


def H(model, c_b1n, c_b2n, c_hat, w=(0.0, 0.0, 0.0), a=(0.0, 0.0, 0.0)):
    """Measurement matrix (5 x n): dV_E, dV_N, attitude residual x3, with INS1's body rate w
    (w_nb^n, rad/s) and velocity rate a (m/s^2) for the time-offset and lever-arm columns.
    None where singular."""
    out = np.zeros((5, len(STATES)))
    rc = _lib().ta_export_H(MODELS[model], _c(np.reshape(c_b1n, 9)), _c(np.reshape(c_b2n, 9)),
                            _c(np.reshape(c_hat, 9)), _c(w), _c(a), out)
    return None if rc != 0 else out


def prior():
    """(prior variances of the states, measurement variances) of the default configuration."""
    p0, r = np.zeros(len(STATES)), np.zeros(5)
    _lib().ta_export_prior(p0, r)
    return p0, r
