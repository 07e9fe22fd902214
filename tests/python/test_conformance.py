"""The FMU passes two independent FMI 2.0 checkers: fmpy's validator and fmu-manipulation-toolbox."""

import pathlib
import subprocess
import sys

import pytest
from fmpy.validation import validate_fmu

from srspm.reference import mass_data


def test_fmpy_validate_reports_no_problems(fmu_path):
    problems = validate_fmu(fmu_path)
    assert problems == []


def test_the_checked_fmus_are_multi_platform(fmu_path):
    """The validators here and in test_coupling.py see the portable FMUs (scripts/build-fmu)."""
    import fmpy
    from conftest import CONTROLLER_FMU, PLANT_FMU, existing

    for path in (fmu_path, existing(PLANT_FMU), existing(CONTROLLER_FMU)):
        assert sorted(fmpy.supported_platforms(str(path))) == ["linux64", "win64"], path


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


REFERENCE_DEFAULTS = {
    "geometry.r_b": 1.0,
    "geometry.r_t": 0.5803,
    "geometry.gamma_b": 0.2985,
    "geometry.gamma_t": 0.6573,
    "gravity": 9.81,
    "trajectory.start.x": 0.3520,
    "trajectory.start.y": 0.7040,
    "trajectory.start.z": 1.7040,
    "trajectory.start.c1": 0.2056,
    "trajectory.start.c2": 0.3408,
    "trajectory.start.c3": 0.5760,
    "trajectory.end.c1": 0.3028,
    "trajectory.end.c2": 0.4704,
    "trajectory.end.c3": 0.7380,
    "trajectory.duration": 1.0,
    "control.kp": 2000.0,
    "control.kv": 2 * 2000.0**0.5,
    "control.mode": 1,
    "model.formulation": 1,
    "control.force_limit": 0.0,
}


def test_parameter_defaults_are_the_reference_data(variables):
    """The FMU as it comes is the platform of docs/model.md ("Geometry", "Cases") on the verified half-way
    path, actuated, kv = 2√kp."""
    for name, value in REFERENCE_DEFAULTS.items():
        assert float(variables[name].start) == value, name


@pytest.mark.parametrize("name", list(mass_data()))
def test_mass_defaults_are_the_stand_ins_derived_from_their_dimensions(variables, name):
    """Each stand-in body's mass, centre of mass and inertia as derived in srspm.reference from
    its dimensions and density (docs/model.md, "Mass data"); the table rounds to 5-6 digits."""
    assert float(variables[name].start) == pytest.approx(mass_data()[name], rel=1e-4), name


def test_default_experiment_is_one_second_at_one_millisecond(model_description):
    e = model_description.defaultExperiment
    assert (float(e.startTime), float(e.stopTime), float(e.stepSize)) == (0.0, 1.0, 0.001)
