"""The part of a sweep that runs on a dask worker: one FMU run, reduced to its metrics.

Workers that do not have the checkout receive the package as a wheel (``engine.ship``), so this
module imports only the standard library, numpy, fmpy and the package's FMU wrapper (``srspm.fmu``). The FMU arrives as its
bytes; each worker process extracts it once (keyed by the bytes' SHA-256), each worker thread
instantiates it once, and every later run on that thread starts with fmi2Reset: the shared library is
never loaded again for a run.
"""

import atexit
import hashlib
import os
import shutil
import tempfile
import threading
import time

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException

# The project's fmpy wrapper (numpy and fmpy only): in the same wheel.
from ..fmu import Slave, status_of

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


def _scratch():
    """The dask worker's own directory (removed with the worker), or a temporary one removed at exit."""
    try:
        from distributed import get_worker

        return tempfile.mkdtemp(prefix="srspm-sweep-", dir=get_worker().local_directory)
    except (ImportError, ValueError):  # not in a dask worker: the serial engine
        directory = tempfile.mkdtemp(prefix="srspm-sweep-")
        atexit.register(shutil.rmtree, directory, ignore_errors=True)
        return directory


def _extract(sha, fmu_bytes):
    with _lock:
        if sha not in _extracted:
            directory = _scratch()
            path = os.path.join(directory, "model.fmu")
            with open(path, "wb") as f:
                f.write(fmu_bytes)
            unzipdir = os.path.join(directory, "unzipped")
            extract(path, unzipdir)
            _extracted[sha] = (unzipdir, read_model_description(path))
            stats["extractions"] += 1
        return _extracted[sha]


class Instance(Slave):
    """One instantiated FMU2Slave (the project's Slave: its log captured), reused run after run."""

    def __init__(self, unzipdir, md):
        super().__init__(unzipdir, md, {v.name: v for v in md.modelVariables}, name="sweep")
        self.used = self.fatal = False
        stats["instantiations"] += 1

    def fresh(self):
        """Back to the instantiated state: fmi2Reset after a run (FMI 2.0 allows it after an Error
        too); only after fmi2Fatal, or a refused reset, the instance is freed and made anew (the
        library stays loaded)."""
        if self.used:
            if self.fatal or status_of(self.fmu.reset) > WARNING:
                self.fmu.fmi2FreeInstance(self.fmu.component)
                self.fmu.instantiate(callbacks=self._callbacks, loggingOn=True)
                stats["instantiations"] += 1
            else:
                stats["resets"] += 1
        self.used, self.fatal = True, False
        self.messages.clear()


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
    try:
        fmu.setupExperiment(startTime=0.0, stopTime=stop_time)
        inst.set(start)
        worst = status_of(fmu.enterInitializationMode)
    except FMICallException as e:  # a start value the FMU refuses
        worst = e.status
    if worst <= WARNING:
        worst = max(worst, status_of(fmu.exitInitializationMode))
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
        status = status_of(fmu.doStep, t, step)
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
        inst.messages.append((ERROR, "sweep", f"sweep worker: {type(e).__name__}: {e}"))
        inst.fatal = True  # the next run starts from a new instance
        times, samples, status, t_last = np.zeros(0), np.zeros((0, len(outputs))), ERROR, float("nan")
    row = {"run": int(index)}
    for name, (names, reduction) in setup["metrics"].items():
        row[name] = reduce(reduction, times, samples[:, [outputs.index(n) for n in names]])
    row["status"] = STATUS_NAMES[status]
    row["message"] = "; ".join(m for s, _, m in inst.messages if s >= WARNING)[:MESSAGE_LIMIT]
    row["t_last"] = t_last
    row["wall_time"] = time.perf_counter() - t0
    return row


def run_many(runs, fmu_bytes, sha, setup):
    """Several runs, [(index, values)], in one task: their rows."""
    return [run(index, values, fmu_bytes, sha, setup) for index, values in runs]


def counters(dask_worker=None):
    """This process's extraction, instantiation and reset counts (for ``client.run``)."""
    return {**stats, "pid": os.getpid()}

