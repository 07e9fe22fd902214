"""The part of a sweep that runs on a dask worker: one FMU run, reduced to its metrics.

This module is shipped to workers that do not have the checkout (``Client.upload_file`` of the
package as a zip), so it imports only the standard library, numpy and fmpy. The FMU arrives as its
bytes; each worker process extracts it once (keyed by the bytes' SHA-256), each worker thread
instantiates it once, and every later run on that thread starts with fmi2Reset: the shared library is
never loaded again for a run.
"""

import hashlib
import os
import shutil
import tempfile
import threading
import time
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
    free,
)

try:  # fmpy's C proxy formats the printf-style message before it reaches the logger
    from fmpy.logging import addLoggerProxy
except ImportError:  # pragma: no cover - older fmpy: messages arrive unformatted
    addLoggerProxy = None

STATUS_NAMES = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]
OK, WARNING, DISCARD, ERROR, FATAL = range(5)
REDUCTIONS = ("max", "min", "final", "max-abs", "time-of-max")
MESSAGE_LIMIT = 600  # characters of log kept per row

_lock = threading.Lock()
_extracted = {}  # sha256 → (unzip directory, model description): one per worker process
_instances = {}  # (sha256, thread id) → Instance: one per worker thread
stats = {"extractions": 0, "instantiations": 0, "resets": 0}  # read by the tests through client.run


def sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _status(call, *args):
    """The fmi2Status of an fmpy call (fmpy raises for anything worse than fmi2Warning)."""
    try:
        status = call(*args)
    except FMICallException as e:
        return e.status
    return OK if status is None else status


def _extract(sha, fmu_bytes):
    with _lock:
        if sha not in _extracted:
            directory = tempfile.mkdtemp(prefix=f"srspm-sweep-{sha[:12]}-")
            path = os.path.join(directory, "model.fmu")
            with open(path, "wb") as f:
                f.write(fmu_bytes)
            unzipdir = os.path.join(directory, "unzipped")
            extract(path, unzipdir)
            _extracted[sha] = (unzipdir, read_model_description(path))
            stats["extractions"] += 1
        return _extracted[sha]


class Instance:
    """One instantiated FMU2Slave, its log captured per run."""

    def __init__(self, unzipdir, md):
        self.md = md
        self.vars = {v.name: v for v in md.modelVariables}
        self.messages = []
        self.fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName="sweep",
        )
        self._callbacks = fmi2CallbackFunctions()
        self._callbacks.logger = fmi2CallbackLoggerTYPE(self._log)  # kept alive with self
        self._callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self._callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        if addLoggerProxy is not None:
            addLoggerProxy(byref(self._callbacks))
        self._instantiate()

    def _instantiate(self):
        self.fmu.instantiate(callbacks=self._callbacks, loggingOn=True)
        self.used = False
        self.fatal = False
        stats["instantiations"] += 1

    def _log(self, env, instance, status, category, message):
        self.messages.append((status, message.decode(errors="replace")))

    def fresh(self):
        """Back to the instantiated state: fmi2Reset after a run (FMI 2.0 allows it after an Error
        too); only after fmi2Fatal, or a refused reset, the instance is freed and made anew."""
        if self.used:
            if self.fatal or _status(self.fmu.reset) > WARNING:
                self.fmu.fmi2FreeInstance(self.fmu.component)  # the library stays loaded
                self._instantiate()
            else:
                stats["resets"] += 1
        self.used = True
        self.fatal = False
        self.messages.clear()

    def set(self, values):
        for name, value in values.items():
            v = self.vars[name]
            vr = [v.valueReference]
            if v.type == "Real":
                self.fmu.setReal(vr, [float(value)])
            elif v.type in ("Integer", "Enumeration"):
                self.fmu.setInteger(vr, [int(value)])
            elif v.type == "Boolean":
                self.fmu.setBoolean(vr, [bool(value)])
            else:
                self.fmu.setString(vr, [str(value)])


def instance(sha, fmu_bytes):
    """This thread's instance of the FMU with that hash (extracted and instantiated on first use)."""
    key = (sha, threading.get_ident())
    if key not in _instances:
        unzipdir, md = _extract(sha, fmu_bytes)
        _instances[key] = Instance(unzipdir, md)
    return _instances[key]


def reduce(name, times, values):
    """One metric of sampled outputs, shape (samples, outputs): max, min, max-abs over all of them,
    final (of one output), or time-of-max (the first time any of them reaches the max). NaN for a run
    with no sample (refused at initialization)."""
    if values.size == 0:
        return float("nan")
    if name == "max":
        return float(np.max(values))
    if name == "min":
        return float(np.min(values))
    if name == "final":
        return float(values[-1, 0])
    if name == "max-abs":
        return float(np.max(np.abs(values)))
    if name == "time-of-max":
        return float(times[int(np.argmax(np.max(values, axis=1)))])
    raise ValueError(f"unknown reduction {name!r}: one of {', '.join(REDUCTIONS)}")


def simulate(inst, start, stop_time, step, outputs):
    """Initializes with the start values, steps to stop_time; returns (times, samples, status, t_last).
    Samples are taken after initialization and after every accepted step; the run stops at the first
    step refused (Discard, Error, Fatal)."""
    fmu = inst.fmu
    fmu.setupExperiment(startTime=0.0, stopTime=stop_time)
    try:
        inst.set(start)
        worst = _status(fmu.enterInitializationMode)
    except FMICallException as e:  # a start value the FMU refuses
        worst = e.status
    if worst <= WARNING:
        worst = max(worst, _status(fmu.exitInitializationMode))
    if worst > WARNING:
        inst.fatal = worst >= FATAL
        return np.zeros(0), np.zeros((0, len(outputs))), worst, float("nan")
    vrs = [inst.vars[n].valueReference for n in outputs]
    n = int(round(stop_time / step))
    times = np.empty(n + 1)
    samples = np.empty((n + 1, len(outputs)))
    times[0], samples[0] = 0.0, fmu.getReal(vrs)
    done = 0
    for k in range(n):
        t = k * step  # the communication points k h, not a running sum: the same in every engine
        status = _status(fmu.doStep, t, step)
        worst = max(worst, status)
        if status > WARNING:
            inst.fatal = status >= FATAL
            break
        done = k + 1
        times[done] = done * step
        samples[done] = fmu.getReal(vrs)
    return times[: done + 1], samples[: done + 1], worst, float(times[done])


def run(index, values, fmu_bytes, sha, setup):
    """One run of a sweep → its row: run index, metrics, status, message, t_last, wall_time.

    ``setup`` = {"start": fixed start values, "stop_time", "step", "metrics": {name: [[outputs],
    reduction]}}; ``values`` are the run's swept parameters (merged over the fixed ones)."""
    t0 = time.perf_counter()
    inst = instance(sha, fmu_bytes)
    inst.fresh()
    outputs = sorted({name for names, _ in setup["metrics"].values() for name in names})
    start = {**setup["start"], **values}
    try:
        times, samples, status, t_last = simulate(inst, start, setup["stop_time"], setup["step"], outputs)
    except Exception as e:  # noqa: BLE001 - a row, not a lost run: the message says what failed
        inst.messages.append((ERROR, f"sweep worker: {type(e).__name__}: {e}"))
        inst.fatal = True  # the next run starts from a new instance
        times, samples, status, t_last = np.zeros(0), np.zeros((0, len(outputs))), ERROR, float("nan")
    row = {"run": int(index)}
    for name, (names, reduction) in setup["metrics"].items():
        row[name] = reduce(reduction, times, samples[:, [outputs.index(n) for n in names]])
    row["status"] = STATUS_NAMES[status]
    row["message"] = "; ".join(m for s, m in inst.messages if s >= WARNING)[:MESSAGE_LIMIT]
    row["t_last"] = t_last
    row["wall_time"] = time.perf_counter() - t0
    return row


def counters(dask_worker=None):
    """This process's extraction, instantiation and reset counts (for ``client.run``)."""
    return {**stats, "pid": os.getpid()}


def forget():
    """Frees every instance and removes the extracted FMUs of this process."""
    with _lock:
        for inst in _instances.values():
            _status(inst.fmu.terminate)
            inst.fmu.freeInstance()
        _instances.clear()
        for unzipdir, _ in _extracted.values():
            shutil.rmtree(os.path.dirname(unzipdir), ignore_errors=True)
        _extracted.clear()
