"""Time offset and lever arm (issue 12) on simulated drives: one seed of each case, end to end
through the runner (CSV and capture paths). The bars over 10 seeds: bench/timing_bars.py."""

import json
import subprocess

import numpy as np
import pytest

from twinalign import accuracy, estimate, scenario, sim

ARCSEC_TOL = 0.3


def drive(tmp_path, name, base="paper", seed=2, **kw):
    doc = json.loads(scenario.preset_text(base))
    doc.update(kw)
    doc["name"] = name
    d = tmp_path / name
    sim.write_outputs(sim.simulate(scenario.parse(doc), seed=seed), d)
    return d, json.loads((d / "truth.json").read_text())


def final(est, truth):
    err = np.array([est[f"{a}_arcsec"][-1] for a in estimate.AXES]) - np.array(
        [truth["misalignment_arcsec"][a] for a in estimate.AXES])
    return err


@pytest.mark.parametrize("offset_s, lever", [(0.015, [1.0, 2.0, 0.6]), (-0.040, [0.0, 0.0, 0.0]),
                                             (0.300, [0.0, -1.5, 0.4])])
def test_offset_and_lever_are_estimated(tmp_path, offset_s, lever):
    d, truth = drive(tmp_path, "t", time_offset_s=offset_s, lever_arm_m=lever)
    est = accuracy.run_one(d, "dcm", "double")
    err = final(est, truth)
    print("misalignment error", err, "dt", est["time_offset_ms"][-1], "lever",
          [est[f"lever_{a}_m"][-1] for a in "xyz"])
    assert np.all(np.abs(err) <= ARCSEC_TOL)
    assert abs(est["time_offset_ms"][-1] - 1e3 * offset_s) <= 0.1          # within 0.1 ms
    for i, a in enumerate("xyz"):
        assert abs(est[f"lever_{a}_m"][-1] - lever[i]) <= 0.05              # within 5 cm
    assert est["conv_time"][-1] == 1 and est["conv_lever"][-1] == 1 and est["time_unaligned"][-1] == 0
    assert int(est["converged"][-1]) == 7


def test_unobservable_lever_is_flagged_not_confident(tmp_path):
    """Straight drive: a sideways lever arm cannot be seen; it stays at its prior, not converged,
    and the misalignment is no worse than with the lever arm held at its (true) value."""
    d, truth = drive(tmp_path, "s", base="straight", lever_arm_m=[0.7, 0.0, 0.0])
    est = accuracy.run_one(d, "dcm", "double")
    assert est["conv_lever"][-1] == 0 and est["sigma_lever_x_m"][-1] > 1.0
    on = np.abs(final(est, truth))
    off = np.abs(final(accuracy.run_one(d, "dcm", "double", ["--set", "lever_x_m=0.7", "--set",
                                                          "lever_sigma_m=0"]), truth))
    print("errors on", on, "off", off)
    assert on[2] <= 1.1 * off[2] + 0.05          # dpsi, the axis the straight drive calibrates


def test_capture_path_carries_the_columns(tmp_path):
    """The same through CAN: twinalign --log, then twinalign-can2est on its output frames."""
    d, truth = drive(tmp_path, "c", base="installed")
    cap, out, est_csv = d / "cap.log", d / "out.log", d / "can.csv"
    subprocess.run([str(accuracy.ROOT / ".venv" / "bin" / "twinalign-ins2can"), "--ins1", d / "ins1.csv",
                    "--ins2", d / "ins2.csv", "--out", cap], check=True, capture_output=True)
    subprocess.run([str(accuracy.runner("double").parent / "twinalign"), "--log", cap, "--out-log", out,
                    "-q"], check=True)
    subprocess.run([str(accuracy.ROOT / ".venv" / "bin" / "twinalign-can2est"), out, "--out", est_csv],
                   check=True, capture_output=True)
    est = estimate.read(est_csv)
    assert abs(est["time_offset_ms"][-1] - 15.0) <= 0.1
    for i, a in enumerate("xyz"):
        assert abs(est[f"lever_{a}_m"][-1] - truth["lever_arm_m"][i]) <= 0.05
    assert np.all(np.abs(final(est, truth)) <= ARCSEC_TOL + 0.01)


def test_standing_still_says_the_streams_cannot_be_aligned(tmp_path):
    """Nothing moves: no offset can be seen; after unaligned_after_s the status says so, and no
    misalignment axis reads converged."""
    d, truth = drive(tmp_path, "st", base="static", time_offset_s=0.2)
    est = accuracy.run_one(d, "dcm", "double")
    t = est["t"] - est["t"][0]
    assert est["time_unaligned"][-1] == 1 and est["conv_time"][-1] == 0
    assert int(est["converged"][-1]) == 0
    assert np.all(est["time_unaligned"][t < 100] == 0)       # not before unaligned_after_s
