"""cmake --install gives a usable package: find_package(twinalign) and pkg-config, from outside."""

import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def sh(*cmd, **kw):
    return subprocess.run([str(c) for c in cmd], check=True, capture_output=True, text=True, **kw)


@pytest.fixture(scope="module")
def prefix(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("install")
    build, prefix = tmp / "build", tmp / "prefix"
    sh("cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release", "-DTA_BUILD_TESTS=OFF",
       f"-DCMAKE_INSTALL_PREFIX={prefix}")
    sh("cmake", "--build", build, "-j", str(os.cpu_count() or 2))
    sh("cmake", "--install", build)
    return prefix


def test_installed_files(prefix):
    for rel in ("include/twinalign/twinalign.h", "include/twinalign/bus.h",
                "include/twinalign/keys.h", "include/twinalign/pair.h",
                "lib/libtwinalign.a", "lib/cmake/twinalign/twinalignConfig.cmake",
                "lib/pkgconfig/twinalign.pc", "lib/libtwinalign_model.so", "bin/twinalign",
                "bin/twinalignd"):
        assert (prefix / rel).is_file(), rel


def test_outside_project_with_find_package(prefix, tmp_path):
    build = tmp_path / "consumer"
    sh("cmake", "-S", ROOT / "tests" / "install", "-B", build, f"-DCMAKE_PREFIX_PATH={prefix}")
    sh("cmake", "--build", build)
    r = sh(build / "consumer")
    assert r.stdout.split()[:2] == ["ok", "8"]


@pytest.mark.skipif(shutil.which("pkg-config") is None, reason="no pkg-config")
def test_outside_build_with_pkg_config(prefix, tmp_path):
    env = dict(os.environ, PKG_CONFIG_PATH=str(prefix / "lib" / "pkgconfig"))
    flags = sh("pkg-config", "--cflags", "--libs", "twinalign", env=env).stdout.split()
    exe = tmp_path / "consumer"
    sh("cc", "-std=c99", "-Wall", "-Werror", ROOT / "tests" / "install" / "consumer.c", "-o", exe,
       *flags)
    assert sh(exe).stdout.startswith("ok 8 ")


def test_python_finds_an_installed_model_library(prefix):
    code = "from twinalign import model; print(model.library_path()); print(model.F(0.7, 50, [1, 2, 0], [0, 0, 9.8], [[1, 0, 0], [0, 1, 0], [0, 0, 1]]).shape)"
    env = dict(os.environ, TWINALIGN_MODEL_LIB=str(prefix / "lib" / "libtwinalign_model.so"))
    r = sh(ROOT / ".venv" / "bin" / "python", "-c", code, env=env)
    assert str(prefix) in r.stdout
