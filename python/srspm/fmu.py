"""The project's thin wrapper of fmpy's FMU2Slave, shared by the tests, reproduce and the sweep's
workers: ``Packaged`` (one FMU file, unzipped once) and ``Slave`` (one instance) capture the FMU's log
and never raise for fmi2Discard or fmi2Error, so that a caller can look at the status and the message.
"""

import shutil
import tempfile
from ctypes import byref

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    calloc,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2OK,
    fmi2Warning,
    free,
)

try:  # fmpy's C proxy formats the printf-style message before it reaches the logger
    from fmpy.logging import addLoggerProxy
except ImportError:  # pragma: no cover - older fmpy: messages arrive unformatted
    addLoggerProxy = None

from .reference import OUTPUTS, STEP


def status_of(call, *args):
    """The fmi2Status of an fmpy call, which raises for anything worse than fmi2Warning."""
    try:
        status = call(*args)
    except FMICallException as e:
        return e.status
    return fmi2OK if status is None else status


class Packaged:
    """One FMU file, read and unzipped once (into `unzipdir`, or a temporary directory `close` removes)."""

    def __init__(self, path, unzipdir=None):
        self.path = str(path)
        self.md = read_model_description(self.path)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self._own = unzipdir is None
        self.unzipdir = unzipdir or tempfile.mkdtemp(prefix="srspm-")
        extract(self.path, self.unzipdir)

    def vr(self, *names):
        """The value reference of one name, or the list of them for several (or one list)."""
        if len(names) == 1 and isinstance(names[0], str):
            return self.vars[names[0]].valueReference
        flat = names[0] if len(names) == 1 else names
        return [self.vars[n].valueReference for n in flat]

    def slave(self, name=None):
        return Slave(self.unzipdir, self.md, self.vars, name=name or self.md.modelName)

    def control_modes(self):
        return control_modes(self.vars)

    def close(self):
        if self._own:
            shutil.rmtree(self.unzipdir, ignore_errors=True)


def control_modes(variables):
    """control.mode values by meaning: {"actuated", "eq17", "min_norm"} → value, or None if the FMU
    lacks that law. docs/model.md, "Control modes": 1 actuated, 2 eq 17 as printed, 3 minimum-norm.
    An FMU built before eq 17 was implemented declares max = 2, and its 2 is the minimum-norm law."""
    v = variables["control.mode"]
    if v.max is not None and int(v.max) >= 3:
        return {"actuated": 1, "eq17": 2, "min_norm": 3}
    return {"actuated": 1, "eq17": None, "min_norm": 2}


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
        self._callbacks.logger = fmi2CallbackLoggerTYPE(self._log)  # kept alive with self
        self._callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self._callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        if addLoggerProxy is not None:
            addLoggerProxy(byref(self._callbacks))
        self.fmu.instantiate(callbacks=self._callbacks, loggingOn=True)
        self.time = 0.0

    def _log(self, env, instance, status, category, message):
        self.messages.append((status, category.decode(errors="replace"), message.decode(errors="replace")))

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

    def initialize(self, start_values=None, start_time=0.0, stop_time=None):
        """setupExperiment, the start values, enter/exitInitializationMode; returns exit's status."""
        self.fmu.setupExperiment(startTime=start_time, stopTime=stop_time)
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

    def run_until_stopped(self, t_end, names=OUTPUTS, h=STEP):
        """Steps of h to t_end, or until a step is refused. Returns (time, outputs) at t = 0 and after
        every good step, and the status of the last step."""
        times, rows = [self.time], [self.get(names)]
        status = fmi2OK
        for _ in range(int(round((t_end - self.time) / h))):
            status = self.step(h)
            if status not in (fmi2OK, fmi2Warning):
                break
            times.append(self.time)
            rows.append(self.get(names))
        return np.array(times), np.array(rows), status

    def close(self):
        try:
            self.fmu.terminate()
        except FMICallException:
            pass  # after a Discard the instance may refuse; it is freed anyway
        self.fmu.freeInstance()
