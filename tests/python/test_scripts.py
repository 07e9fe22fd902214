"""Every script in scripts/ and every console script of the package answers --help with its usage and
exit 0, and a bad argument with exit 2 naming the valid ones, without building or installing anything:
cargo, cc, rustup, apt-get and sudo are replaced on PATH by stubs that record any call and fail."""

import os
import pathlib
import subprocess
import sys

import pytest
from conftest import REPO

SCRIPTS = sorted(p.name for p in (REPO / "scripts").iterdir() if p.is_file() and os.access(p, os.X_OK)
                 and p.name != "zig-cc")  # the linker cargo calls: its arguments are the linker's
CONSOLE = ["srspm-reproduce", "srspm-sweep", "srspm-sweep-bench", "srspm-peer"]
BUILDERS = ["cargo", "cc", "gcc", "rustup", "apt-get", "sudo"]


@pytest.fixture
def stubs(tmp_path):
    """A PATH whose builders only record that they were called."""
    bin_dir, calls = tmp_path / "bin", tmp_path / "calls"
    bin_dir.mkdir()
    for name in BUILDERS:
        (bin_dir / name).write_text(f'#!/bin/sh\necho "{name} $*" >> "{calls}"\nexit 1\n')
        (bin_dir / name).chmod(0o755)
    env = {**os.environ, "PATH": f"{bin_dir}{os.pathsep}{os.environ['PATH']}"}
    return env, calls


def command(name):
    return [str(REPO / "scripts" / name)] if name in SCRIPTS else [str(pathlib.Path(sys.executable).parent / name)]


def test_every_script_is_covered():
    assert {"bench", "build-fmu", "reproduce", "setup-toolchain", "setup-venv", "sweep", "sweep-bench", "test",
            "test-harness", "test-harness-me", "test-harness3", "test-hostile"} <= set(SCRIPTS)


@pytest.mark.parametrize("name", SCRIPTS + CONSOLE)
@pytest.mark.parametrize("flag", ["--help", "-h"])
def test_help_prints_the_usage_and_builds_nothing(name, flag, stubs):
    env, calls = stubs
    r = subprocess.run([*command(name), flag], capture_output=True, text=True, timeout=60, env=env, cwd=REPO)
    assert r.returncode == 0, r.stderr
    assert "usage" in r.stdout.lower() or f"scripts/{name}" in r.stdout, r.stdout
    assert len(r.stdout.splitlines()) >= 3, r.stdout
    assert not calls.exists(), f"{name} {flag} called {calls.read_text()}"


@pytest.mark.parametrize("name", SCRIPTS + CONSOLE)
def test_a_bad_argument_exits_2_naming_the_valid_ones(name, stubs):
    env, calls = stubs
    r = subprocess.run([*command(name), "--fats", "x.toml"], capture_output=True, text=True, timeout=60, env=env, cwd=REPO)
    assert r.returncode == 2, (r.stdout, r.stderr)
    assert "--fats" in r.stderr and ("--help" in r.stderr or "-h" in r.stderr), r.stderr
    assert not calls.exists(), f"{name} --fats called {calls.read_text()}"
