"""Shared fixtures for the FMU tests. The numpy model and the FMU wrapper they use are the package's
srspm.reference and srspm.fmu (python/srspm/), which srspm.reproduce uses too.

The FMU is looked for in ``target/fmu/`` of the repository (where ``scripts/build-fmu`` puts
it); set ``SRSPM_FMU_DIR`` to test one elsewhere.

* ``fmu_path``      the FMU file
* ``simulate``      ``simulate({"control.mode": 2}, stop_time=2.0)``: fmpy's simulate_fmu with
                    a 1 ms communication step, returning a structured array of every output
* ``slave``         ``slave({"platform.mass": 30.0})``: an initialized ``Slave`` to step by hand
                    (``new_slave()``: one not yet initialized), its log captured
* ``geometry``      the platform's geometry, leg Jacobian and joint coordinates, computed in numpy
                    (independently of the FMU; docs/model.md, "Geometry")
* ``modes``         control.mode values by meaning (docs/model.md, "Control modes")

The plant and the controller FMUs, and the SSP wiring them (same directory):

* ``plant_fmu``, ``controller_fmu``   a ``Packaged`` FMU (path, model description, variables,
                    unzipped directory), e.g. ``plant_fmu.vr("pose.x")``
* ``ssp_path``      StewartPlatformLoop.ssp
* ``component``     ``component(plant_fmu, {"platform.mass": 30.0})``: an initialized ``Slave`` of
                    either FMU, freed after the test
"""

import os
import pathlib
import shutil
import tempfile

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu

from srspm import fmu as srspm_fmu
from srspm.fmu import Slave, control_modes, status_of  # noqa: F401  (re-exported for the test modules)
from srspm.reference import (  # noqa: F401
    FORCES,
    LENGTHS,
    OUTPUTS,
    PAPER_END_C,
    POSE,
    REFERENCE,
    START_POSE,
    STEP,
    Geometry,
    cubic_pose,
    det_sign_change,
)

REPO = pathlib.Path(__file__).resolve().parents[2]

FMU_NAME = "StewartPlatform.fmu"

# The paper's end pose (docs/model.md, "Cases"); the FMU's default is the verified half-way pose.
PAPER_END = dict(zip(["trajectory.end.c1", "trajectory.end.c2", "trajectory.end.c3"], PAPER_END_C))
# The paper's inverse dynamics (control.mode = 2): eq 17 as printed, or, in an FMU built before it was
# implemented, the minimum-norm law. Either gives the paper's motion. docs/model.md, "Control modes".
PAPER_MODE = {"control.mode": 2}
ACTUATED_MODE = {"control.mode": 1}
SLOW = {"trajectory.duration": 2.0}


def fmu_dir() -> pathlib.Path:
    return pathlib.Path(os.environ.get("SRSPM_FMU_DIR", REPO / "target" / "fmu"))


def fmu_file(name=FMU_NAME) -> pathlib.Path:
    return fmu_dir() / name


def existing(name) -> pathlib.Path:
    path = fmu_file(name)
    if not path.is_file():
        raise FileNotFoundError(f"{path} not found: run scripts/build-fmu, or set SRSPM_FMU_DIR")
    return path


@pytest.fixture(scope="session")
def fmu_path() -> str:
    return str(existing(FMU_NAME))


@pytest.fixture(scope="session")
def model_description(fmu_path):
    return read_model_description(fmu_path)


@pytest.fixture(scope="session")
def variables(model_description):
    """name → ScalarVariable."""
    return {v.name: v for v in model_description.modelVariables}


@pytest.fixture(scope="session")
def simulate(fmu_path):
    """Runs the FMU through fmpy.simulate_fmu with a 1 ms communication step."""

    def run(start_values=None, stop_time=None, output=OUTPUTS, **kwargs):
        return simulate_fmu(
            fmu_path,
            stop_time=stop_time,
            output_interval=STEP,
            start_values=dict(start_values or {}),
            output=list(output),
            **kwargs,
        )

    return run


def forces(result) -> np.ndarray:
    """The six leg forces of a result, shape (n, 6)."""
    return np.column_stack([result[f] for f in FORCES])


def columns(result, names) -> np.ndarray:
    return np.column_stack([result[n] for n in names])


# ---------------------------------------------------------------- manual stepping


@pytest.fixture(scope="session")
def unzipdir(fmu_path):
    directory = tempfile.mkdtemp(prefix="srspm-fmu-")
    extract(fmu_path, directory)
    yield directory
    shutil.rmtree(directory, ignore_errors=True)


@pytest.fixture
def new_slave(unzipdir, model_description, variables):
    """A factory of instantiated (not yet initialized) slaves; all are freed after the test."""
    made = []

    def make(name="sp"):
        s = Slave(unzipdir, model_description, variables, name=name)
        made.append(s)
        return s

    yield make
    for s in made:
        s.close()


@pytest.fixture
def slave(new_slave):
    """``slave(start_values)``: an initialized slave at t = 0."""

    def make(start_values=None, name="sp"):
        s = new_slave(name)
        status = s.initialize(start_values)
        assert status in (0, 1), f"exitInitializationMode returned {status}: {s.log_text()}"
        return s

    return make


# ---------------------------------------------------------------- the plant and the controller FMUs

PLANT_FMU = "StewartPlatformPlant.fmu"
CONTROLLER_FMU = "StewartPlatformController.fmu"
LOOP_SSP = "StewartPlatformLoop.ssp"
POSE_RATE = ["pose_rate.x", "pose_rate.y", "pose_rate.z", "pose_rate.c1", "pose_rate.c2", "pose_rate.c3"]
LEG_FORCES = [f"force[{i}]" for i in range(1, 7)]  # the controller's outputs, the plant's inputs


class Packaged(srspm_fmu.Packaged):
    """One FMU of fmu_dir(), read and unzipped once per session."""

    def __init__(self, name, unzipdir):
        super().__init__(existing(name), unzipdir)


@pytest.fixture(scope="session")
def plant_fmu(tmp_path_factory):
    return Packaged(PLANT_FMU, str(tmp_path_factory.mktemp("plant")))


@pytest.fixture(scope="session")
def controller_fmu(tmp_path_factory):
    return Packaged(CONTROLLER_FMU, str(tmp_path_factory.mktemp("controller")))


@pytest.fixture(scope="session")
def ssp_path() -> str:
    return str(existing(LOOP_SSP))


@pytest.fixture
def component():
    """``component(packaged, start_values, name)``: an initialized Slave; all are freed after the test."""
    made = []

    def make(packaged, start_values=None, name=None):
        s = Slave(packaged.unzipdir, packaged.md, packaged.vars, name=name or packaged.md.modelName)
        made.append(s)
        status = s.initialize(start_values)
        assert status in (0, 1), f"exitInitializationMode returned {status}: {s.log_text()}"
        return s

    yield make
    for s in made:
        s.close()


# ---------------------------------------------------------------- independent numpy model


@pytest.fixture(scope="session")
def geometry():
    return Geometry()


@pytest.fixture(scope="session")
def modes(variables):
    """{"actuated", "eq17", "min_norm"} → control.mode value (None where the FMU lacks the law)."""
    return control_modes(variables)
