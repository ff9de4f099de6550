"""The bus contract, dbc/twinalign.dbc: it loads cleanly, meets its resolution and bus-load
requirements, its checked-in generated codec is what cantools makes of it, and dbc/README.md
lists every message and signal."""

import io
import logging
import math
import subprocess
import warnings

import pytest

from twinalign import bus

ARCSEC_DEG = 1.0 / 3600.0


@pytest.fixture(scope="module")
def db():
    return bus.load()


def test_loads_without_warnings_in_cantools_and_canmatrix():
    import cantools
    import canmatrix.formats
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        cantools.database.load_file(str(bus.DBC), strict=True)
    log = io.StringIO()
    handler = logging.StreamHandler(log)
    logging.getLogger().addHandler(handler)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            dbs = canmatrix.formats.loadp(str(bus.DBC))
    finally:
        logging.getLogger().removeHandler(handler)
    assert log.getvalue() == ""
    assert len(dbs[""].frames) == 24


def test_resolution(db):
    for m in db.messages:
        assert m.length == 8
        for s in m.signals:
            if s.name in ("Heading", "Pitch", "Roll"):
                assert math.radians(s.scale) <= 1e-7, (m.name, s.name)
            elif s.name in ("Vel_E", "Vel_N", "Vel_U"):
                assert s.scale <= 1e-4
            elif s.name in ("Latitude", "Longitude"):
                assert s.scale <= 1e-7
            elif s.name in ("DTheta", "DGamma", "DPsi", "Sigma_DTheta", "Sigma_DGamma", "Sigma_DPsi"):
                assert s.scale <= 0.01 and s.unit == "arcsec"
            elif s.name in ("Time_Offset", "Sigma_Time_Offset"):
                assert s.scale <= 0.001 and s.unit == "ms"      # 1 us: the 0.1 ms bar, 100x
            elif s.name in ("Lever_X", "Lever_Y", "Lever_Z") or s.name.startswith("Sigma_Lever_"):
                assert s.scale <= 0.001 and s.unit == "m"       # 1 mm: the 5 cm bar, 50x
    # the ranges reach what an INS reports
    att = db.get_message_by_name("INS1_Attitude")
    assert att.get_signal_by_name("Heading").maximum >= 360.0
    assert db.get_message_by_name("INS1_Time").get_signal_by_name("Time_Tag").length >= 32
    timing = db.get_message_by_name("TA_Timing")                # the coarse search's +-0.5 s
    assert timing.get_signal_by_name("Time_Offset").maximum >= 500.0
    assert db.get_message_by_name("TA_Lever").get_signal_by_name("Lever_X").maximum >= 100.0


def test_ins1_and_ins2_share_one_layout(db):
    for suffix in ("Time", "Attitude", "RollVelE", "VelNU", "LatAlt", "Longitude"):
        a = db.get_message_by_name(f"INS1_{suffix}")
        b = db.get_message_by_name(f"INS2_{suffix}")
        assert b.frame_id - a.frame_id == 0x10
        assert [(s.name, s.start, s.length, s.scale, s.is_signed) for s in a.signals] == \
               [(s.name, s.start, s.length, s.scale, s.is_signed) for s in b.signals]
        ec = a.get_signal_by_name("Epoch_Counter")
        assert (ec.start, ec.length) == (0, 8)     # every frame of an epoch names it


def test_bus_load_with_worst_case_stuffing(db):
    assert bus.frame_bits(8, extended=False) == 135
    assert bus.frame_bits(8, extended=True) == 160
    std, ext = bus.bus_load(db), bus.bus_load(db, extended=True)
    print(f"bus load at 1 Mbit/s: {100 * std:.1f} % (11-bit IDs), {100 * ext:.1f} % (29-bit IDs)")
    assert std <= 0.35 and ext <= 0.35


def test_generated_codec_is_up_to_date(tmp_path):
    subprocess.run([str(bus.ROOT / "tools" / "gen-can-codec"), str(tmp_path)], check=True)
    vendors = sorted(p.stem for p in (bus.ROOT / "dbc" / "vendor").glob("*.dbc"))
    assert vendors, "no vendor profile DBC"
    names = [f"ta_{v}.{x}" for v in ["can", *vendors] for x in "hc"]
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(names)
    for name in names:
        fresh = (tmp_path / name).read_text()
        room = "bus" if name.startswith("ta_can.") else "vendor"
        ours = (bus.ROOT / "src" / "core" / room / "generated" / name).read_text()
        assert fresh == ours, f"{name}: regenerate with tools/gen-can-codec"
        assert "cantools version" not in fresh     # no timestamp line to drift


def test_readme_lists_every_message_and_signal(db):
    assert bus.signal_table(db) in (bus.ROOT / "dbc" / "README.md").read_text()
