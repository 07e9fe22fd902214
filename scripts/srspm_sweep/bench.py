"""scripts/sweep-bench [SPEC] [--repeats N]: runs per second of a sweep (default
sweeps/singularity-map.toml) serially, on 1 and on 2 local worker processes, and a bare fmpy loop over
the same runs (one instance, fmi2Reset, the same start values, steps and outputs; no metrics, no log,
no dask): the per-run overhead of each engine is the difference of the times per run.

Each figure is the best of N repeats (default 3) of the whole sweep; the dask ones include shipping the
module and the FMU and each worker's one extraction, not the cluster's start (given apart)."""

import argparse
import os
import pathlib
import time

from fmpy.fmi2 import FMU2Slave

from . import engine, spec as specs, worker

REPO = pathlib.Path(__file__).resolve().parents[2]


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


def best(f, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times)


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
            results.append((f"local cluster, {n} worker{'s' if n > 1 else ''}",
                            best(lambda: engine.run_on(client, spec), args.repeats)))
        print(f"  (starting the cluster of {n}: {start:.2f} s)")
    bare = results[0][1] / runs
    print(f"  {'engine':32s} {'runs/s':>8s} {'ms/run':>8s} {'overhead ms/run':>16s} {'speed-up':>9s}")
    for name, seconds in results:
        per = seconds / runs
        print(f"  {name:32s} {runs / seconds:8.1f} {1e3 * per:8.2f} {1e3 * (per - bare):16.2f}"
              f" {results[1][1] / seconds:8.2f}x")
    print("  (overhead: the time per run minus the bare loop's; speed-up: against the serial engine)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
