"""Shared helpers for the StewartPlatform.fmu tests.

The FMU is looked for in ``target/fmu/`` of the repository (where ``scripts/build-fmu`` puts
it); set ``SRSPM_FMU_DIR`` to test one elsewhere.

* ``fmu_path``      the FMU file
* ``simulate``      ``simulate({"control.mode": 2}, stop_time=2.0)``: fmpy's simulate_fmu with
                    a 1 ms communication step, returning a structured array of every output
* ``slave``         ``slave({"platform.mass": 30.0})``: an initialized ``Slave`` to step by hand
                    (``new_slave()``: one not yet initialized), its log captured
* ``geometry``      the platform's geometry and leg Jacobian, computed here in numpy from
                    REFERENCE.md (independently of the FMU)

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
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2OK,
    fmi2Warning,
)
from fmpy.fmi2 import calloc, free  # the C allocator fmpy itself hands to FMUs

REPO = pathlib.Path(__file__).resolve().parents[2]
FMU_NAME = "StewartPlatform.fmu"
STEP = 1e-3

# The paper's end pose (REFERENCE.md); the FMU's default is the verified half-way pose.
PAPER_END = {"trajectory.end.c1": 0.4, "trajectory.end.c2": 0.6, "trajectory.end.c3": 0.9}
PAPER_MODE = {"control.mode": 2}
ACTUATED_MODE = {"control.mode": 1}
SLOW = {"trajectory.duration": 2.0}

START_POSE = (0.3520, 0.7040, 1.7040, 0.2056, 0.3408, 0.5760)
POSE = ["pose.x", "pose.y", "pose.z", "pose.c1", "pose.c2", "pose.c3"]
REFERENCE = ["reference.x", "reference.y", "reference.z", "reference.c1", "reference.c2", "reference.c3"]
FORCES = [f"leg[{i}].force" for i in range(1, 7)]
LENGTHS = [f"leg[{i}].length" for i in range(1, 7)]
OUTPUTS = (
    POSE
    + REFERENCE
    + LENGTHS
    + FORCES
    + [
        "error.position",
        "error.orientation",
        "error.p1_x",
        "effort.passive",
        "jacobian.condition",
        "constraint.residual",
    ]
)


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


def status_of(call, *args):
    """The fmi2Status of an fmpy call, which raises for anything worse than fmi2Warning."""
    try:
        status = call(*args)
    except FMICallException as e:
        return e.status
    return fmi2OK if status is None else status


class Slave:
    """One FMU2Slave instance, with its log captured in ``messages`` as (status, category, text)."""

    def __init__(self, unzipdir, model_description, variables, name="sp"):
        self.md = model_description
        self.vars = variables
        self.messages = []
        self.fmu = FMU2Slave(
            guid=model_description.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=model_description.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self._callbacks = fmi2CallbackFunctions()
        self._callbacks.logger = fmi2CallbackLoggerTYPE(self._log)
        self._callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self._callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        try:  # fmpy's C proxy formats the printf-style message before it reaches _log
            from fmpy.logging import addLoggerProxy
            from ctypes import byref

            addLoggerProxy(byref(self._callbacks))
        except Exception:  # pragma: no cover - the proxy ships with fmpy
            pass
        self.fmu.instantiate(callbacks=self._callbacks, loggingOn=True)
        self.time = 0.0

    def _log(self, env, instance, status, category, message):
        self.messages.append((status, category.decode(), message.decode()))

    def log_text(self, min_status=0) -> str:
        return "\n".join(m for s, _, m in self.messages if s >= min_status)

    def set(self, start_values):
        for name, value in start_values.items():
            v = self.vars[name]
            if v.type == "Integer":
                self.fmu.setInteger([v.valueReference], [int(value)])
            elif v.type == "Boolean":
                self.fmu.setBoolean([v.valueReference], [bool(value)])
            else:
                self.fmu.setReal([v.valueReference], [float(value)])

    def initialize(self, start_values=None, start_time=0.0):
        """setupExperiment, the start values, enter/exitInitializationMode; returns exit's status."""
        self.fmu.setupExperiment(startTime=start_time)
        self.set(start_values or {})
        self.fmu.enterInitializationMode()
        self.time = start_time
        return status_of(self.fmu.exitInitializationMode)

    def step(self, h=STEP):
        """One fmi2DoStep; returns its status (never raises for discard/error)."""
        status = status_of(self.fmu.doStep, self.time, h)
        if status in (fmi2OK, fmi2Warning):
            self.time += h
        return status

    def get(self, names=OUTPUTS) -> np.ndarray:
        return np.array(self.fmu.getReal([self.vars[n].valueReference for n in names]))

    def run_to(self, t_end, names=OUTPUTS):
        """Steps of 1 ms to t_end; returns the outputs after each step, shape (n, len(names))."""
        rows = []
        n = int(round((t_end - self.time) / STEP))
        for _ in range(n):
            status = self.step()
            assert status in (fmi2OK, fmi2Warning), f"doStep at t = {self.time} returned {status}"
            rows.append(self.get(names))
        return np.array(rows)

    def close(self):
        try:
            self.fmu.terminate()
        except FMICallException:
            pass
        self.fmu.freeInstance()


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


class Packaged:
    """One FMU file, read and unzipped once per session."""

    def __init__(self, name, unzipdir):
        self.path = str(existing(name))
        self.md = read_model_description(self.path)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.unzipdir = unzipdir
        extract(self.path, unzipdir)

    def vr(self, *names):
        """The value reference of one name, or the list of them for several (or one list)."""
        if len(names) == 1 and isinstance(names[0], str):
            return self.vars[names[0]].valueReference
        flat = names[0] if len(names) == 1 else names
        return [self.vars[n].valueReference for n in flat]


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


# ---------------------------------------------------------------- independent geometry (REFERENCE.md)


class Geometry:
    """The semi-regular platform of REFERENCE.md, in numpy."""

    r_b, r_t = 1.0, 0.5803
    gamma_b, gamma_t = 0.2985, 0.6573

    @staticmethod
    def ring(r, gamma):
        deg = np.pi / 180
        angles = [60 * deg - gamma, 60 * deg + gamma, 180 * deg - gamma, 180 * deg + gamma, 300 * deg - gamma, 300 * deg + gamma]
        return np.array([[r * np.cos(a), r * np.sin(a), 0.0] for a in angles])

    def __init__(self):
        self.b = self.ring(self.r_b, self.gamma_b)
        self.a = self.ring(self.r_t, self.gamma_t)

    @staticmethod
    def rotation(c):
        c = np.asarray(c, dtype=float)
        cc = c @ c
        cross = np.array([[0, -c[2], c[1]], [c[2], 0, -c[0]], [-c[1], c[0], 0]])
        return ((1 - cc) * np.eye(3) + 2 * np.outer(c, c) + 2 * cross) / (1 + cc)

    def legs(self, pose):
        """Leg vectors (6, 3) from b_i to p + R a_i."""
        p, R = np.asarray(pose[:3]), self.rotation(pose[3:])
        return p + self.a @ R.T - self.b

    def lengths(self, pose):
        return np.linalg.norm(self.legs(pose), axis=1)

    def jacobian(self, pose):
        """Rows [u_i, (R a_i) × u_i]: the wrench on the platform is Jᵀ f."""
        R = self.rotation(pose[3:])
        legs = self.legs(pose)
        u = legs / np.linalg.norm(legs, axis=1)[:, None]
        Ra = self.a @ R.T
        return np.hstack([u, np.cross(Ra, u)])


@pytest.fixture(scope="session")
def geometry():
    return Geometry()


def cubic_pose(start, end, t, duration=1.0):
    """The planned pose: each coordinate follows a cubic with zero end velocities."""
    tau = min(max(t / duration, 0.0), 1.0)
    s = 3 * tau**2 - 2 * tau**3
    start, end = np.asarray(start, float), np.asarray(end, float)
    return start + s * (end - start)


def det_sign_change(geometry, start, end, duration=1.0, samples=1000):
    """The first time det J changes sign along the cubic path (bisected), or None."""
    det = lambda t: np.linalg.det(geometry.jacobian(cubic_pose(start, end, t, duration)))
    ts = np.linspace(0.0, duration, samples + 1)
    d = [det(t) for t in ts]
    for k in range(samples):
        if np.sign(d[k]) != np.sign(d[k + 1]):
            lo, hi = ts[k], ts[k + 1]
            for _ in range(60):
                mid = 0.5 * (lo + hi)
                if np.sign(det(mid)) == np.sign(d[k]):
                    lo = mid
                else:
                    hi = mid
            return 0.5 * (lo + hi)
    return None
