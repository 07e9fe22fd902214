"""Runs a Spec: serially in this process, on a local dask.distributed cluster of processes, or on any
running dask cluster. The table is keyed by run index and sorted by it, so the same SPEC gives the
same table in every engine and worker count (wall_time aside), through the native runner or fmpy.

``runner``: "auto" (the default: the native runner where it loads, fmpy elsewhere), "native" (an
error if the runner library is not there) or "fmpy" (the reference path)."""

import base64
import contextlib
import hashlib
import importlib.metadata
import io
import logging
import os
import pathlib
import sys
import uuid
import zipfile

import pandas as pd

from . import MAX_CHUNK, MAX_CHUNK_NATIVE, RUNNERS, native, worker

PACKAGE = pathlib.Path(__file__).resolve().parents[1]  # srspm/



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


def wheel():
    """The installed package as a pure-Python wheel (PEP 427): (file name, bytes). Its files are those
    of srspm/ as they are now, its METADATA the installed distribution's. Written here, not by `pip
    wheel`, which would build in the source tree and take seconds for a zip of text files."""
    try:
        dist = importlib.metadata.distribution("srspm")
    except importlib.metadata.PackageNotFoundError as e:
        raise SweepError("srspm is not installed in this Python (scripts/setup-venv sweep installs it)") from e
    info = f"srspm-{dist.version}.dist-info"
    files = {f"srspm/{p.relative_to(PACKAGE).as_posix()}": p.read_bytes() for p in sorted(PACKAGE.rglob("*.py"))}
    files[f"{info}/METADATA"] = dist.read_text("METADATA").encode()
    files[f"{info}/WHEEL"] = b"Wheel-Version: 1.0\nGenerator: srspm.sweep.engine\nRoot-Is-Purelib: true\nTag: py3-none-any\n"
    digest = lambda data: base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()  # noqa: E731
    record = [f"{name},sha256={digest(data)},{len(data)}" for name, data in files.items()] + [f"{info}/RECORD,,"]
    files[f"{info}/RECORD"] = ("\n".join(record) + "\n").encode()
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in files.items():
            z.writestr(name, data)
    return f"srspm-{dist.version}-py3-none-any.whl", out.getvalue()


def ship(client):
    """Sends the package as a wheel to every worker, current and future, so that workers without this
    checkout can run it; and to the scheduler, which unpickles the tasks, unless it runs in this process
    (a LocalCluster), where the package is imported already."""
    import cloudpickle

    from . import ship as shipping

    cloudpickle.register_pickle_by_value(shipping)  # the nodes lack srspm, so its plugins go by value
    name, data = wheel()
    tag = uuid.uuid4().hex[:8]
    if getattr(getattr(client, "cluster", None), "scheduler", None) is None:
        client.register_plugin(shipping.SchedulerWheel(name, data), name=f"srspm-wheel-scheduler-{tag}")
    client.register_plugin(shipping.WorkerWheel(name, data), name=f"srspm-wheel-{tag}")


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
