"""Wall time of StewartPlatform.fmu under fmpy's FMU2Slave (not a test: run it and quote the figures).

    SRSPM_FMU_DIR=/work/target-py/fmu .venv/bin/python tests/python/bench_fmu.py [--runs N] [--set NAME=VALUE ...]

Prints the median wall time of one fmi2DoStep at h = 1 ms over the default 1 s run (the verified half-way
path, actuated mode, unless --set changes a parameter, e.g. --set model.formulation=2), and the median wall time of the whole 1 s run (setup, initialization, 1000 steps,
reading the outputs after each step, terminate), over N runs in one process.
"""

import argparse
import shutil
import statistics
import tempfile
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from conftest import OUTPUTS, fmu_file  # beside this file, which Python puts on the path of a script

H = 1e-3
STEPS = 1000


def one_run(fmu, vrs, step_times, settings=()):
    t0 = time.perf_counter()
    fmu.reset()
    fmu.setupExperiment(startTime=0.0)
    for v, value in settings:
        if v.type == "Integer":
            fmu.setInteger([v.valueReference], [int(value)])
        else:
            fmu.setReal([v.valueReference], [float(value)])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    t = 0.0
    for n in range(STEPS):
        s = time.perf_counter()
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=H)
        step_times.append(time.perf_counter() - s)
        t = (n + 1) * H
        fmu.getReal(vrs)
    fmu.terminate()
    return time.perf_counter() - t0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=20)
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="a start value")
    args = parser.parse_args()

    path = str(fmu_file())
    md = read_model_description(path)
    by_name = {v.name: v for v in md.modelVariables}
    settings = [(by_name[k], val) for k, val in (a.split("=", 1) for a in args.set)]
    vrs = [v.valueReference for v in md.modelVariables if v.name in OUTPUTS]
    unzipdir = tempfile.mkdtemp(prefix="srspm-bench-")
    try:
        extract(path, unzipdir)
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier)
        fmu.instantiate()
        step_times, run_times = [], []
        one_run(fmu, vrs, [], settings)  # warm-up
        for _ in range(args.runs):
            run_times.append(one_run(fmu, vrs, step_times, settings))
        fmu.freeInstance()
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)

    print(f"FMU: {path}")
    print(f"runs: {args.runs} x {STEPS} steps of h = {H * 1e3:g} ms (default 1 s half-way path, actuated)"
          + (f"; set: {', '.join(args.set)}" if args.set else ""))
    print(f"fmi2DoStep, median over {len(step_times)} steps: {statistics.median(step_times) * 1e6:.1f} us"
          f" (min {min(step_times) * 1e6:.1f} us, max {max(step_times) * 1e6:.1f} us)")
    print(f"whole 1 s run (FMU2Slave loop incl. getReal of {len(vrs)} outputs), median: "
          f"{statistics.median(run_times) * 1e3:.2f} ms (min {min(run_times) * 1e3:.2f} ms)")


if __name__ == "__main__":
    main()
