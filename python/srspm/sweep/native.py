"""The native runner (the crate sweep-runner/, a C ABI) through ctypes: whole runs of an FMI 2.0
Co-Simulation FMU in native code, reduced to the sweep's metrics, with the fmpy path's calls, statuses
and reductions to the bit (worker.simulate and worker.reduce stay the reference).

It imports the standard library only. The runner library travels to the workers as bytes, like the
FMU; ``library`` finds or builds it on the client.
"""

import ctypes
import os
import pathlib
import shutil
import subprocess

# The reductions, by their codes in the runner (sweep-runner/src/reduce.rs, Reduction::from_code).
REDUCTIONS = ("max", "min", "final", "max-abs", "time-of-max")
ERROR_BUFFER = 4096
NAME = {"nt": "srspm_sweep_runner.dll", "darwin": "libsrspm_sweep_runner.dylib"}.get(
    os.name if os.name == "nt" else os.uname().sysname.lower(), "libsrspm_sweep_runner.so")


class Start(ctypes.Structure):
    _fields_ = [("kind", ctypes.c_int), ("vr", ctypes.c_uint32), ("real", ctypes.c_double), ("integer", ctypes.c_int)]


class Metric(ctypes.Structure):
    _fields_ = [("reduction", ctypes.c_int), ("first", ctypes.c_size_t), ("count", ctypes.c_size_t)]


class Experiment(ctypes.Structure):
    _fields_ = [("start", ctypes.POINTER(Start)), ("n_start", ctypes.c_size_t), ("stop_time", ctypes.c_double),
                ("step", ctypes.c_double), ("steps", ctypes.c_uint64), ("outputs", ctypes.POINTER(ctypes.c_uint32)),
                ("n_outputs", ctypes.c_size_t), ("metrics", ctypes.POINTER(Metric)), ("n_metrics", ctypes.c_size_t),
                ("columns", ctypes.POINTER(ctypes.c_size_t)), ("n_columns", ctypes.c_size_t)]


class Message(ctypes.Structure):
    _fields_ = [("status", ctypes.c_int), ("text", ctypes.c_void_p), ("len", ctypes.c_size_t)]


class Outcome(ctypes.Structure):
    _fields_ = [("status", ctypes.c_int), ("t_last", ctypes.c_double), ("get_real_failed", ctypes.c_int),
                ("get_real_status", ctypes.c_int), ("renewed", ctypes.c_int), ("unformatted", ctypes.c_int),
                ("cpu_ns", ctypes.c_uint64), ("messages", ctypes.POINTER(Message)), ("n_messages", ctypes.c_size_t)]


class RunnerError(RuntimeError):
    """The runner cannot run this FMU (or is not there): the fmpy path runs it."""


_built = {}  # checkout → the runner built there by this process


def library(repo=None):
    """The runner library's path: $SRSPM_SWEEP_RUNNER, or the checkout's build (target/ci/), built
    (`cargo build --profile ci -p srspm-sweep-runner`, once per process) when cargo is there;
    RunnerError if neither."""
    if os.environ.get("SRSPM_SWEEP_RUNNER"):
        path = pathlib.Path(os.environ["SRSPM_SWEEP_RUNNER"])
        if not path.is_file():
            raise RunnerError(f"SRSPM_SWEEP_RUNNER: {path} not found")
        return path
    repo = pathlib.Path(repo or pathlib.Path(__file__).resolve().parents[3])  # python/srspm/sweep/native.py
    path = repo / "target" / "ci" / NAME
    if repo in _built:
        return _built[repo]
    if (repo / "sweep-runner" / "Cargo.toml").is_file() and shutil.which("cargo"):
        build = subprocess.run(["cargo", "build", "--profile", "ci", "--quiet", "-p", "srspm-sweep-runner"], cwd=repo,
                               capture_output=True, text=True)
        if build.returncode != 0:
            raise RunnerError(f"cargo build -p srspm-sweep-runner failed: {build.stderr.strip()[-2000:]}")
    if not path.is_file():
        raise RunnerError(f"{path} not found (cargo build --profile ci -p srspm-sweep-runner)")
    _built[repo] = path
    return path


def load(path):
    """The runner library at path, its functions typed."""
    lib = ctypes.CDLL(str(path))
    lib.srspm_runner_open.argtypes = [ctypes.c_char_p] * 4 + [ctypes.c_char_p, ctypes.c_size_t]
    lib.srspm_runner_open.restype = ctypes.c_void_p
    lib.srspm_runner_run.argtypes = [ctypes.c_void_p, ctypes.POINTER(Experiment), ctypes.POINTER(ctypes.c_double),
                                     ctypes.POINTER(Outcome), ctypes.c_char_p, ctypes.c_size_t]
    lib.srspm_runner_run.restype = ctypes.c_int
    lib.srspm_runner_close.argtypes = [ctypes.c_void_p]
    lib.srspm_runner_close.restype = None
    return lib


class Plan:
    """The part of an Experiment every run of a sweep shares: outputs, metrics, steps."""

    def __init__(self, variables, setup, outputs, reduce=True):
        self.variables = variables
        vrs = [variables[n].valueReference for n in outputs]
        metrics = setup["metrics"] if reduce else {}
        columns = [outputs.index(n) for names, _ in metrics.values() for n in names]
        firsts, first = [], 0
        for names, _ in metrics.values():
            firsts.append(first)
            first += len(names)
        self.outputs = (ctypes.c_uint32 * len(vrs))(*vrs)
        self.metrics = (Metric * len(metrics))(*[Metric(REDUCTIONS.index(r), f, len(names))
                                                 for (names, r), f in zip(metrics.values(), firsts)])
        self.columns = (ctypes.c_size_t * len(columns))(*columns)
        self.n_metrics = len(metrics)
        self.stop_time, self.step = float(setup["stop_time"]), float(setup["step"])
        self.steps = int(round(self.stop_time / self.step))  # as worker.simulate

    def starts(self, start):
        """The start values as the fmpy wrapper (srspm.fmu.Slave.set) converts them."""
        out = (Start * len(start))()
        for s, (name, value) in zip(out, start.items()):
            v = self.variables[name]
            s.vr = v.valueReference
            if v.type in ("Integer", "Enumeration"):
                s.kind, s.integer = 1, int(value)
            elif v.type == "Boolean":
                s.kind, s.integer = 2, int(bool(value))
            else:
                s.kind, s.real = 0, float(value)
        return out


class Runner:
    """One loaded FMU library and one instance of it (the runner's), reset between runs."""

    def __init__(self, lib, unzipdir, md, binaries_platform, library_extension, name="sweep"):
        self.lib = lib
        identifier = md.coSimulation.modelIdentifier if md.coSimulation else None
        if identifier is None:
            raise RunnerError("not a Co-Simulation FMU")
        if md.fmiVersion != "2.0":
            raise RunnerError(f"FMI {md.fmiVersion}, not 2.0")
        library_dir = os.path.abspath(os.path.join(unzipdir, "binaries", binaries_platform))
        path = os.path.join(library_dir, identifier + library_extension)
        if not os.path.isfile(path):
            raise RunnerError(f"no binary {path}")
        error = ctypes.create_string_buffer(ERROR_BUFFER)
        resources = pathlib.Path(unzipdir, "resources").as_uri()
        work_dir = os.getcwd()
        os.chdir(library_dir)  # as fmpy loads it: some libraries resolve their dependencies from there
        try:
            self.handle = lib.srspm_runner_open(path.encode(), name.encode(), md.guid.encode(), resources.encode(),
                                                error, ERROR_BUFFER)
        finally:
            os.chdir(work_dir)
        if not self.handle:
            raise RunnerError(error.value.decode(errors="replace"))
        self.outcome = Outcome()
        self.error = error

    def run(self, plan, starts):
        """(metrics, Outcome, [(status, message)]) of one run; the messages are Warning and worse."""
        e = Experiment(starts, len(starts), plan.stop_time, plan.step, plan.steps, plan.outputs, len(plan.outputs),
                       plan.metrics, plan.n_metrics, plan.columns, len(plan.columns))
        metrics = (ctypes.c_double * plan.n_metrics)()
        if self.lib.srspm_runner_run(self.handle, ctypes.byref(e), metrics, ctypes.byref(self.outcome), self.error,
                                     ERROR_BUFFER) != 0:
            raise RuntimeError(self.error.value.decode(errors="replace"))
        o = self.outcome
        messages = [(o.messages[i].status,
                     ctypes.string_at(o.messages[i].text, o.messages[i].len).decode(errors="replace"))
                    for i in range(o.n_messages)]
        return list(metrics), o, messages

    def close(self):
        if self.handle:
            self.lib.srspm_runner_close(self.handle)
            self.handle = None
