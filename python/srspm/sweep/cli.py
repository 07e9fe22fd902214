"""scripts/sweep SPEC [--workers N] [--scheduler ADDRESS] [--out DIR] [--fmu PATH] [--runner R] [--no-progress]"""

import argparse
import collections
import pathlib
import shutil
import sys
import time

from . import MAX_CHUNK, RUNNERS


def parse(argv):
    p = argparse.ArgumentParser(prog="scripts/sweep", description="Runs a parameter study of an FMU on dask.")
    p.add_argument("spec", help="the SPEC (TOML; the README's \"Parameter studies\")")
    p.add_argument("--workers", type=int, default=None, metavar="N",
                   help="local worker processes (default: the cores); 0 = serially in this process")
    p.add_argument("--scheduler", metavar="ADDRESS", help="address of a running dask scheduler (e.g. tcp://127.0.0.1:8786)")
    p.add_argument("--out", metavar="DIR", help="output directory (default: results/sweep-<SPEC name>)")
    p.add_argument("--fmu", metavar="PATH", help="the FMU to sweep instead of the SPEC's `fmu`")
    p.add_argument("--chunk", type=int, default=None, metavar="K",
                   help=f"runs per dask task (default: about ten tasks per worker, at most {MAX_CHUNK})")
    p.add_argument("--runner", choices=RUNNERS, default="auto",
                   help="how a run is driven: the native runner (sweep-runner/), fmpy (the reference), or auto "
                        "(default: native where it loads, fmpy elsewhere)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--no-plots", action="store_true", help="the table only")
    args = p.parse_args(argv)
    if args.workers is not None and args.workers < 0:
        p.error(f"--workers: must be >= 0, got {args.workers}")
    if args.chunk is not None and args.chunk < 1:
        p.error(f"--chunk: must be >= 1, got {args.chunk}")
    if args.workers is not None and args.scheduler:
        p.error("--workers and --scheduler exclude each other: a scheduler's cluster has its own workers")
    return args


def main(argv=None):
    args = parse(sys.argv[1:] if argv is None else argv)
    from . import engine, plots, spec as specs  # pandas, matplotlib, fmpy: after the arguments are checked

    try:
        spec = specs.load(args.spec, fmu=args.fmu)
    except specs.SpecError as e:
        print(f"sweep: {e}", file=sys.stderr)
        return 2
    out = pathlib.Path(args.out or pathlib.Path("results") / f"sweep-{spec.path.stem}")
    n = len(spec.runs())
    engine_name = args.scheduler or ("serial" if args.workers == 0 else f"local cluster of {args.workers or 'all cores'}")
    print(f"sweep: {spec.path.name}: {n} runs of {spec.fmu.name} on {engine_name}", file=sys.stderr)
    t0 = time.perf_counter()
    try:
        frame = engine.run(spec, workers=args.workers, scheduler=args.scheduler, progress=not args.no_progress,
                           chunk=args.chunk, runner=args.runner)
    except engine.SweepError as e:
        print(f"sweep: {e}", file=sys.stderr)
        return 1
    except OSError as e:  # no scheduler at that address, or a lost connection to it
        print(f"sweep: --scheduler {args.scheduler}: {e}" if args.scheduler else f"sweep: {e}", file=sys.stderr)
        return 1
    elapsed = time.perf_counter() - t0
    path = engine.write(frame, out)
    shutil.copyfile(spec.path, out / "spec.toml")
    counts = collections.Counter(frame["status"])
    print(f"sweep: {n} runs in {elapsed:.2f} s ({n / elapsed:.1f} runs/s); status "
          + ", ".join(f"{k} {v}" for k, v in sorted(counts.items())), file=sys.stderr)
    print(f"sweep: wrote {path}", file=sys.stderr)
    if not args.no_plots:
        for picture in plots.draw(spec, frame, out):
            print(f"sweep: wrote {picture}", file=sys.stderr)
    return 0
