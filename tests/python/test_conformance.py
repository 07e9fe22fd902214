"""The FMU passes two independent FMI 2.0 checkers: fmpy's validator and fmu-manipulation-toolbox."""

import pathlib
import subprocess
import sys

from fmpy.validation import validate_fmu


def test_fmpy_validate_reports_no_problems(fmu_path):
    problems = validate_fmu(fmu_path)
    assert problems == []


def test_fmutool_check_passes(fmu_path, tmp_path):
    fmutool = pathlib.Path(sys.executable).with_name("fmutool")
    run = subprocess.run(
        [str(fmutool), "-input", fmu_path, "-check"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    output = run.stdout + run.stderr
    assert run.returncode == 0, output
    bad = [line for line in output.splitlines() if line.split("|")[0].strip() in ("ERROR", "WARNING", "CRITICAL")]
    assert bad == [], output
    assert "compliant with FMI-2.0" in output, output
    assert "No semantic error" in output, output
