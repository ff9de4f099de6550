"""Fault injection (twinalign-faults) on the paper drive's capture, through the bus layer the
daemon runs (twinalign --log): for each fault the status bits and counters that must say so,
the estimate finite and held, accuracy back within 0.5 arcsec of the clean run at 600 s, and a
state file the daemon resumes. Prints the fault table (pytest -s)."""

import subprocess

import can
import numpy as np
import pytest

from twinalign import can2est, faults, ins2can, scenario, sim
from test_daemon_cli import run_briefly
from test_hardening import assert_never_confident_nan, rows

from twinalign import accuracy

ROOT = accuracy.ROOT
RUNNER = ROOT / "build" / "twinalign"


def summary_counts(text):
    import re
    keys = ("incomplete", "invalid", "late", "duplicates", "out of range", "paired", "unpaired",
            "gaps", "updates gated")
    out = {}
    for k in keys:
        m = re.search(r"(\d+) " + k, text)
        out[k] = int(m.group(1)) if m else 0
    return out


@pytest.fixture(scope="module")
def drive(tmp_path_factory):
    d = tmp_path_factory.mktemp("faults")
    sim.write_outputs(sim.simulate(scenario.load("paper"), seed=7), d)
    ins2can.convert(d / "ins1.csv", d / "ins2.csv", d / "clean.log")
    r = subprocess.run([str(RUNNER), "--log", str(d / "clean.log"), "--out", str(d / "clean.csv"),
                        "-q"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return d, list(can.LogReader(str(d / "clean.log"))), rows(d / "clean.csv")[-1]


TABLE = []


@pytest.mark.parametrize("fault", faults.FAULTS)
def test_fault(drive, tmp_path, fault):
    d, msgs, clean = drive
    bad = faults.inject(msgs, fault, seed=3)
    cap = tmp_path / "f.log"
    with can.Logger(str(cap)) as w:
        for m in bad:
            w.on_message_received(m)
    out, log, state = tmp_path / "e.csv", tmp_path / "o.log", tmp_path / "s.state"
    r = subprocess.run([str(RUNNER), "--log", str(cap), "--out", str(out), "--out-log", str(log),
                        "--state-out", str(state)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    a = rows(out)
    assert_never_confident_nan(a)
    final = a[-1]
    diff = final[1:4] - clean[1:4]
    c = summary_counts(r.stdout)
    st = can2est.read(log).status
    bits = {k: any(v[k] for _, v in st) for k in ("Tx_Lost", "Unpaired", "Bus_Fault")}
    ins2_lost = any(v["INS2_Alive"] == 0 and 300 < t < 306 for t, v in st)
    TABLE.append((fault, len(bad), diff, final[4:7], c, bits, ins2_lost))
    print(f"\n{fault:9s} {len(bad):8d} frames: final - clean {np.round(diff, 3)} arcsec, sigma "
          f"{np.round(final[4:7], 3)}; incomplete {c['incomplete']}, duplicates {c['duplicates']}, "
          f"out of range {c['out of range']}, late {c['late']}, unpaired {c['unpaired']}, gaps "
          f"{c['gaps']}, gated {c['updates gated']}; Unpaired bit {int(bits['Unpaired'])}, "
          f"INS2 lost {int(ins2_lost)}")
    assert np.all(np.abs(diff) <= 0.5), diff
    # what must say so
    expect = {
        "loss": c["incomplete"] > 1000,
        "reorder": c["paired"] >= 0.99 * 120000,
        "duplicate": c["duplicates"] > 10000,
        "bitflip": c["out of range"] + c["late"] + c["incomplete"] + c["updates gated"] > 0,
        "nan": c["out of range"] > 1000,
        "outage": ins2_lost and c["gaps"] >= 1,
        "jump1": bits["Unpaired"] and final[0] < 301,     # held from the jump on, and said
        "jump2": bits["Unpaired"] and final[0] < 301,
    }[fault]
    assert expect, (fault, c, bits)
    # the state of the run is one the daemon resumes
    rc, err, _ = run_briefly("-i", "vcan0", "--state-file", state)
    assert rc == 0 and "resumed from" in err, err
