"""scripts/sweep-bench [SPEC] [--repeats N]: runs per second of a sweep (default
sweeps/singularity-map.toml) serially, on 1 and on 2 local worker processes, and a bare fmpy loop over
the same runs (one instance, fmi2Reset, the same start values, steps and outputs; no metrics, no log,
no dask): the per-run overhead of each engine is the difference of the times per run.

Each figure is the best of N repeats (default 3) of the whole sweep; the dask ones include shipping the
module and the FMU and each worker's one extraction, not the cluster's start (given apart). Beside the
wall times, the CPU time of every process involved per run: on a shared machine the wall times follow
the load, the CPU times much less."""

import argparse
import os
import pathlib
import time

from fmpy.fmi2 import FMU2Slave

from . import engine, spec as specs, worker

REPO = pathlib.Path(__file__).resolve().parents[3]  # the checkout (python/srspm/sweep/bench.py)


def bare_loop(spec):
    """The loop a user of fmpy writes by hand, for the same runs."""
    inst = worker.Instance(*worker._extract(worker.sha256(spec.fmu.read_bytes()), spec.fmu.read_bytes()))
    fmu: FMU2Slave = inst.fmu
    vrs = [inst.vars[n].valueReference for n in sorted({o for outs, _ in spec.metrics.values() for o in outs})]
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


def best(f, repeats, client=None):
    """(wall s, CPU s) of f(), each the least of the repeats. CPU: this process's (with a LocalCluster,
    the client's and the scheduler's too) plus every worker's."""

    def cpu():
        return time.process_time() + (sum(client.run(time.process_time).values()) if client else 0.0)

    walls, cpus = [], []
    for _ in range(repeats):
        c0, t0 = cpu(), time.perf_counter()
        f()
        walls.append(time.perf_counter() - t0)
        cpus.append(cpu() - c0)
    return min(walls), min(cpus)


def main(argv=None):
    p = argparse.ArgumentParser(prog="scripts/sweep-bench", description=__doc__.split("\n\n")[0])
    p.add_argument("spec", nargs="?", default=str(REPO / "sweeps" / "singularity-map.toml"))
    p.add_argument("--repeats", type=int, default=3)
    args = p.parse_args(argv)
    from distributed import Client, LocalCluster

    spec = specs.load(args.spec)
    runs = len(spec.runs())
    load = os.getloadavg()[0]
    print(f"{spec.path.name}: {runs} runs of {spec.stop_time} s in steps of {spec.step} s; "
          f"{os.cpu_count()} cores, load average {load:.2f} at the start; best of {args.repeats}")
    results = [("bare fmpy loop (1 process)", best(bare_loop(spec), args.repeats))]
    results.append(("serial engine (--workers 0)", best(lambda: engine.run_serial(spec), args.repeats)))
    for n in (1, 2):
        t0 = time.perf_counter()
        with LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
                          silence_logs=50) as cluster, Client(cluster) as client:
            start = time.perf_counter() - t0
            for chunk in (1, None):
                what = "1 run a task" if chunk else f"{engine.chunk_size(runs, n)} runs a task"
                results.append((f"local cluster, {n} worker{'s' if n > 1 else ''}, {what}",
                                best(lambda: engine.run_on(client, spec, chunk=chunk), args.repeats, client)))
        print(f"  (starting the cluster of {n}: {start:.2f} s)")
    bare_wall, bare_cpu = (x / runs for x in results[0][1])
    print(f"  {'engine':40s} {'runs/s':>7s} {'ms/run':>7s} {'overhead':>9s} {'speed-up':>9s} {'CPU ms/run':>11s} {'CPU overhead':>13s}")
    for name, (wall, cpu) in results:
        print(f"  {name:40s} {runs / wall:7.1f} {1e3 * wall / runs:7.2f} {1e3 * (wall / runs - bare_wall):9.2f}"
              f" {results[1][1][0] / wall:8.2f}x {1e3 * cpu / runs:11.2f} {1e3 * (cpu / runs - bare_cpu):13.2f}")
    print("  (ms/run: wall time per run; overhead: minus the bare loop's; speed-up: against the serial engine;\n"
          "   CPU: the processor time of every process involved, per run, which the machine's load barely changes)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
