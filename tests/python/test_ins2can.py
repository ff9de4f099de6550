"""twinalign-ins2can: INS CSVs to captures of the bus contract, in python-can's formats."""

import subprocess
import sys

import can
import numpy as np
import pytest

from twinalign import bus, ins_csv, ins2can, scenario, sim

from conftest import preset_doc


@pytest.fixture(scope="module")
def short(tmp_path_factory):
    d = tmp_path_factory.mktemp("ins2can")
    doc = preset_doc("paper")
    doc["segments"] = doc["segments"][:5]
    doc["segments"][-1]["duration_s"] = 5          # 10+11+29+20+5 s, through a turn
    sim.write_outputs(sim.simulate(scenario.parse(doc), seed=5), d)
    return d


def _read(path):
    return [(m.arbitration_id, bytes(m.data), m.timestamp, m.is_extended_id) for m in can.LogReader(str(path))]


def test_capture_decodes_back_to_the_csv_at_resolution(short, tmp_path):
    out = tmp_path / "cap.log"
    n = ins2can.convert(short / "ins1.csv", short / "ins2.csv", out)
    db = bus.load()
    frames = _read(out)
    assert len(frames) == n
    a = ins_csv.read(short / "ins2.csv")
    got = {}
    for fid, data, _, _ in frames:
        msg = db.get_message_by_frame_id(fid)
        if msg.name.startswith("INS2_"):
            got.setdefault(msg.name, []).append(msg.decode(data))
    att = got["INS2_Attitude"]
    assert len(att) == len(a["t"])
    heading = np.array([m["Heading"] for m in att])
    assert np.max(np.abs(((heading - a["heading_deg"]) + 180) % 360 - 180)) <= 1.25e-6 + 1e-12
    assert np.max(np.abs(np.array([m["Pitch"] for m in att]) - a["pitch_deg"])) <= 1.25e-6 + 1e-12
    ve = np.array([m["Vel_E"] for m in got["INS2_RollVelE"]])
    assert np.max(np.abs(ve - a["vel_e"])) <= 2.5e-5 + 1e-12
    tt = np.array([m["Time_Tag"] for m in got["INS2_Time"]])
    assert np.array_equal(tt, np.round(a["t"] * 1e6).astype(np.int64))
    counters = [m["Epoch_Counter"] for m in att]
    assert counters[:3] == [0, 1, 2] and counters[256] == 0
    lat = got["INS2_LatAlt"]
    assert len(lat) == (len(a["t"]) + 3) // 4                # 50 Hz by default
    assert abs(lat[0]["Latitude"] - a["lat_deg"][0]) <= 5e-8 + 1e-12


def test_asc_and_blf_hold_the_same_traffic(short, tmp_path):
    ref = _read_capture(short, tmp_path / "c.log")
    for suffix in (".asc", ".blf"):
        other = _read_capture(short, tmp_path / f"c{suffix}")
        assert [(f, d) for f, d, _, _ in other] == [(f, d) for f, d, _, _ in ref], suffix
        assert max(abs(x[2] - y[2]) for x, y in zip(other, ref)) < 2e-6, suffix


def _read_capture(short, path):
    ins2can.convert(short / "ins1.csv", short / "ins2.csv", path)
    return _read(path)


def test_bases_and_extended_ids(short, tmp_path):
    out = tmp_path / "ext.log"
    r = subprocess.run([sys.executable, "-m", "twinalign.ins2can", "--ins1", short / "ins1.csv", "--ins2",
                        short / "ins2.csv", "--out", out, "--extended", "--ins1-base", "0x18FF0000",
                        "--ins2-base", "0x18FF0100"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    frames = _read(out)
    assert all(e for _, _, _, e in frames)
    assert {f for f, _, _, _ in frames} == {0x18FF0000 + i for i in range(6)} | {0x18FF0100 + i for i in range(6)}
    r = subprocess.run([sys.executable, "-m", "twinalign.ins2can", "--ins1", short / "ins1.csv", "--ins2",
                        short / "ins2.csv", "--out", out, "--ins1-base", "0x7FE"], capture_output=True, text=True)
    assert r.returncode == 2 and "base IDs" in r.stderr


def test_out_of_range_values_name_the_row(short, tmp_path):
    lines = (short / "ins2.csv").read_text().splitlines()
    parts = lines[10].split(",")
    parts[4] = "500.0"                                   # vel_e beyond the contract's 419 m/s
    lines[10] = ",".join(parts)
    bad = tmp_path / "bad.csv"
    bad.write_text("\n".join(lines) + "\n")
    r = subprocess.run([sys.executable, "-m", "twinalign.ins2can", "--ins1", short / "ins1.csv", "--ins2", bad,
                        "--out", tmp_path / "x.log"], capture_output=True, text=True)
    assert r.returncode == 1 and f"{bad}:11:" in r.stderr and "Traceback" not in r.stderr
