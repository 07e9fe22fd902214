"""scripts/sweep-bench [SPEC ...] [--repeats N] [--workers N ...] [--fmu PATH] [--json FILE]: runs per second of sweeps (default
sweeps/singularity-map.toml and sweeps/payload-mismatch.toml) through fmpy and the native runner:
a bare fmpy loop over the same runs (one instance, fmi2Reset, the same start values, steps and outputs;
no metrics, no log, no dask), the bare native loop (the runner with no metrics: the model's own time,
its C-API calls), the serial engine, local clusters, and a scheduler and workers on 127.0.0.1 as
separate processes (as the tests start them).

Each figure is the best of N repeats (default 3) of the whole sweep; the dask ones include shipping the
module, the FMU and the runner and each worker's one extraction, not the cluster's start. CPU: the
processor time of every process involved (this one, the nannies, the workers, a separate scheduler),
per run, split into model (the bare native loop's C-API time of the same runs), glue (the rest of the
tasks' or the serial loop's time: Python, ctypes, fmpy, the reductions) and dask (everything else)."""

import argparse
import json
import os
import pathlib
import signal
import subprocess
import sys
import tempfile
import time

import psutil
from fmpy.fmi2 import FMU2Slave

from . import engine, native, spec as specs, worker

REPO = pathlib.Path(__file__).resolve().parents[3]  # the checkout (python/srspm/sweep/bench.py)
DEFAULT = ["singularity-map.toml", "payload-mismatch.toml"]


def bare_loop(spec):
    """The loop a user of fmpy writes by hand, for the same runs."""
    inst = worker.Instance(*worker._extract(worker.sha256(spec.fmu.read_bytes()), spec.fmu.read_bytes()))
    fmu: FMU2Slave = inst.fmu
    vrs = [inst.vars[n].valueReference for n in worker.outputs_of(spec.setup())]
    n = round(spec.stop_time / spec.step)

    def sweep():
        for values in spec.runs():
            fmu.reset()
            fmu.setupExperiment(startTime=0.0, stopTime=spec.stop_time)
            inst.set({**spec.start, **values})
            fmu.enterInitializationMode()
            fmu.exitInitializationMode()
            fmu.getReal(vrs)
            for k in range(n):
                if worker.status_of(fmu.doStep, k * spec.step, spec.step) > worker.WARNING:
                    break
                fmu.getReal(vrs)

    return sweep


def bare_native(spec, lib):
    """The runner over the same runs with no metric (the outputs still read at every step): what the
    model's C API costs. Returns (sweep, [the runner's CPU time inside each sweep's runs, s])."""
    data = spec.fmu.read_bytes()
    unzipdir, md = worker._extract(worker.sha256(data), data)
    runner = native.Runner(native.load(lib), unzipdir, md, worker.fmpy_platform, worker.fmpy_extension)
    setup = spec.setup()
    plan = native.Plan({v.name: v for v in md.modelVariables}, setup, worker.outputs_of(setup), reduce=False)
    model = []

    def sweep():
        ns = 0
        for values in spec.runs():
            ns += runner.run(plan, plan.starts({**spec.start, **values}))[1].cpu_ns
        model.append(ns * 1e-9)

    return sweep, model


def cpu(pids=()):
    """CPU s of this process, its descendants (a LocalCluster's nannies and workers) and `pids`."""
    me = psutil.Process()
    total = 0.0
    for p in {me, *me.children(recursive=True), *(psutil.Process(pid) for pid in pids)}:  # each once
        try:
            t = p.cpu_times()
            total += t.user + t.system
        except psutil.NoSuchProcess:
            pass
    return total


def best(f, repeats, client=None, pids=()):
    """(wall s, CPU s, task CPU s) of f(): the least wall time of the repeats, and the CPU times of the
    repeat that took the least CPU. Task CPU: the workers' time inside their tasks (worker.stats), or,
    without a client, all of it."""

    def task_cpu():
        return sum(c["task_cpu"] for c in client.run(worker.counters).values()) if client else 0.0

    walls, cpus, tasks = [], [], []
    for _ in range(repeats):
        k0, c0, t0 = task_cpu(), cpu(pids), time.perf_counter()
        f()
        walls.append(time.perf_counter() - t0)
        cpus.append(cpu(pids) - c0)
        tasks.append(task_cpu() - k0 if client else cpus[-1])
    least = cpus.index(min(cpus))
    return min(walls), cpus[least], tasks[least]


def separate_cluster(n, directory):
    """A dask scheduler and n workers (one thread, no nanny) on 127.0.0.1 as separate processes, in a
    directory without the checkout: (scheduler file, processes)."""
    dask = pathlib.Path(sys.executable).parent / "dask"
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    scheduler_file = pathlib.Path(directory) / "scheduler.json"
    start = lambda args: subprocess.Popen(args, cwd=directory, env=env, start_new_session=True,  # noqa: E731
                                          stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    procs = [start([str(dask), "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                    "--scheduler-file", str(scheduler_file)])]
    deadline = time.monotonic() + 60
    while not scheduler_file.exists():
        if time.monotonic() > deadline:
            raise TimeoutError("no scheduler file after 60 s")
        time.sleep(0.1)
    procs += [start([str(dask), "worker", "--scheduler-file", str(scheduler_file), "--nthreads", "1", "--no-nanny",
                     "--no-dashboard", "--host", "127.0.0.1", "--local-directory", str(pathlib.Path(directory) / f"w{i}")])
              for i in range(n)]
    return scheduler_file, procs


def bench(spec, lib, repeats, workers):
    from distributed import Client, LocalCluster

    runs = len(spec.runs())
    print(f"\n{spec.path.name}: {runs} runs of {spec.stop_time} s in steps of {spec.step} s; load average "
          f"{os.getloadavg()[0]:.2f} at the start; best of {repeats}", flush=True)
    native_sweep, model = bare_native(spec, lib)
    results = [("bare fmpy loop (1 process)", best(bare_loop(spec), repeats))]
    results.append(("bare native loop (C API: the model)", best(native_sweep, repeats)))
    for runner in ("fmpy", "native"):
        results.append((f"serial engine, {runner}", best(lambda: engine.run_serial(spec, runner=runner), repeats)))
    starts = []
    for n in workers:
        t0 = time.perf_counter()
        with LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
                          silence_logs=50) as cluster, Client(cluster) as client:
            starts.append(f"local cluster of {n}: {time.perf_counter() - t0:.2f} s")
            engine.ship(client)  # the package the workers import from now on (their counters with it)
            for runner in ("native", "fmpy") if n == max(workers) else ("native",):
                chunk = engine.chunk_size(runs, n, native=runner == "native")
                results.append((f"local cluster, {n} worker{'s' if n > 1 else ''}, {runner}, {chunk} runs a task",
                                best(lambda: engine.run_on(client, spec, runner=runner), repeats, client)))
    n = max(workers)
    with tempfile.TemporaryDirectory(prefix="srspm-sweep-bench-") as directory:
        t0 = time.perf_counter()
        scheduler_file, procs = separate_cluster(n, directory)
        try:
            with Client(scheduler_file=str(scheduler_file), timeout="30s") as client:
                client.wait_for_workers(n, timeout=60)
                starts.append(f"scheduler and {n} workers as processes: {time.perf_counter() - t0:.2f} s")
                engine.ship(client)
                chunk = engine.chunk_size(runs, n, native=True)
                results.append((f"scheduler + {n} workers on 127.0.0.1, native, {chunk} runs a task",
                                best(lambda: engine.run_on(client, spec), repeats, client, [p.pid for p in procs])))
        finally:
            for p in procs:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait(timeout=10)
    print(f"  (starting {'; '.join(starts)}; load average {os.getloadavg()[0]:.2f} at the end)")
    model_ms = 1e3 * min(model) / runs
    bare_wall = results[0][1][0]
    header = (f"  {'engine':58s} {'runs/s':>7s} {'ms/run':>7s} {'vs bare fmpy':>12s} {'CPU ms/run':>10s}"
              f" {'model':>6s} {'glue':>6s} {'dask':>6s} {'CPU/model':>9s}")
    print(header)
    table = []
    for name, (wall, total, task) in results:
        model_row = model_ms
        glue = 1e3 * task / runs - model_row
        dask_ms = 1e3 * (total - task) / runs
        print(f"  {name:58s} {runs / wall:7.1f} {1e3 * wall / runs:7.2f} {bare_wall / wall:11.2f}x"
              f" {1e3 * total / runs:10.2f} {model_row:6.2f} {glue:6.2f} {dask_ms:6.2f} {1e3 * total / runs / model_ms:8.2f}x")
        table.append({"engine": name, "runs_per_s": runs / wall, "wall_ms": 1e3 * wall / runs,
                      "speedup_vs_bare_fmpy": bare_wall / wall, "cpu_ms": 1e3 * total / runs, "model_ms": model_row,
                      "glue_ms": glue, "dask_ms": dask_ms})
    print(f"  (model: the runner's thread CPU time inside the bare native loop's runs, {model_ms:.2f} ms/run; "
          "vs bare fmpy: wall-time speed-up against the bare fmpy loop)")
    return table


def main(argv=None):
    p = argparse.ArgumentParser(prog="scripts/sweep-bench", description=__doc__.split("\n\n")[0])
    p.add_argument("specs", nargs="*", default=[str(REPO / "sweeps" / s) for s in DEFAULT])
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--workers", type=int, nargs="+", default=[1, 2], metavar="N")
    p.add_argument("--fmu", metavar="PATH", help="the FMU to sweep instead of each SPEC's `fmu`")
    p.add_argument("--json", metavar="FILE", help="also write the figures as JSON")
    args = p.parse_args(argv)
    lib = native.library()
    print(f"sweep-bench: {os.cpu_count()} cores; load average {' '.join(f'{x:.2f}' for x in os.getloadavg())}; "
          f"runner {lib}")
    figures = {}
    for path in args.specs:
        figures[pathlib.Path(path).name] = bench(specs.load(path, fmu=args.fmu), lib, args.repeats, args.workers)
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(figures, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
