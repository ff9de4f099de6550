"""twinalignd's systemd sandbox (dist/twinalignd.service): its exposure score held at 2.5 or
below, and what it forbids refused for real. systemd is not the init here, so the unit's
system-call, address-family, memory and capability rules are applied by
tests/sandbox/unit-sandbox (the same rules, read from the unit) to tests/sandbox/probe.py;
the daemon itself runs inside them on vcan in test_vcan.py (r9)."""

import json
import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
UNIT = ROOT / "dist" / "twinalignd.service"
LAUNCH = ROOT / "tests" / "sandbox" / "unit-sandbox"
PROBE = ROOT / "tests" / "sandbox" / "probe.py"
PY = "/usr/bin/python3"    # Debian's python3-seccomp is for the system interpreter
NOBODY = 65534

# what the sandbox refuses that an unprivileged process may otherwise do, and how
REFUSED = {"socket_inet": "EAFNOSUPPORT", "socket_inet6": "EAFNOSUPPORT",
           "socket_unix": "EAFNOSUPPORT", "socket_netlink": "EAFNOSUPPORT",
           "mmap_wx": "EPERM", "mprotect_exec": "EPERM", "unshare_user": "EPERM",
           "setuid_self": "EPERM", "sched_setaffinity": "EPERM", "personality_bsd": "EPERM"}


def score(unit):
    r = subprocess.run(["systemd-analyze", "security", "--offline=yes", "--threshold=25",
                        "--no-pager", str(unit)], capture_output=True, text=True)
    m = re.search(r"Overall exposure level for \S+: ([0-9.]+)", r.stdout)
    assert m, r.stdout[-2000:] + r.stderr[-2000:]
    return r.returncode, float(m.group(1))


def test_unit_exposure_at_most_2_5(tmp_path):
    """`systemd-analyze security --offline=yes --threshold=25` exits 0 on the unit, and not on
    the unit without its sandbox: the gate can fail."""
    assert shutil.which("systemd-analyze"), "no systemd-analyze: tools/setup installs systemd"
    rc, level = score(UNIT)
    print(f"\nsystemd-analyze security --offline=yes: {UNIT.name} {level}")
    assert rc == 0 and level <= 2.5
    loose = tmp_path / "loose.service"
    keep = ("Type", "ExecStart", "DynamicUser", "StateDirectory", "NoNewPrivileges",
            "ProtectSystem", "ProtectHome", "PrivateTmp")
    text = [l for l in UNIT.read_text().splitlines()
            if not re.match(r"[A-Z]\w*=", l) or l.split("=")[0] in keep]
    loose.write_text("\n".join(text) + "\n")
    rc, level = score(loose)
    print(f"without the sandbox: {level}")
    assert rc != 0 and level > 2.5


def probe(tmp_path, sandboxed, unit=UNIT):
    # pytest's directories are root's (0700): the probe's own, in /tmp, for the file-mode probe
    d = Path(tempfile.mkdtemp(prefix="ta-probe-"))
    shutil.chown(d, NOBODY, NOBODY)
    try:
        return run_probe(d, sandboxed, unit)
    finally:
        shutil.rmtree(d, ignore_errors=True)


def run_probe(d, sandboxed, unit):
    if sandboxed:
        cmd = [str(LAUNCH), "--unit", str(unit), "--user", str(NOBODY), "--", PY, str(PROBE), str(d)]
    else:
        cmd = ["setpriv", f"--reuid={NOBODY}", f"--regid={NOBODY}", "--clear-groups",
               "--inh-caps=-all", PY, str(PROBE), str(d)]
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


@pytest.fixture(scope="module")
def seccomp_ready():
    if os.geteuid() != 0:     # CI runs as root; elsewhere the probe cannot become uid 65534
        pytest.skip("the probe runs as uid 65534: needs root")
    r = subprocess.run([PY, "-c", "import seccomp"], capture_output=True)
    assert r.returncode == 0, "no python3-seccomp: tools/setup installs it"


def test_sandbox_refuses_what_the_unit_forbids(tmp_path, seccomp_ready):
    """The same probe as the same unprivileged user, outside and inside the unit's rules: each
    call allowed outside is refused inside, as systemd refuses it."""
    out, inside = probe(tmp_path, False), probe(tmp_path, True)
    print("\n" + " ".join(f"{k}: {out[k]} -> {inside[k]}" for k in sorted(REFUSED)))
    for k, why in REFUSED.items():
        assert out[k] == "ok", (k, out[k])
        assert inside[k] == why, (k, inside[k])
    assert inside["uid"] == NOBODY and inside["seccomp"] == "2"
    assert int(inside["cap_bounding"], 16) == 0 and int(inside["cap_effective"], 16) == 0
    assert inside["no_new_privs"] == "1"
    assert out["file_mode"] == "0o644" and inside["file_mode"] == "0o600"   # UMask=0077


def test_launcher_reads_the_unit(tmp_path, seccomp_ready):
    """unit-sandbox applies what the unit says (not a list of its own): AF_INET added to the
    unit's families is then allowed, and the launcher names what only systemd can apply."""
    unit = tmp_path / "inet.service"
    unit.write_text(UNIT.read_text().replace("RestrictAddressFamilies=AF_CAN",
                                             "RestrictAddressFamilies=AF_CAN AF_INET"))
    got = probe(tmp_path, True, unit)
    assert got["socket_inet"] == "ok" and got["socket_unix"] == "EAFNOSUPPORT"
    r = subprocess.run([str(LAUNCH), "--print"], capture_output=True, text=True, check=True)
    assert "allow list of" in r.stdout and "socket() of AF_CAN only" in r.stdout
    assert "not applied (systemd's own):" in r.stdout and "ProtectSystem" in r.stdout
    # --kill (the vcan run starts the daemon so): a call off the allow-list kills (SIGSYS)
    r = subprocess.run([str(LAUNCH), "--kill", "--user", str(NOBODY), "--", PY, "-c",
                        "import os; os.sched_setaffinity(0, os.sched_getaffinity(0))"],
                       capture_output=True, text=True)
    assert r.returncode == -31, (r.returncode, r.stderr)
    r = subprocess.run([str(LAUNCH), "--kill", "--user", str(NOBODY), "--", PY, "-c",
                        "import socket; socket.socket(socket.AF_INET, socket.SOCK_DGRAM)"],
                       capture_output=True, text=True)
    assert r.returncode == 1 and "Address family not supported" in r.stderr  # a family: refused
    r = subprocess.run([str(LAUNCH), "--bogus"], capture_output=True, text=True)
    assert r.returncode == 2 and "unknown option" in r.stderr


def test_daemon_opens_can_sockets_only():
    """The unit allows AF_CAN alone: every socket() of the daemon's sources is a CAN one (an
    interface's index and flags are asked through it, not through if_nametoindex)."""
    calls = []
    for p in sorted((ROOT / "src").rglob("*.c")):
        for n, line in enumerate(p.read_text().splitlines(), 1):
            if re.search(r"\bsocket\s*\(", line):
                calls.append((p.name, n, line.strip()))
            assert "if_nametoindex(" not in line, (p, n)
    assert calls and all("PF_CAN" in c[2] for c in calls), calls
