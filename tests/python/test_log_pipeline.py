"""The CAN path offline: simulate -> twinalign-ins2can -> twinalign --log, against the CSV path;
captures in other formats; twinalign-can2est of the output capture; twinalign-replay.

`twinalign --log` runs every frame through the core's bus layer (the code the daemon and an ECU
run), so these compare the whole CAN pipeline with the CSV one on the paper drive.
"""

import subprocess
import sys
import threading
import time

import can
import numpy as np
import pytest

from twinalign import accuracy, can2est, estimate, ins2can, replay, scenario, sim

from conftest import preset_doc

RUNNER = accuracy.ROOT / "build" / "twinalign"
ANGLES = ("dtheta_arcsec", "dgamma_arcsec", "dpsi_arcsec")


def run(*args, check=True):
    r = subprocess.run([str(RUNNER), *map(str, args)], capture_output=True, text=True)
    if check:
        assert r.returncode == 0, r.stderr
    return r


@pytest.fixture(scope="module")
def paper(tmp_path_factory):
    """The paper drive (seed 2), its capture, and both runner results."""
    d = tmp_path_factory.mktemp("logpipe")
    sim.write_outputs(sim.simulate(scenario.load("paper"), seed=2), d)
    ins2can.convert(d / "ins1.csv", d / "ins2.csv", d / "cap.log")
    run("--ins1", d / "ins1.csv", "--ins2", d / "ins2.csv", "--out", d / "est_csv.csv", "-q")
    run("--log", d / "cap.log", "--out", d / "est_log.csv", "--out-log", d / "out.log", "-q")
    return d


def final(path):
    est = estimate.read(path)
    return np.array([est[c][-1] for c in ANGLES]), est["t"][-1]


def test_log_path_equals_csv_path(paper):
    a, ta = final(paper / "est_csv.csv")
    b, tb = final(paper / "est_log.csv")
    print(f"\nfinal estimate, CSV path {a}, CAN path {b}: differences {b - a} arcsec")
    assert ta == tb == 600.0
    assert np.all(np.abs(a - b) <= 0.01)
    # and along the way, once converged: rows at the same epochs agree as well
    run("--ins1", paper / "ins1.csv", "--ins2", paper / "ins2.csv", "--rate", "0", "--out",
        paper / "c0.csv", "-q")
    run("--log", paper / "cap.log", "--rate", "0", "--out", paper / "l0.csv", "-q")
    c0, l0 = estimate.read(paper / "c0.csv"), estimate.read(paper / "l0.csv")
    assert np.array_equal(c0["t"], l0["t"])
    late = c0["t"] >= 300.0
    worst = max(np.max(np.abs(c0[c][late] - l0[c][late])) for c in ANGLES)
    print(f"worst difference per epoch from 300 s on: {worst:.4f} arcsec")
    assert worst <= 0.01


def test_log_path_meets_the_accuracy_bar(paper):
    est = estimate.read(paper / "est_log.csv")
    t, err, _ = estimate.errors(est, estimate.truth_angles(paper / "truth.json"))
    assert np.all(np.abs(err[t >= 300.0]) < 1.0)


@pytest.mark.parametrize("fmt", ["asc", "blf"])
def test_other_formats_of_the_same_traffic_give_the_same_result(paper, fmt):
    """python-can writes the capture as .asc / .blf and reads it back into candump format."""
    other = paper / f"cap.{fmt}"
    back = paper / f"cap_from_{fmt}.log"
    for src, dst in ((paper / "cap.log", other), (other, back)):
        subprocess.run([sys.executable, "-m", "can.logconvert", str(src), str(dst)], check=True,
                       capture_output=True)
    run("--log", back, "--out", paper / f"est_{fmt}.csv", "-q")
    assert (paper / f"est_{fmt}.csv").read_text() == (paper / "est_log.csv").read_text()


def test_can2est_of_the_output_capture_equals_the_estimate_csv(paper):
    res = can2est.read(paper / "out.log")
    est = estimate.read(paper / "est_log.csv")
    assert sum(res.lost.values()) == 0
    assert len(res.rows) == len(est["t"])
    t = np.array([r["t"] for r in res.rows])
    assert np.max(np.abs(t - est["t"])) <= 0.0005                  # 1 ms resolution
    for c in ANGLES + ("sigma_dtheta_arcsec", "sigma_dgamma_arcsec", "sigma_dpsi_arcsec"):
        v = np.array([r[c] for r in res.rows])
        sat = est[c] >= 655.35 if c.startswith("sigma") else np.zeros(len(v), bool)
        # 0.01 arcsec LSB (half of it) plus the CSV's 4 decimals; sigmas saturate at 655.35
        assert np.max(np.abs(v[~sat] - est[c][~sat])) <= 0.005 + 5e-5, c
        assert np.all(v[sat] == 655.35)
    conv = np.array([r["converged"] for r in res.rows])
    assert np.array_equal(conv, est["converged"].astype(int))
    # the CLI writes the same rows
    r = subprocess.run([str(accuracy.ROOT / ".venv" / "bin" / "twinalign-can2est"),
                        str(paper / "out.log"), "--out", str(paper / "can2est.csv")],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "0 frames lost" in r.stderr
    assert len((paper / "can2est.csv").read_text().splitlines()) == len(est["t"]) + 1
    # status at 1 Hz: both INSs alive, healthy, dcm model; when the capture ends (the runner
    # moves the clock on by one output period) both streams are reported lost at once
    assert len(res.status) >= 600
    during, end = res.status[-2][1], res.status[-1][1]
    assert (during["INS1_Alive"], during["INS2_Alive"], during["Healthy"], during["Model"]) == \
        (1, 1, 1, 0)
    assert (end["INS1_Alive"], end["INS2_Alive"], end["Healthy"]) == (0, 0, 1)


def test_extended_ids_and_other_bases(paper, tmp_path):
    cap = tmp_path / "cap29.log"
    r = subprocess.run([str(accuracy.ROOT / ".venv" / "bin" / "twinalign-ins2can"),
                        "--ins1", str(paper / "ins1.csv"), "--ins2", str(paper / "ins2.csv"),
                        "--out", str(cap), "--extended", "--ins1-base", "0x18FF0100",
                        "--ins2-base", "0x18FF0200"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    # 11-bit defaults see nothing of it, and say so
    r = run("--log", cap, "-q", check=False)
    assert r.returncode == 1 and "no complete epoch" in r.stderr
    run("--log", cap, "--out", tmp_path / "est29.csv", "-q", "--set", "bus.extended=1",
        "--set", "bus.ins1_base=0x18FF0100", "--set", "bus.ins2_base=0x18FF0200",
        "--set", "bus.out_base=0x18FF0300", "--out-log", tmp_path / "out29.log")
    assert (tmp_path / "est29.csv").read_text() == (paper / "est_log.csv").read_text()
    res = can2est.read(tmp_path / "out29.log", out_base=0x18FF0300, extended=True)
    assert len(res.rows) == len(estimate.read(paper / "est_log.csv")["t"])


def test_malformed_lines_fail_with_their_line_or_are_skipped(paper, tmp_path):
    lines = (paper / "cap.log").read_text().splitlines(keepends=True)[:20000]
    lines[100] = "(12.5) can0 1X0#00\n"
    bad = tmp_path / "bad.log"
    bad.write_text("".join(lines))
    r = run("--log", bad, "-q", check=False)
    assert r.returncode == 1
    assert f"{bad}:101: column 14:" in r.stderr and "--lenient" in r.stderr
    r = run("--log", bad, "--lenient", check=False)
    assert r.returncode == 0, r.stderr
    assert "(1 malformed lines skipped)" in r.stdout
    assert "1 incomplete" in r.stdout              # the epoch that lost its frame


def test_candump_dialects(tmp_path):
    """Lines as candump -l, python-can and FD/RTR/error frames write them."""
    cap = tmp_path / "d.log"
    cap.write_text("(1.000000) can0 123#DEADBEEF\n"
                   "(1.000100) vcan0 1F334455#1122334455667788_B\n"
                   "(1.000200) can0 123##1112233\n"
                   "(1.000300) can0 123#R\n"
                   "(1.000400) can0 20000080#0000000000000000\n"
                   "(1.000500) can0 100#00.11.22.33.44.55.66 R\n"
                   "(1.000600) can0 101##00011223344556677\n"
                   "\n")
    r = run("--log", cap, check=False)
    assert r.returncode == 1 and "no paired epoch" in r.stderr
    assert "frames: 7 (0 malformed lines skipped), 5 foreign, 2 wrong layout" in r.stdout


def test_usage_errors():
    r = run("--log", "x.log", "--ins1", "a.csv", check=False)
    assert r.returncode == 2 and "--log reads both INSs" in r.stderr
    r = run("--ins1", "a", "--ins2", "b", "--out", "c", "--lenient", check=False)
    assert r.returncode == 2
    r = run("--log", "x.log", "--set", "bus.ins2_base=0x101", check=False)
    assert r.returncode == 2 and "bus.ins2_base" in r.stderr
    r = run("--print-config")
    assert "bus.stream_timeout_ms = 50" in r.stdout and "bus.out_rate_hz = 10" in r.stdout
    r = run("--log", "/nonexistent.log", check=False)
    assert r.returncode == 1 and "cannot open" in r.stderr


def test_replay_paces_a_capture_onto_a_python_can_bus(paper, tmp_path):
    """twinalign-replay's core on python-can's virtual interface: every frame, in order, at the
    capture's timing scaled by --speed."""
    lines = (paper / "cap.log").read_text().splitlines(keepends=True)[:1800]   # 1 s of traffic
    cap = tmp_path / "one_second.log"
    cap.write_text("".join(lines))
    sent_msgs = list(can.LogReader(str(cap)))
    rx = can.Bus(interface="virtual", channel="replay-test", receive_own_messages=False)
    tx = can.Bus(interface="virtual", channel="replay-test")
    got = []
    stop = threading.Event()

    def receive():
        while not stop.is_set():
            m = rx.recv(0.1)
            if m is not None:
                got.append(m)

    th = threading.Thread(target=receive)
    th.start()
    t0 = time.monotonic()
    n = replay.replay(cap, tx, speed=4.0, loops=2)
    elapsed = time.monotonic() - t0
    time.sleep(0.2)
    stop.set()
    th.join()
    tx.shutdown()
    rx.shutdown()
    assert n == 2 * len(sent_msgs) == len(got)
    assert [(m.arbitration_id, bytes(m.data)) for m in got] == \
        [(m.arbitration_id, bytes(m.data)) for m in sent_msgs] * 2
    span = sent_msgs[-1].timestamp - sent_msgs[0].timestamp
    print(f"\nreplayed 2 x {span:.3f} s at speed 4 in {elapsed:.3f} s")
    assert 2 * span / 4 * 0.9 <= elapsed <= 2 * span / 4 + 0.5


def test_replay_cli_errors(tmp_path):
    exe = str(accuracy.ROOT / ".venv" / "bin" / "twinalign-replay")
    r = subprocess.run([exe, str(tmp_path / "none.log"), "-i", "virtual"], capture_output=True, text=True)
    assert r.returncode == 1 and "no such file" in r.stderr
    r = subprocess.run([exe, "x.log", "--speed", "0"], capture_output=True, text=True)
    assert r.returncode == 2
    r = subprocess.run([exe, "--help"], capture_output=True, text=True)
    assert r.returncode == 0 and "MessageSync" in r.stdout
