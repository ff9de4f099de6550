import json
import math

import numpy as np
import pytest

from twinalign import earth, scenario, sim
from twinalign.rotation import dcm_to_rotvec

ARCSEC = math.pi / (180.0 * 3600.0)


def preset_doc(name):
    return json.loads(scenario.preset_text(name))


@pytest.fixture(scope="session")
def paper_ideal():
    """The paper scenario with error-free IMUs (shared: it takes a few seconds)."""
    return sim.simulate(scenario.load("paper"), seed=1, ideal=True)


def attitude_error(run):
    """Platform angles phi (E, N, U) [rad] with C_b^n' = (I - [phi x]) C_b^n."""
    return -dcm_to_rotvec(run.out.C_bn @ np.swapaxes(run.true_C_bn, -1, -2))


def position_error_m(run):
    """(E, N, U) position error [m] of the mechanization against its truth."""
    rm, rn = earth.radii(run.true_lat)
    north = (run.out.lat - run.true_lat) * (rm + run.true_alt)
    east = (run.out.lon - run.true_lon) * (rn + run.true_alt) * np.cos(run.true_lat)
    return np.column_stack([east, north, run.out.alt - run.true_alt])
