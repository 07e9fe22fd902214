"""The part of a sweep that runs on a dask worker: one FMU run, reduced to its metrics.

Workers that do not have the checkout receive the package as a wheel (``engine.ship``), so this
module imports only the standard library, numpy, fmpy and the package's FMU wrapper (``srspm.fmu``). The FMU arrives as its
bytes; each worker process extracts it once (keyed by the bytes' SHA-256), each worker thread
instantiates it once, and every later run on that thread starts with fmi2Reset: the shared library is
never loaded again for a run.

Given the native runner (``runner``: its library's SHA-256 and bytes, written once per worker process),
a run goes through it (``native``: the same FMI calls, statuses and reductions in native code, to the
bit); through fmpy when the runner cannot be loaded on this worker or cannot load the FMU, and for a
run whose messages need printf arguments (only fmpy's logger formats them).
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
from fmpy import platform as fmpy_platform
from fmpy import sharedLibraryExtension as fmpy_extension
from fmpy.fmi1 import FMICallException

# The project's fmpy wrapper (numpy and fmpy only): in the same wheel.
from ..fmu import Slave, status_of

from . import native

STATUS_NAMES = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]
OK, WARNING, DISCARD, ERROR, FATAL = range(5)
REDUCTIONS = native.REDUCTIONS
MESSAGE_LIMIT = 600  # characters of log kept per row

_lock = threading.Lock()
_extracted = {}  # sha256 → (unzip directory, model description): one per worker process
_instances = {}  # (sha256, thread id) → Instance: one per worker thread
_runners = {}  # runner sha256 → its loaded library, or the RunnerError why not: one per worker process
_natives = {}  # (sha256, runner sha256, thread id) → NativeInstance, or the RunnerError why not
# Read by the tests and the bench through client.run: instances made and reset (either path), runs by
# path, the runner's CPU time inside its runs (ns) and the CPU time of the tasks (s).
stats = {"extractions": 0, "instantiations": 0, "resets": 0, "native": 0, "fmpy": 0, "native_ns": 0, "task_cpu": 0.0,
         "refused": ""}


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


def _library(runner):
    """The runner's library (runner = (sha256, bytes)), written and loaded once per process."""
    sha, data = runner
    with _lock:
        if sha not in _runners:
            try:
                path = os.path.join(_scratch(), native.NAME)
                with open(path, "wb") as f:
                    f.write(data)
                _runners[sha] = native.load(path)
            except OSError as e:  # e.g. a worker on another platform than the client's build
                _runners[sha] = native.RunnerError(f"the runner does not load here: {e}")
                stats["refused"] = str(_runners[sha])
        return _runners[sha]


class NativeInstance:
    """This thread's native runner of one FMU (the counts as Instance.fresh keeps them)."""

    def __init__(self, lib, unzipdir, md):
        self.variables = {v.name: v for v in md.modelVariables}
        self.runner = native.Runner(lib, unzipdir, md, fmpy_platform, fmpy_extension)
        self.used = False
        stats["instantiations"] += 1

    def counted(self, outcome):
        if outcome.renewed:
            stats["instantiations"] += 1
        elif self.used:
            stats["resets"] += 1
        self.used = True


def native_instance(sha, fmu_bytes, runner):
    """This thread's NativeInstance of the FMU, or the RunnerError why the runner cannot run it."""
    key = (sha, runner[0], threading.get_ident())
    if key not in _natives:
        lib = _library(runner)
        if isinstance(lib, native.RunnerError):
            _natives[key] = lib
        else:
            try:
                _natives[key] = NativeInstance(lib, *_extract(sha, fmu_bytes))
            except native.RunnerError as e:
                _natives[key] = e
                stats["refused"] = str(e)
    return _natives[key]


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


def outputs_of(setup):
    """The outputs a run samples: every metric's, sorted."""
    return sorted({name for names, _ in setup["metrics"].values() for name in names})


def row_of(index, setup, metrics, status, messages, t_last, t0):
    """The row of a run: metrics (in setup's order), the status name, the messages at Warning and worse."""
    row = {"run": int(index), **dict(zip(setup["metrics"], metrics))}
    row["status"] = STATUS_NAMES[status]
    row["message"] = "; ".join(m for s, m in messages if s >= WARNING)[:MESSAGE_LIMIT]
    row["t_last"] = t_last
    row["wall_time"] = time.perf_counter() - t0
    return row


def run_native(index, values, fmu_bytes, sha, setup, runner, plans=None):
    """One run through the native runner → its row (as `run`'s fmpy path gives it), or None where the
    fmpy path must run it. plans: a cache of native.Plan by setup, kept by the caller for a task."""
    t0 = time.perf_counter()
    inst = native_instance(sha, fmu_bytes, runner)
    if isinstance(inst, native.RunnerError):
        return None
    plans = {} if plans is None else plans
    if id(inst) not in plans:
        plans[id(inst)] = native.Plan(inst.variables, setup, outputs_of(setup))
    plan = plans[id(inst)]
    try:
        starts = plan.starts({**setup["start"], **values})
    except (TypeError, ValueError, OverflowError):  # the fmpy path reports it, in its words
        return None
    metrics, outcome, messages = inst.runner.run(plan, starts)
    if outcome.unformatted:
        return None
    inst.counted(outcome)
    stats["native"] += 1
    stats["native_ns"] += outcome.cpu_ns
    if outcome.get_real_failed:  # where the fmpy path raises, and `run` writes the exception into the row
        e = FMICallException("fmi2GetReal", outcome.get_real_status)
        messages.append((ERROR, f"sweep worker: {type(e).__name__}: {e}"))
    return row_of(index, setup, metrics, outcome.status, messages, outcome.t_last, t0)


def run(index, values, fmu_bytes, sha, setup, runner=None, plans=None):
    """One run of a sweep → its row: run index, metrics, status, message, t_last, wall_time.

    ``setup`` = {"start": fixed start values, "stop_time", "step", "metrics": {name: [[outputs],
    reduction]}}; ``values`` are the run's swept parameters (merged over the fixed ones). ``runner``:
    (sha256, bytes) of the native runner's library, or None for the fmpy path."""
    if runner is not None:
        row = run_native(index, values, fmu_bytes, sha, setup, runner, plans)
        if row is not None:
            return row
    t0 = time.perf_counter()
    inst = instance(sha, fmu_bytes)
    inst.fresh()
    stats["fmpy"] += 1
    outputs = outputs_of(setup)
    start = {**setup["start"], **values}
    try:
        times, samples, status, t_last = simulate(inst, start, setup["stop_time"], setup["step"], outputs)
    except Exception as e:  # noqa: BLE001 - a row, not a lost run: the message says what failed
        inst.messages.append((ERROR, "sweep", f"sweep worker: {type(e).__name__}: {e}"))
        inst.fatal = True  # the next run starts from a new instance
        times, samples, status, t_last = np.zeros(0), np.zeros((0, len(outputs))), ERROR, float("nan")
    metrics = [reduce(reduction, times, samples[:, [outputs.index(n) for n in names]])
               for names, reduction in setup["metrics"].values()]
    return row_of(index, setup, metrics, status, [(s, m) for s, _, m in inst.messages], t_last, t0)


def run_many(runs, fmu_bytes, sha, setup, runner=None):
    """Several runs, [(index, values)], in one task: their rows."""
    c0, plans = time.thread_time(), {}
    rows = [run(index, values, fmu_bytes, sha, setup, runner, plans) for index, values in runs]
    stats["task_cpu"] += time.thread_time() - c0
    return rows


def counters(dask_worker=None):
    """This process's extraction, instantiation and reset counts (for ``client.run``)."""
    return {**stats, "pid": os.getpid()}

