"""Vendor INS profiles end to end (issue 13): INS CSVs -> a vendor capture (twinalign-ins2can
--profile1 P --profile2 P: SBG and Xsens units each on its own power-up clock, one of them
wrapping mid-drive, tied to GPS time by UTC frames; OxTS at 100 Hz on GPS time; 1 ms transmit
delay and jitter) -> `twinalign --log` with bus.insN_profile, and the rounding of the vendor's
frames weighed honestly (quantisation.c). The full figures over ten seeds:
`.venv/bin/twinalign-accuracy --seeds 10 --profile P`."""

import subprocess

import can
import cantools
import numpy as np
import pytest

from twinalign import accuracy, estimate, ins2can, scenario, sim, vendor
from twinalign.bus import ROOT

from conftest import preset_doc

RUNNER = ROOT / "build" / "twinalign-double"
SBG = ["--set", "bus.ins1_profile=sbg", "--set", "bus.ins2_profile=sbg",
       "--set", "bus.ins2_id_offset=0x200"]


@pytest.fixture(scope="module")
def drive(tmp_path_factory):
    """The paper drive, seed 3, and its SBG capture."""
    d = tmp_path_factory.mktemp("vendor")
    sim.write_outputs(sim.simulate(scenario.parse(preset_doc("paper")), seed=3), d)
    ins2can.convert(d / "ins1.csv", d / "ins2.csv", d / "sbg.log", profiles=("sbg", "sbg"),
                    id_offsets=(0, 0x200), seed=3)
    return d


def _run(args, out):
    r = subprocess.run([str(RUNNER), *args, "--out", str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r.stdout, estimate.read(out)


def test_the_sbg_dbc_is_what_the_capture_holds(drive):
    db = vendor.load("sbg")
    names = set()
    for m in can.LogReader(str(drive / "sbg.log")):
        msg = db.get_message_by_frame_id(m.arbitration_id & ~0x200)
        assert len(m.data) == msg.length
        names.add(msg.name)
        if len(names) == 8:
            break
    assert {"EKF_INFO", "EKF_QUAT", "EKF_VEL_NED", "UTC_0", "STATUS_03"} <= names


def test_sbg_on_both_inss_within_3_arcsec_and_honest(drive, tmp_path):
    """Bar: <= 3 arcsec per axis at 600 s and |error| <= 3 sigma; the rounding taken as white
    noise instead (the LSBs set to 0) is what the quantisation model prevents: confident and
    wrong."""
    out, est = _run(["--log", str(drive / "sbg.log"), *SBG], tmp_path / "est.csv")
    assert "0 without clock or status" in out and "0 incomplete" in out
    truth = estimate.truth_angles(drive / "truth.json")
    t, e, s = estimate.errors(est, truth)
    err, sig = e[-1], s[-1]
    print(f"SBG/SBG at 600 s: error {err} arcsec, sigma {sig}")
    assert np.all(np.abs(err) <= 3.0), err
    assert np.all(np.abs(err) <= 3 * sig), (err, sig)
    assert abs(est["time_offset_ms"][-1]) < 0.1          # both on GPS time through UTC_0
    naive = ["--set", "ins1.att_lsb_arcsec=1e-6", "--set", "ins2.att_lsb_arcsec=1e-6",
             "--set", "ins1.vel_lsb_mps=1e-9", "--set", "ins2.vel_lsb_mps=1e-9"]
    _, est_w = _run(["--log", str(drive / "sbg.log"), *SBG, *naive], tmp_path / "white.csv")
    _, ew, sw = estimate.errors(est_w, truth)
    print(f"rounding taken as white: error {ew[-1]}, sigma {sw[-1]}")
    assert np.max(np.abs(ew[-1]) / sw[-1]) > np.max(np.abs(err) / sig)


def test_mixed_twinalign_ins1_and_sbg_ins2(drive, tmp_path):
    cap = tmp_path / "mixed.log"
    ins2can.convert(drive / "ins1.csv", drive / "ins2.csv", cap, profiles=("twinalign", "sbg"),
                    id_offsets=(0, 0x400), seed=3)
    out, est = _run(["--log", str(cap), "--set", "bus.ins2_profile=sbg",
                     "--set", "bus.ins2_id_offset=0x400"], tmp_path / "est.csv")
    assert "120001 INS1, 120001 INS2" in out, out
    truth = estimate.truth_angles(drive / "truth.json")
    _, e, s = estimate.errors(est, truth)
    print(f"twinalign/SBG at 600 s: error {e[-1]}, sigma {s[-1]}")
    assert np.all(np.abs(e[-1]) <= 3.0) and np.all(np.abs(e[-1]) <= 3 * s[-1])


def test_malformed_vendor_frames_counted_never_fused(drive, tmp_path):
    """Wrong DLC, a value out of range and a solution status without navigation, spliced into
    the first 30 s of the capture: each counted, the estimate unchanged in quality."""
    db = vendor.load("sbg")
    src = list(can.LogReader(str(drive / "sbg.log")))
    bad, k = [], 0
    status = db.get_message_by_name("STATUS_03")
    for m in src:
        bad.append(m)
        if m.timestamp > 30.0 or m.arbitration_id != 0x331:
            continue
        k += 1
        if k % 50 == 0:        # the quaternion cut to 6 bytes
            bad.append(can.Message(timestamp=m.timestamp, arbitration_id=0x331, data=m.data[:6],
                                   is_extended_id=False))
        elif k % 50 == 10:     # a zero quaternion: out of range
            bad.append(can.Message(timestamp=m.timestamp, arbitration_id=0x331, data=bytes(8),
                                   is_extended_id=False))
    # INS2 drops to AHRS mode (2) for 2 s: its epochs invalid, not fused
    t_ahrs = 40.0
    extra = [can.Message(timestamp=t_ahrs + 0.04 * i, arbitration_id=0x302,
                         data=status.encode({"SOLUTION_STATUS": 0x72, "HEAVE_STATUS": 0}),
                         is_extended_id=False) for i in range(50)]
    frames = sorted(bad + extra, key=lambda m: m.timestamp)
    cap = tmp_path / "bad.log"
    with can.Logger(str(cap)) as log:
        for m in frames:
            log.on_message_received(m)
    out, est = _run(["--log", str(cap), *SBG], tmp_path / "est.csv")
    print(out)
    line = out.splitlines()[0]
    n_dlc = sum(1 for i in range(1, k + 1) if i % 50 == 0)
    n_range = sum(1 for i in range(1, k + 1) if i % 50 == 10)
    assert f"{n_dlc} wrong layout" in line and f"{n_range} out of range" in line, line
    assert " 0 invalid" not in out.splitlines()[1]
    truth = estimate.truth_angles(drive / "truth.json")
    _, e, s = estimate.errors(est, truth)
    assert np.all(np.abs(e[-1]) <= 3.0) and np.all(np.abs(e[-1]) <= 3 * s[-1])


@pytest.mark.parametrize("profile", ["xsens", "oxts"])
def test_xsens_and_oxts_end_to_end(drive, tmp_path, profile):
    """Xsens (big-endian, quaternion at 1/32767, velocity at 1/64 m/s, UtcTime ties): the same
    bar as SBG. OxTS (Euler angles at 0.01 deg, 100 Hz, GPS DateTime): never overconfident,
    and dgamma, which a level drive cannot show through rounded Euler angles, not converged."""
    off2 = accuracy.VENDOR_ID_OFFSET2[profile]
    cap = tmp_path / f"{profile}.log"
    ins2can.convert(drive / "ins1.csv", drive / "ins2.csv", cap, profiles=(profile, profile),
                    id_offsets=(0, off2), seed=3)
    extra = ["--set", "rate_hz=100"] if profile == "oxts" else []
    out, est = _run(["--log", str(cap), "--set", f"bus.ins1_profile={profile}",
                     "--set", f"bus.ins2_profile={profile}", "--set", f"bus.ins2_id_offset={off2:#x}",
                     *extra], tmp_path / "est.csv")
    assert "0 without clock or status" in out and "0 incomplete" in out, out
    truth = estimate.truth_angles(drive / "truth.json")
    _, e, s = estimate.errors(est, truth)
    print(f"{profile} at 600 s: error {e[-1]}, sigma {s[-1]}, flags {int(est['converged'][-1])}")
    assert np.all(np.abs(e[-1]) <= 3 * s[-1]), (e[-1], s[-1])
    if profile == "xsens":
        assert np.all(np.abs(e[-1]) <= 3.0)
    else:
        assert not int(est["converged"][-1]) & 2       # dgamma: sigma above the threshold
