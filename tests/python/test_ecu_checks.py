"""The ECU library checker (ecu/check_lib.py) rejects what it must: heap, stdio, stray symbols,
a stack above the limit. Run here with the host's binutils on host-compiled objects (the ECU
builds run it with arm-none-eabi's on every build)."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CHECK = ROOT / "ecu" / "check_lib.py"
HEADER_TEXT = "void ta_entry(void);\n"


def _lib(tmp_path, body):
    src = tmp_path / "lib.c"
    src.write_text(body)
    obj = tmp_path / "lib.o"
    subprocess.run(["gcc", "-std=c99", "-O1", "-fstack-usage", "-fcallgraph-info=su", "-c", str(src),
                    "-o", str(obj)], check=True, cwd=tmp_path)
    lib = tmp_path / "libx.a"
    subprocess.run(["ar", "rcs", str(lib), str(obj)], check=True)
    probe = tmp_path / "probe.c"
    probe.write_text("char ta_probe_filter[1234];\n")
    subprocess.run(["gcc", "-c", str(probe), "-o", str(tmp_path / "probe.o")], check=True)
    (tmp_path / "h.h").write_text(HEADER_TEXT)
    return subprocess.run([sys.executable, str(CHECK), "--nm", "nm", "--size", "size", "--lib", str(lib),
                           "--objdir", str(tmp_path), "--probe", str(tmp_path / "probe.o"),
                           "--header", str(tmp_path / "h.h"), "--stack-limit", "2048"],
                          capture_output=True, text=True)


def test_clean_library_passes(tmp_path):
    r = _lib(tmp_path, "#include <math.h>\n#include <string.h>\nvoid ta_entry(void);\nstatic double v[8];\n"
                       "void ta_entry(void) { memset(v, 0, sizeof v); v[1] = sqrt(v[0] + 2.0); }\n")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "ta_entry" in r.stdout and "ta_filter 1234" in r.stdout


@pytest.mark.parametrize("body, what", [
    ("#include <stdlib.h>\nvoid ta_entry(void);\nvoid *p;\nvoid ta_entry(void) { p = malloc(4); }\n", "malloc"),
    ("#include <stdio.h>\nvoid ta_entry(void);\nvoid ta_entry(void) { printf(\"x\"); }\n", "not allowed"),
    ("void ta_entry(void);\nvoid g(volatile char *);\nvoid ta_entry(void) { volatile char b[4096]; g(b); }\n",
     "above 2048"),
    ("void ta_entry(void);\nint f(int n);\nint f(int n) { return n ? f(n - 1) + 1 : 0; }\n"
     "void ta_entry(void) { (void)f(3); }\n", "recursion"),
])
def test_violations_fail(tmp_path, body, what):
    r = _lib(tmp_path, body)
    assert r.returncode != 0, r.stdout
    assert what in r.stdout, r.stdout


def test_indirect_call_unnamed_fails(tmp_path):
    r = _lib(tmp_path, "void ta_entry(void);\nvoid (*volatile hook)(void);\n"
                       "void ta_entry(void) { hook(); }\n")
    assert r.returncode != 0, r.stdout
    assert "indirect calls whose targets" in r.stdout, r.stdout


def test_plugged_part_counts_in_the_stack(tmp_path):
    """An indirect call of the bus layer reaches its plugged-in parts: their stack counts."""
    (tmp_path / "bus").mkdir()
    files = {
        "bus/bus.c": "void ta_entry(void);\nextern void (*volatile plug)(void);\n"
                     "void ta_entry(void) { plug(); }\n",
        "bus/transfer_feed.c": "void g(volatile char *);\nvoid (*volatile plug)(void);\n"
                               "static void imu(void) { volatile char b[4096]; g(b); }\n"
                               "void (*volatile plug)(void) = imu;\n",
    }
    objs = []
    for name, body in files.items():
        src = tmp_path / name
        src.write_text(body)
        obj = src.with_suffix(".o")
        subprocess.run(["gcc", "-std=c99", "-O1", "-fstack-usage", "-fcallgraph-info=su", "-c",
                        str(src), "-o", str(obj)], check=True, cwd=src.parent)
        objs.append(str(obj))
    lib = tmp_path / "libx.a"
    subprocess.run(["ar", "rcs", str(lib), *objs], check=True)
    (tmp_path / "probe.c").write_text("char ta_probe_filter[1];\n")
    subprocess.run(["gcc", "-c", str(tmp_path / "probe.c"), "-o", str(tmp_path / "probe.o")], check=True)
    (tmp_path / "h.h").write_text(HEADER_TEXT)
    r = subprocess.run([sys.executable, str(CHECK), "--nm", "nm", "--size", "size", "--lib", str(lib),
                        "--objdir", str(tmp_path), "--probe", str(tmp_path / "probe.o"),
                        "--header", str(tmp_path / "h.h"), "--stack-limit", "2048"],
                       capture_output=True, text=True)
    assert r.returncode != 0 and "above 2048" in r.stdout, r.stdout
