"""twinalignd without a CAN bus: its command line, its configuration and its state file.

On a machine without CAN the daemon starts, says the interface is not up and keeps retrying;
everything it decides before the bus (options, config, the state file) is tested here. The
runs on a bus are tests/python/test_vcan.py.
"""

import signal
import subprocess
import time

import pytest

from twinalign import accuracy

ROOT = accuracy.ROOT
DAEMON = ROOT / "build" / "twinalignd"
RUNNER = ROOT / "build" / "twinalign"


def start(*args):
    return subprocess.Popen([str(DAEMON), *map(str, args)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def run_briefly(*args, wait=0.5):
    p = start(*args)
    time.sleep(wait)
    t0 = time.monotonic()
    p.send_signal(signal.SIGTERM)
    out, err = p.communicate(timeout=10)
    return p.returncode, err, time.monotonic() - t0


@pytest.fixture(scope="module")
def state(tmp_path_factory):
    """A state saved by the offline runner after 20 s of the paper drive's capture."""
    d = tmp_path_factory.mktemp("daemon")
    cap = d / "cap.log"
    from twinalign import ins2can, scenario, sim
    doc = scenario.load("paper")
    sim.write_outputs(sim.simulate(doc, seed=4), d)
    lines = [l for l in (d / "ins1.csv").read_text().splitlines()[:4001]]
    (d / "a.csv").write_text("\n".join(lines) + "\n")
    lines = [l for l in (d / "ins2.csv").read_text().splitlines()[:4001]]
    (d / "b.csv").write_text("\n".join(lines) + "\n")
    ins2can.convert(d / "a.csv", d / "b.csv", cap)
    subprocess.run([str(RUNNER), "--log", str(cap), "-q", "--state-out", str(d / "good.state")],
                   check=True)
    return d


def test_help_and_usage_errors():
    r = subprocess.run([str(DAEMON), "--help"], capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.startswith("Usage: twinalignd [options] -i <CAN interface>")
    assert "--realtime" in r.stdout and "--print-config" in r.stdout and "Examples:" in r.stdout
    for args, msg in ((["--bogus", "1"], "unknown option '--bogus'"),
                      (["-i", "vcan0", "--gyro_bias_dph", "x"], "gyro_bias_dph: expected a number"),
                      (["-i", "vcan0", "--bus.ins2_base", "0x101"], "bus.ins2_base"),
                      (["-i", "vcan0", "--save-every-s", "0"], "save_every_s"),
                      ([], "no CAN interface")):
        r = subprocess.run([str(DAEMON), *args], capture_output=True, text=True)
        assert r.returncode == 2 and msg in r.stderr, (args, r.stderr)


def test_every_config_key_is_a_flag_and_a_file_key(tmp_path):
    r = subprocess.run([str(DAEMON), "--print-config"], capture_output=True, text=True)
    keys = [l.split(" = ")[0] for l in r.stdout.splitlines() if " = " in l]
    assert {"iface", "state_file", "bus.out_rate_hz", "ins2.gyro_bias_dph", "model"} <= set(keys)
    conf = tmp_path / "d.conf"
    conf.write_text("iface = vcan7\nbus.out_rate_hz = 20\nins2.accel_bias_ug = 80\n")
    r = subprocess.run([str(DAEMON), "--config", str(conf), "--bus.out_rate_hz", "25",
                        "--print-config"], capture_output=True, text=True)
    assert r.returncode == 0
    assert "iface = vcan7" in r.stdout and "bus.out_rate_hz = 25" in r.stdout
    assert "ins2.accel_bias_ug = 80" in r.stdout
    conf.write_text("iface = vcan0\nbus.stream_timeout_ms = fast\n")
    r = subprocess.run([str(DAEMON), "--config", str(conf)], capture_output=True, text=True)
    assert r.returncode == 2 and f"{conf}:2: bus.stream_timeout_ms" in r.stderr
    # the example config of the repository is valid
    r = subprocess.run([str(DAEMON), "--config", str(ROOT / "dist" / "twinalignd.conf"),
                        "--print-config"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def test_state_file_resumed_and_bad_ones_ignored(state, tmp_path):
    good = state / "good.state"
    rc, err, stop = run_briefly("-i", "vcan0", "--state-file", good)
    assert rc == 0 and "resumed from" in err, err
    print(f"\nSIGTERM to exit without a bus: {1000 * stop:.0f} ms")
    assert stop < 0.1
    blob = good.read_bytes()
    cases = {"truncated": blob[: len(blob) // 2], "corrupt": blob[:100] + bytes([blob[100] ^ 1]) + blob[101:],
             "not a twinalign state": b"hello" * 1000, "not a state of this build": b"XXXX" + blob[4:]}
    for why, data in cases.items():
        f = tmp_path / "bad.state"
        f.write_bytes(data)
        rc, err, _ = run_briefly("-i", "vcan0", "--state-file", f)
        assert rc == 0 and "ignored" in err and why in err, (why, err)
        assert f.read_bytes() == data           # never trusted, and not overwritten by nothing
    rc, err, _ = run_briefly("-i", "vcan0", "--state-file", good, "--ins2.gyro_bias_dph", "0.5")
    assert "other filter settings" in err
    rc, err, _ = run_briefly("-i", "vcan0", "--state-file", good, "--reset")
    assert "--reset" in err and "resumed" not in err
    rc, err, _ = run_briefly("-i", "vcan0", "--state-file", tmp_path / "none.state")
    assert "no saved state" in err
    rc, err, _ = run_briefly("-i", "vcan0", "--state-file", "/proc/none/x.state")
    assert "not writable" in err


def test_no_can_is_reported_and_the_daemon_keeps_trying():
    rc, err, _ = run_briefly("-i", "vcan0", "--state-file", "", wait=0.3)
    assert rc == 0
    assert "not up yet; retrying" in err or "listening" in err
    assert "stopped:" in err


def test_realtime_says_plainly_when_not_permitted():
    # as root it is permitted; as nobody it is not: either way one plain line each
    rc, err, _ = run_briefly("-i", "vcan0", "--state-file", "", "--realtime")
    assert rc == 0
    assert ("SCHED_FIFO priority 50" in err) and ("memory locked" in err or "mlockall not permitted" in err)
