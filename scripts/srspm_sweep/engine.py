"""Runs a Spec: serially in this process, on a local dask.distributed cluster of processes, or on any
running dask cluster. The table is keyed by run index and sorted by it, so the same SPEC gives the
same table in every engine and worker count (wall_time aside), through the native runner or fmpy.

``runner``: "auto" (the default: the native runner where it loads, fmpy elsewhere), "native" (an
error if the runner library is not there) or "fmpy" (the reference path)."""

import contextlib
import logging
import os
import pathlib
import shutil
import sys
import tempfile
import uuid
import zipfile

import pandas as pd

from . import native, worker

PACKAGE = pathlib.Path(__file__).resolve().parent
# What a worker without the checkout imports (numpy and fmpy besides): zip name → file.
SHIPPED = {"srspm_sweep/__init__.py": PACKAGE / "__init__.py", "srspm_sweep/worker.py": PACKAGE / "worker.py",
           "srspm_sweep/native.py": PACKAGE / "native.py", "srspm_reference.py": PACKAGE.parent / "srspm_reference.py"}
RUNNERS = ("auto", "native", "fmpy")

MAX_CHUNK = 8
# A native run costs about a tenth of an fmpy one: larger tasks keep the scheduler's share small.
MAX_CHUNK_NATIVE = 32


class SweepError(RuntimeError):
    """A sweep that did not produce its table (never a single run's failure: that is a row)."""


def table(spec, rows):
    """The rows (dicts from worker.run, any order) with the run's parameters, sorted by run index."""
    by_index = {}
    for row in rows:
        if row["run"] in by_index:
            raise SweepError(f"run {row['run']} came back twice")
        by_index[row["run"]] = row
    runs = spec.runs()
    missing = sorted(set(range(len(runs))) - set(by_index))
    if missing:
        raise SweepError(f"{len(missing)} runs missing from the results, e.g. {missing[:5]}")
    records = [{"run": i, **runs[i], **{k: v for k, v in by_index[i].items() if k != "run"}} for i in range(len(runs))]
    columns = ["run", *spec.parameters, *spec.metrics, "status", "message", "t_last", "wall_time"]
    return pd.DataFrame.from_records(records, columns=columns)


def runner_for(choice):
    """The native runner's library as (sha256, bytes) for the workers, or None for the fmpy path."""
    if choice not in RUNNERS:
        raise SweepError(f"runner: one of {', '.join(RUNNERS)}, got {choice!r}")
    if choice == "fmpy":
        return None
    try:
        data = native.library().read_bytes()
    except native.RunnerError as e:
        if choice == "native":
            raise SweepError(f"runner native: {e}") from None
        print(f"sweep: the native runner is not available ({e}): running every run through fmpy", file=sys.stderr)
        return None
    return worker.sha256(data), data


def _bar(total, enabled):
    if not enabled:
        return contextlib.nullcontext(None)
    from tqdm import tqdm

    return tqdm(total=total, unit="run", file=sys.stderr, dynamic_ncols=True, disable=None)  # none off a terminal


def run_serial(spec, progress=False, runner="auto"):
    """Every run in this process, on one instance reset between runs."""
    data, lib = spec.fmu.read_bytes(), runner_for(runner)
    sha, setup = worker.sha256(data), spec.setup()
    rows, plans = [], {}
    with _bar(len(spec.runs()), progress) as bar:
        for i, values in enumerate(spec.runs()):
            rows.append(worker.run(i, values, data, sha, setup, lib, plans))
            if bar is not None:
                bar.update()
    return table(spec, rows)


def ship(client):
    """Sends the worker module (a zip of the package's shipped files) to every worker, current and
    future, so that workers without this checkout can run it; and to the scheduler, which unpickles the
    tasks, unless it runs in this process (a LocalCluster), where the package is imported already and
    re-importing it from the zip would hide the modules not shipped."""
    from distributed.diagnostics.plugin import UploadFile

    directory = tempfile.mkdtemp(prefix="srspm-sweep-ship-")
    path = os.path.join(directory, "srspm_sweep.zip")
    with zipfile.ZipFile(path, "w") as z:
        for name, source in SHIPPED.items():
            z.write(source, name)
    if getattr(getattr(client, "cluster", None), "scheduler", None) is not None:
        client.register_plugin(UploadFile(path), name=f"srspm-sweep-{uuid.uuid4().hex[:8]}")
    else:
        client.upload_file(path)
    shutil.rmtree(directory, ignore_errors=True)


def chunk_size(runs, workers, native=False):
    """Runs per task: about ten tasks per worker, at most MAX_CHUNK runs each (MAX_CHUNK_NATIVE through
    the native runner; a task costs a few ms of the scheduler's and the client's time; a lost worker
    costs its tasks' runs again)."""
    return max(1, min(MAX_CHUNK_NATIVE if native else MAX_CHUNK, -(-runs // (10 * max(1, workers)))))


def run_on(client, spec, progress=False, on_row=None, timeout=None, chunk=None, runner="auto"):
    """The runs as dask tasks of `chunk` consecutive runs each (default: chunk_size) on the client's
    cluster; rows gathered as they complete (each passed to on_row(row, client) first, if given). A
    worker lost mid-sweep costs nothing: the scheduler runs its tasks again elsewhere, and the rows are
    keyed by run index. timeout (s): for the whole sweep."""
    from distributed import as_completed

    lib = runner_for(runner)
    ship(client)
    data = spec.fmu.read_bytes()
    sha, setup = worker.sha256(data), spec.setup()
    fmu = client.scatter(data, broadcast=True, hash=False)  # one copy per worker, not one per task
    shared = [fmu]
    if lib is not None:
        shared.append(client.scatter(lib, broadcast=True, hash=False))
    token = uuid.uuid4().hex[:8]
    runs = list(enumerate(spec.runs()))
    chunk = chunk or chunk_size(len(runs), len(client.scheduler_info()["workers"]), native=lib is not None)
    futures = [
        client.submit(worker.run_many, runs[i : i + chunk], fmu, sha, setup, shared[1] if lib else None, pure=False,
                      key=f"srspm-runs-{token}-{i:06d}-{min(i + chunk, len(runs)) - 1:06d}")
        for i in range(0, len(runs), chunk)
    ]
    rows = []
    try:
        with _bar(len(runs), progress) as bar:
            for future in as_completed(futures, timeout=timeout):
                for row in future.result():
                    rows.append(row)
                    if on_row is not None:
                        on_row(row, client)
                if bar is not None:
                    bar.update(len(rows) - bar.n)
    finally:
        client.cancel(futures + shared)
    return table(spec, rows)


def run(spec, workers=None, scheduler=None, progress=False, chunk=None, runner="auto"):
    """The table of a Spec. workers = 0: serially in this process; scheduler: that cluster's workers;
    otherwise a LocalCluster of `workers` processes (default: the cores), one thread each."""
    if scheduler is None and workers == 0:
        return run_serial(spec, progress, runner)
    from distributed import Client, LocalCluster

    if scheduler is not None:
        with Client(scheduler, timeout="30s") as client:
            return run_on(client, spec, progress, chunk=chunk, runner=runner)
    n = workers or os.cpu_count() or 1
    with LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
                      silence_logs=logging.ERROR) as cluster, Client(cluster) as client:
        return run_on(client, spec, progress, chunk=chunk, runner=runner)


def write(frame, out):
    """DIR/results.parquet."""
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    path = out / "results.parquet"
    frame.to_parquet(path, index=False)
    return path
