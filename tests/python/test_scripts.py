"""Every script in scripts/ and every console script of the package answers --help with its usage and
exit 0, and a bad argument with exit 2 naming the valid ones, without building or installing anything:
cargo, cc, rustup, apt-get and sudo are replaced on PATH by stubs that record any call and fail."""

import concurrent.futures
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


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Every (name, argument) run once, four at a time, on a PATH whose builders only record that they
    were called (one record file per run): {(name, argument): (CompletedProcess, calls or None)}."""
    tmp = tmp_path_factory.mktemp("stubs")
    bin_dir = tmp / "bin"
    bin_dir.mkdir()
    for name in BUILDERS:
        (bin_dir / name).write_text('#!/bin/sh\necho "$(basename "$0") $*" >> "$SRSPM_STUB_CALLS"\nexit 1\n')
        (bin_dir / name).chmod(0o755)

    def one(key):
        calls = tmp / f"{key[0]}{key[1]}.calls"
        env = {**os.environ, "PATH": f"{bin_dir}{os.pathsep}{os.environ['PATH']}", "SRSPM_STUB_CALLS": str(calls)}
        r = subprocess.run([*command(key[0]), *ARGUMENTS[key[1]]], capture_output=True, text=True, timeout=120,
                           env=env, cwd=REPO)
        return key, (r, calls.read_text() if calls.exists() else None)

    keys = [(name, argument) for name in SCRIPTS + CONSOLE for argument in ARGUMENTS]
    with concurrent.futures.ThreadPoolExecutor(4) as pool:
        return dict(pool.map(one, keys))


# --fats first, then a positional, for the sweep's required SPEC
ARGUMENTS = {"help": ["--help"], "bad": ["--fats", "x.toml"]}


def command(name):
    return [str(REPO / "scripts" / name)] if name in SCRIPTS else [str(pathlib.Path(sys.executable).parent / name)]


def test_every_script_is_covered():
    assert {"bench", "build-fmu", "reproduce", "setup-toolchain", "setup-venv", "sweep", "sweep-bench", "test",
            "test-harness", "test-harness-me", "test-harness3", "test-hostile"} <= set(SCRIPTS)


@pytest.mark.parametrize("name", SCRIPTS + CONSOLE)
def test_help_prints_the_usage_and_builds_nothing(name, runs):
    r, calls = runs[name, "help"]
    assert r.returncode == 0, r.stderr
    assert "usage" in r.stdout.lower() or f"scripts/{name}" in r.stdout, r.stdout
    assert len(r.stdout.splitlines()) >= 3, r.stdout
    assert calls is None, f"{name} --help called {calls}"


@pytest.mark.parametrize("name", SCRIPTS + CONSOLE)
def test_a_bad_argument_exits_2_naming_the_valid_ones(name, runs):
    r, calls = runs[name, "bad"]
    assert r.returncode == 2, (r.stdout, r.stderr)
    assert "--fats" in r.stderr and ("--help" in r.stderr or "-h" in r.stderr), r.stderr
    assert calls is None, f"{name} --fats called {calls}"
