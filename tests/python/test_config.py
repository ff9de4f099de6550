"""Configuration text (src/host/config_file.c on the core's key table): keys in any order, the
whole configuration checked once, and whatever --print-config prints is read back."""

import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
RUNNER = ROOT / "build" / "twinalign"
DAEMON = ROOT / "build" / "twinalignd"
FINDINGS = ROOT / "tests" / "data" / "findings"   # copies of shared/fuzz-findings


def run(*args, prog=RUNNER):
    return subprocess.run([str(prog), *map(str, args)], capture_output=True, text=True)


def keys_of(text):
    out = {}
    for line in text.splitlines():
        line = line.split("#")[0].strip()
        if " = " in line:
            k, v = line.split(" = ", 1)
            out[k] = v
    return out


NON_DEFAULT = ("model = paper\nfuse_every = 2\nrate_hz = 5\nmax_gap_s = 0.5\n"
               "ins2.gyro_bias_dph = 0.05\naccel_bias_ug = 80\nbus.ins1_base = 0x110\n"
               "bus.ins2_base = 0x100\nbus.extended = 1\nbus.out_base = 0x18FF0300\n"
               "bus.out_rate_hz = 3\nbus.status_rate_hz = 0\nbus.pair_max_span_ms = 150\n")


@pytest.mark.parametrize("prog", [RUNNER, DAEMON])
def test_print_config_reads_back_identically(tmp_path, prog):
    conf = tmp_path / "a.conf"
    conf.write_text(NON_DEFAULT)
    first = run("--config", conf, "--print-config", prog=prog)
    assert first.returncode == 0, first.stderr
    printed = tmp_path / "printed.conf"
    printed.write_text(first.stdout)
    second = run("--config", printed, "--print-config", prog=prog)
    assert second.returncode == 0, second.stderr
    assert second.stdout == first.stdout
    k = keys_of(first.stdout)
    assert k["model"] == "paper" and k["rate_hz"] == "5" and k["ins1.gyro_bias_dph"] == "0.01"
    assert k["ins2.gyro_bias_dph"] == "0.05" and k["ins1.accel_bias_ug"] == "80"
    assert k["bus.ins1_base"] == "0x110" and k["bus.out_rate_hz"] == "3"
    assert k["bus.status_rate_hz"] == "0" and k["bus.pair_max_span_ms"] == "150"


@pytest.mark.parametrize("text", [
    "bus.ins1_base = 0x110\nbus.ins2_base = 0x100\n",     # each line alone overlaps the default
    "bus.ins2_base = 0x100\nbus.ins1_base = 0x110\n",
    "rate_hz = 5\nmax_gap_s = 0.5\n",                     # rate alone is refused with 0.1 s gaps
    "max_gap_s = 0.5\nrate_hz = 5\n",
])
def test_keys_in_any_order(tmp_path, text):
    conf = tmp_path / "o.conf"
    conf.write_text(text)
    r = run("--config", conf, "--print-config")
    assert r.returncode == 0, r.stderr
    for line in text.splitlines():
        k, v = line.split(" = ")
        assert keys_of(r.stdout)[k] == v


@pytest.mark.parametrize("prog", [RUNNER, DAEMON])
@pytest.mark.parametrize("text", [
    "tx.slave_grade = consumer\ntx.accel_bias_mg = 20\n",   # a key on its own wins, either order
    "tx.accel_bias_mg = 20\ntx.slave_grade = consumer\n",
])
def test_slave_grade_sets_the_slave_keys_but_those_set(tmp_path, text, prog):
    conf = tmp_path / "g.conf"
    conf.write_text(text)
    r = run("--config", conf, "--print-config", prog=prog)
    assert r.returncode == 0, r.stderr
    k = keys_of(r.stdout)
    assert k["tx.gyro_bias_dph"] == "7200" and k["tx.accel_bias_mg"] == "20"
    assert k["tx.gyro_arw_dpsh"] == "0.5" and k["tx.accel_vrw_ugpshz"] == "300"
    assert k["tx.slave_grade"] == "consumer"
    printed = tmp_path / "printed.conf"       # and what it prints reads back the same
    printed.write_text(r.stdout)
    again = run("--config", printed, "--print-config", prog=prog)
    assert again.returncode == 0 and again.stdout == r.stdout
    def grade(g):      # the runner's --set KEY=VALUE, the daemon's --KEY VALUE
        return ("--set", f"tx.slave_grade={g}") if prog == RUNNER else ("--tx.slave_grade", g)
    for g, gyro in (("navigation", "0.01"), ("tactical", "10"), ("industrial", "1000")):
        r = run(*grade(g), "--print-config", prog=prog)
        assert keys_of(r.stdout)["tx.gyro_bias_dph"] == gyro
    r = run(*grade("phone"), "--print-config", prog=prog)
    assert r.returncode == 2 and "expected one of consumer, industrial, tactical, navigation" in r.stderr


@pytest.mark.parametrize("prog", [RUNNER, DAEMON])
def test_slave_axes_set_the_nominal_mounting(tmp_path, prog):
    """tx.axes names where the slave's x, y, z point (three of r l f b u d): the nominal
    mounting's angles and tx.orientation = nominal, printed as those keys and read back."""
    def axes(v):
        return ("--set", f"tx.axes={v}") if prog == RUNNER else ("--tx.axes", v)
    for v, want in (("flu", ("0", "0", "90")), ("frd", ("0", "-180", "-90")),
                    ("rfu", ("0", "0", "0")), ("rbd", ("0", "-180", "-180")),
                    ("urf", ("0", "-90", "-90"))):
        r = run(*axes(v), "--print-config", prog=prog)
        assert r.returncode == 0, r.stderr
        k = keys_of(r.stdout)
        got = (k["tx.mount_theta_deg"], k["tx.mount_gamma_deg"], k["tx.mount_psi_deg"])
        assert got == want and k["tx.orientation"] == "nominal", (v, got)
        printed = tmp_path / f"{v}.conf"
        printed.write_text(r.stdout)
        again = run("--config", printed, "--print-config", prog=prog)
        assert again.returncode == 0 and again.stdout == r.stdout
    assert keys_of(run("--print-config", prog=prog).stdout)["tx.orientation"] == "search"
    for v in ("lfu", "ffu", "rf", "rfux", "xyz"):
        r = run(*axes(v), "--print-config", prog=prog)
        assert r.returncode == 2 and "tx.axes: expected" in r.stderr, (v, r.stderr)


def test_the_whole_is_checked_and_the_rule_named(tmp_path):
    conf = tmp_path / "bad.conf"
    conf.write_text("rate_hz = 5\n")
    r = run("--config", conf, "--print-config")
    assert r.returncode == 2 and "max_gap_s, rate_hz" in r.stderr, r.stderr
    r = run("--set", "bus.ins2_base=0x103", "--print-config")
    assert r.returncode == 2 and "bus.ins1_base, bus.ins2_base" in r.stderr
    r = run("--bus.ins2_base", "0x103", "--print-config", prog=DAEMON)
    assert r.returncode == 2 and "bus.ins1_base, bus.ins2_base" in r.stderr
    r = run("--set", "bus.out_base=0x7FC", "--print-config")
    assert r.returncode == 2 and "bus.out_base, bus.extended" in r.stderr
    # a per-key range names the key, its range and unit
    r = run("--set", "vel_noise_mps=1e-160", "--print-config")
    assert r.returncode == 2 and "vel_noise_mps: value 1e-160 out of range [1e-06, 10] m/s" in r.stderr
    r = run("--set", "bus.epoch_timeout_ms=0", "--print-config")
    assert r.returncode == 2 and "bus.epoch_timeout_ms: value 0 out of range" in r.stderr
    r = run("--set", "ins1.rate_hz=5", "--print-config")
    assert r.returncode == 2 and "ins1.rate_hz: unknown key" in r.stderr
    r = run("--rate", "1e-13", "--print-config")
    assert r.returncode == 2 and "--rate" in r.stderr


def test_long_lines_and_line_numbers(tmp_path):
    conf = tmp_path / "long.conf"
    conf.write_text("# " + "x" * 600 + " rate_hz = 50\n" + "# " + "y" * 1000 + "\n" + "rate_hz = 100\n")
    r = run("--config", conf, "--print-config")
    assert r.returncode == 0 and keys_of(r.stdout)["rate_hz"] == "100", r.stderr
    conf.write_text("model = paper\n# " + "z" * 1100 + "\n")
    r = run("--config", conf, "--print-config")
    assert r.returncode == 1 and f"{conf}:2: line longer than 1024 characters" in r.stderr
    conf.write_text("# " + "w" * 900 + "\nmodel = paper\nrate_hz = fast\n")
    r = run("--config", conf, "--print-config")
    assert r.returncode == 1 and f"{conf}:3: rate_hz: expected a number" in r.stderr


@pytest.mark.parametrize("name", ["config/ids_moved.conf", "config/rate_printed.conf",
                                  "config/printed.conf", "cli/long_comment_applied.conf"])
def test_shared_config_findings(name):
    r = run("--config", FINDINGS / name, "--print-config")
    assert r.returncode == 0, r.stderr
    k = keys_of(r.stdout)
    if name.endswith("long_comment_applied.conf"):
        assert k["rate_hz"] != "50"
    if name.endswith("rate_printed.conf"):
        assert k["rate_hz"] == "5" and k["max_gap_s"] == "0.5"
