"""scripts/sweep (issues 15, 28): the dask engines against an independent serial loop, a worker killed
mid-sweep, the native runner against the fmpy path, and the SPEC's errors. About 30 s: one local
cluster, one scheduler with two workers.

The reference is a plain loop here: a fresh fmpy instance per run (no fmi2Reset), stepped at the
communication points k h, each metric reduced by numpy. Every engine must give its table bit for bit,
through the native runner (the default where it loads) and through fmpy.
"""

import importlib.util
import json
import os
import pathlib
import signal
import subprocess
import sys
import sysconfig
import time

import dask
import numpy as np
import pandas as pd
import pytest
from conftest import REPO, Slave, fmu_file, status_of
from fmpy import extract, read_model_description

from srspm.sweep import engine, worker
from srspm.sweep import spec as specs

# The venv's `dask` command without the checkout: site-packages on the path but not its .pth files (-S),
# so not the editable install of srspm either; a node that runs a sweep receives srspm as a wheel.
DASK = [sys.executable, "-S", "-c", f"import sys; sys.path.append({sysconfig.get_paths()['purelib']!r}); "
        "sys.argv[0] = 'dask'; from dask.__main__ import main; main()"]
SPEC = """
fmu = "{fmu}"
stop_time = 1.0
step = 0.001

[start]
"trajectory.end.c3" = 0.9

[grid]
"trajectory.end.c1" = [0.3, 0.4]
"platform.Izz" = [3.4494, 10.0]   # 10: inside its range but over Ixx + Iyy, refused at initialization (an Error row)

[monte_carlo]
samples = 5
seed = 15
"trajectory.end.c2" = {{ uniform = [0.35, 0.65] }}

[metrics]
max_cond = {{ output = "jacobian.condition", reduce = "max" }}
t_max_cond = {{ output = "jacobian.condition", reduce = "time-of-max" }}
min_margin = {{ output = "stroke.margin", reduce = "min" }}
force = {{ output = "leg[1].force", reduce = "max-abs" }}
peak_force = {{ output = ["leg[1].force", "leg[2].force", "leg[3].force", "leg[4].force", "leg[5].force", "leg[6].force"], reduce = "max-abs" }}
t_peak_error = {{ output = ["error.position", "error.orientation"], reduce = "time-of-max" }}
c1 = {{ output = "pose.c1", reduce = "final" }}

[plot]
kind = "monte-carlo"
error = "max_cond"
"""
REDUCE = {"max": np.max, "min": np.min, "final": lambda v: v[-1, 0], "max-abs": lambda v: np.max(np.abs(v))}


def write_spec(directory, fmu=None, old="", new=""):
    """SPEC (one text replaced) in directory/spec.toml."""
    text = SPEC.format(fmu=fmu or fmu_file().as_posix())
    assert old in text
    path = pathlib.Path(directory) / "spec.toml"
    path.write_text(text.replace(old, new) if old else text)
    return path


@pytest.fixture(scope="module")
def spec(tmp_path_factory):
    return specs.load(write_spec(tmp_path_factory.mktemp("spec")))


@pytest.fixture(scope="module")
def reference(spec, tmp_path_factory):
    """The serial loop: one fresh instance per run, metrics by numpy."""
    unzipdir = str(tmp_path_factory.mktemp("unzip"))
    extract(str(spec.fmu), unzipdir)
    md = read_model_description(str(spec.fmu))
    variables = {v.name: v for v in md.modelVariables}
    n = round(spec.stop_time / spec.step)
    rows = []
    for i, values in enumerate(spec.runs()):
        s = Slave(unzipdir, md, variables)
        row = {"run": i, **values}
        status = s.initialize({**spec.start, **values}, stop_time=spec.stop_time)
        times, samples, t_last = [], [], float("nan")  # samples: [{metric: its outputs' values}]
        get = lambda: {m: s.get(outputs) for m, (outputs, _) in spec.metrics.items()}  # noqa: E731
        if status <= 1:
            times, samples = [0.0], [get()]
            for k in range(n):
                status = max(status, status_of(s.fmu.doStep, k * spec.step, spec.step))
                if status > 1:
                    break
                times.append((k + 1) * spec.step)
                samples.append(get())
            t_last = times[-1]
        for name, (_, reduction) in spec.metrics.items():
            v = np.array([sample[name] for sample in samples])
            if not len(v):
                row[name] = float("nan")
            elif reduction == "time-of-max":
                row[name] = times[int(np.argmax(v.max(axis=1)))]
            else:
                row[name] = float(REDUCE[reduction](v))
        row["status"] = worker.STATUS_NAMES[status]
        row["message"] = s.log_text(1)
        row["t_last"] = t_last
        s.close()
        rows.append(row)
    return pd.DataFrame(rows)


def same_table(frame, reference):
    """Every column of the reference, bit for bit (NaN = NaN), and the messages as the FMU logged them."""
    assert list(frame["run"]) == list(range(len(reference)))
    for column in reference.columns:
        if column == "message":
            want = [m.replace("\n", "; ")[: worker.MESSAGE_LIMIT] for m in reference[column]]
            assert list(frame[column]) == want
            continue
        a, b = frame[column].to_numpy(), reference[column].to_numpy()
        if a.dtype.kind == "f":
            assert np.array_equal(a, b.astype(float), equal_nan=True), (column, a, b)
        else:
            assert list(a) == list(b), column


def test_the_runs_are_the_grid_times_the_seeded_samples(spec):
    runs = spec.runs()
    assert len(runs) == 20
    draws = np.random.default_rng(15).uniform(0.35, 0.65, 5)
    assert [r["trajectory.end.c2"] for r in runs[:5]] == list(draws)
    assert [(r["trajectory.end.c1"], r["platform.Izz"]) for r in runs[::5]] == [
        (0.3, 3.4494), (0.3, 10.0), (0.4, 3.4494), (0.4, 10.0)]


def test_the_reference_loop_has_every_kind_of_row(reference):
    """The sweep covers completed runs, a singularity's Discard and an initialization's Error."""
    counts = reference["status"].value_counts()
    assert counts["Error"] == 10 and counts.get("Discard", 0) >= 1 and counts.get("OK", 0) + counts.get("Warning", 0) >= 1
    assert all("platform.Izz" in m for m in reference.loc[reference["status"] == "Error", "message"])
    assert all("singularity" in m or "stroke" in m for m in reference.loc[reference["status"] == "Discard", "message"])


def bits(frame):
    """Every column but wall_time; floats as their bits (any NaN as one value)."""
    out = {}
    for column in frame.columns.drop("wall_time"):
        a = frame[column].to_numpy()
        if a.dtype.kind == "f":
            a = np.where(np.isnan(a), np.nan, a).view(np.int64)
        out[column] = list(a)
    return out


@pytest.mark.parametrize("runner", ["native", "fmpy"])
def test_serial_engine_equals_the_loop(spec, reference, runner):
    before = dict(worker.stats)
    same_table(engine.run(spec, workers=0, runner=runner), reference)
    other = "fmpy" if runner == "native" else "native"
    assert worker.stats[runner] - before[runner] == len(reference) and worker.stats[other] == before[other]


def test_the_native_runner_gives_the_fmpy_paths_bits(tmp_path, variables):
    """The shipped studies (the singularity map's runs at every 4th c1 and c2, stopped by singularities
    and the stroke; the payload study's first 12 runs): both paths, every column bit for bit (zeros'
    signs too)."""
    studies = [("singularity-map.toml", lambda s: setattr(s, "grid", {k: v[::4] for k, v in s.grid.items()}))]
    if "control.payload_known" in variables:
        studies.append(("payload-mismatch.toml", lambda s: setattr(s, "samples", 12)))
    for name, cut in studies:
        spec = specs.load(REPO / "sweeps" / name, fmu=fmu_file())
        cut(spec)
        native_frame = engine.run(spec, workers=0, runner="native")
        fmpy_frame = engine.run(spec, workers=0, runner="fmpy")
        assert len(native_frame) in (16, 12) and bits(native_frame) == bits(fmpy_frame), name
        if name == "singularity-map.toml":
            assert {"OK", "Discard"} <= set(native_frame["status"]), list(native_frame["status"])


def test_a_missing_runner_falls_back_to_fmpy_or_is_named(spec, reference, monkeypatch, capsys):
    monkeypatch.setenv("SRSPM_SWEEP_RUNNER", "/nonexistent/libsrspm_sweep_runner.so")
    with pytest.raises(engine.SweepError, match="runner native: SRSPM_SWEEP_RUNNER: /nonexistent/"):
        engine.run(spec, workers=0, runner="native")
    before = worker.stats["fmpy"]
    same_table(engine.run(spec, workers=0), reference)  # auto: every run through fmpy, and says so
    assert worker.stats["fmpy"] - before == len(reference)
    assert "the native runner is not available" in capsys.readouterr().err


def test_a_worker_where_the_runner_does_not_load_runs_fmpy(spec, reference):
    """A runner library this worker cannot load (another platform's build): its runs go through fmpy."""
    data = spec.fmu.read_bytes()
    not_a_library = (worker.sha256(b"not a library"), b"not a library")
    before = worker.stats["fmpy"]
    rows = worker.run_many(list(enumerate(spec.runs())), data, worker.sha256(data), spec.setup(), not_a_library)
    same_table(engine.table(spec, rows), reference)
    assert worker.stats["fmpy"] - before == len(reference)
    assert "the runner does not load here" in worker.stats["refused"]


def test_local_cluster_of_two_processes_equals_the_loop(spec, reference):
    """In tasks of 3 runs, through the native runner, then through fmpy; the kill test below has one run
    a task (the default for 20 runs on 2 workers)."""
    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        frames, counts = {}, {}
        for runner in ("native", "fmpy"):
            frames[runner] = engine.run_on(client, spec, timeout=120, chunk=3, runner=runner)  # 7 tasks
            counts[runner] = client.run(worker.counters)
    for runner in ("native", "fmpy"):
        same_table(frames[runner], reference)
        assert frames[runner]["wall_time"].gt(0).all()
    # Each worker process extracted once and instantiated once per path; every later run began with fmi2Reset.
    native, both = counts["native"].values(), counts["fmpy"].values()
    assert len(native) == 2 and sum(c["native"] for c in native) == len(reference) and not any(c["fmpy"] for c in native)
    assert all(c["extractions"] <= 1 and c["instantiations"] == c["extractions"] for c in native)
    assert sum(c["instantiations"] + c["resets"] for c in native) == len(reference)
    assert sum(c["fmpy"] for c in both) == len(reference)
    assert sum(c["instantiations"] + c["resets"] for c in both) == 2 * len(reference)


def test_the_shipped_wheel_installs_and_holds_the_package(tmp_path):
    """pip accepts engine.wheel() as a wheel (name, version and RECORD checked), and what it installs is
    srspm/ as it is in the checkout, file for file."""
    name, data = engine.wheel()
    path = tmp_path / name
    path.write_bytes(data)
    target = tmp_path / "site"
    pip = subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--no-index",
                          "--target", str(target), str(path)], capture_output=True, text=True, timeout=120)
    assert pip.returncode == 0, pip.stderr
    package = REPO / "python" / "srspm"
    mine = sorted(p.relative_to(package).as_posix() for p in package.rglob("*.py"))
    theirs = sorted(p.relative_to(target / "srspm").as_posix() for p in (target / "srspm").rglob("*.py"))
    assert theirs == mine
    assert all((target / "srspm" / f).read_bytes() == (package / f).read_bytes() for f in mine)


class Processes:
    """Processes started by a test, killed (the whole session) whatever happens."""

    def __init__(self):
        self.procs = []

    def start(self, args, **kwargs):
        p = subprocess.Popen(args, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT, **kwargs)
        self.procs.append(p)
        return p

    def close(self):
        for p in self.procs:
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGKILL)
            p.wait(timeout=10)


@pytest.fixture
def processes():
    procs = Processes()
    yield procs
    procs.close()


def wait_for(condition, what, timeout=60):
    deadline = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > deadline:
            raise TimeoutError(f"{what} after {timeout} s")
        time.sleep(0.1)


def test_scheduler_and_two_workers_lose_nothing_when_one_is_killed(spec, reference, processes, tmp_path):
    """A scheduler and two workers as separate processes on 127.0.0.1, in a directory without the
    checkout and without it on their path; one worker is killed (SIGKILL) while it runs a task."""
    from distributed import Client

    scheduler_file = tmp_path / "scheduler.json"
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    common = dict(cwd=tmp_path, env=env)
    processes.start([*DASK, "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                     "--scheduler-file", str(scheduler_file)], **common)
    wait_for(scheduler_file.exists, "no scheduler file")
    workers = [processes.start([*DASK, "worker", "--scheduler-file", str(scheduler_file), "--nthreads", "1",
                                "--no-nanny", "--no-dashboard", "--host", "127.0.0.1",
                                "--local-directory", str(tmp_path / f"w{i}")], **common)
               for i in range(2)]
    killed = {}

    def kill_one(row, client):
        if killed or len(rows_seen) < 4:
            rows_seen.append(row["run"])
            return
        busy = [address for address, tasks in client.processing().items() if tasks]
        victim = busy[0] if busy else next(iter(client.scheduler_info()["workers"]))
        pid = client.run(os.getpid, workers=[victim])[victim]
        os.kill(pid, signal.SIGKILL)
        killed.update(address=victim, pid=pid, busy=bool(busy), done=len(rows_seen))

    rows_seen = []
    # A result still on the killed worker is recomputed; a gather already started towards it retries its
    # connection until this timeout (30 s by default) before the scheduler's news of the loss arrives.
    with dask.config.set({"distributed.comm.timeouts.connect": "4s"}), \
            Client(scheduler_file=str(scheduler_file), timeout="30s") as client:
        client.wait_for_workers(2, timeout=60)
        assert set(client.run(importlib.util.find_spec, "srspm").values()) == {None}  # no checkout there
        assert client.run_on_scheduler(importlib.util.find_spec, "srspm") is None
        frame = engine.run_on(client, spec, on_row=kill_one, timeout=120)  # the native runner
        alive = list(client.scheduler_info()["workers"])
        survivor = client.run(worker.counters)
    assert killed and killed["busy"], f"no worker was killed while it ran a task: {killed}"
    print(f"killed {killed['address']} (pid {killed['pid']}) after {killed['done']} rows, while it ran a task")
    assert killed["pid"] in {w.pid for w in workers if w.poll() is not None}
    assert killed["address"] not in alive and len(alive) == 1
    assert [(c["native"] > 0, c["fmpy"]) for c in survivor.values()] == [(True, 0)]
    same_table(frame, reference)  # every row, exactly once, the same bits
    assert frame["run"].is_unique

    # The CLI's --scheduler, on the surviving worker.
    address = json.loads(scheduler_file.read_text())["address"]
    cli = subprocess.run([str(REPO / "scripts" / "sweep"), str(spec.path), "--scheduler", address, "--no-plots",
                          "--out", str(tmp_path / "out")], capture_output=True, text=True, timeout=120)
    assert cli.returncode == 0, cli.stderr
    same_table(pd.read_parquet(tmp_path / "out" / "results.parquet"), reference)


# ---------------------------------------------------------------- the SPEC's errors

BAD = {
    "unknown parameter": ('"trajectory.end.c1" = [0.3, 0.4]', '"trajectory.end.c9" = [0.3, 0.4]',
                          'grid."trajectory.end.c9": unknown parameter of StewartPlatform.fmu (did you mean'),
    "output as parameter": ('"trajectory.end.c3" = 0.9', '"pose.x" = 0.9',
                            'start."pose.x": is not a parameter or input'),
    "outside the declared range": ('"platform.Izz" = [3.4494, 10.0]', '"platform.Izz" = [3.4494, -1.0]',
                                   'grid."platform.Izz"[1]: bad range: platform.Izz takes [1e-12, 1000000.0], got [-1.0, -1.0]'),
    "bad grid range": ('"trajectory.end.c1" = [0.3, 0.4]', '"trajectory.end.c1" = { from = 0.4, to = 0.3, steps = 3 }',
                       'grid."trajectory.end.c1": bad range: from = 0.4 must be less than to = 0.3'),
    "bad steps": ('"trajectory.end.c1" = [0.3, 0.4]', '"trajectory.end.c1" = { from = 0.3, to = 0.4, steps = 1 }',
                  'grid."trajectory.end.c1".steps: bad range: an integer >= 2, got 1'),
    "bad uniform": ("uniform = [0.35, 0.65]", "uniform = [0.65, 0.35]",
                    'monte_carlo."trajectory.end.c2".uniform: bad range: a = 0.65 must be less than b = 0.35'),
    "bad normal": ("uniform = [0.35, 0.65]", "normal = [0.5, -0.1]",
                   'monte_carlo."trajectory.end.c2".normal: bad range: sigma must be > 0, got -0.1'),
    "unknown law": ("uniform = [0.35, 0.65]", "lognormal = [0.35, 0.65]",
                    'monte_carlo."trajectory.end.c2": bad range: {uniform = [a, b]} or {normal = [mu, sigma]}'),
    "unknown metric": ('reduce = "final"', 'reduce = "mean"',
                       "metrics.c1.reduce: unknown metric 'mean': one of max, min, final, max-abs, time-of-max"),
    "unknown output": ('output = "pose.c1"', 'output = "pose.c7"',
                       "metrics.c1.output: unknown output 'pose.c7' of StewartPlatform.fmu (did you mean pose.c"),
    "unknown output in a list": ('"leg[6].force"]', '"leg[7].force"]',
                                 "metrics.peak_force.output[5]: unknown output 'leg[7].force'"),
    "final of a list": ('"leg[6].force"], reduce = "max-abs"', '"leg[6].force"], reduce = "final"',
                        "metrics.peak_force.reduce: final takes one output, not a list"),
    "missing seed": ("seed = 15", "", "monte_carlo.seed: missing"),
    "unknown key": ("stop_time = 1.0", "stop_time = 1.0\nstoptime = 2.0", "stoptime: unknown key (did you mean stop_time"),
    "steps": ("step = 0.001", "step = 0.003", "step: stop_time = 1.0 is not a whole number of steps of 0.003"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_a_bad_spec_names_its_key(case, tmp_path):
    old, new, message = BAD[case]
    path = write_spec(tmp_path, old=old, new=new)
    with pytest.raises(specs.SpecError) as e:
        specs.load(path)
    assert str(e.value).startswith(f"{path}: ")
    assert message in str(e.value)


def test_a_missing_fmu_is_named_and_the_cli_exits_2(tmp_path):
    missing = tmp_path / "NoSuch.fmu"
    path = write_spec(tmp_path, fmu=missing.as_posix())
    with pytest.raises(specs.SpecError, match=rf"{path}: fmu: missing FMU: {missing} not found"):
        specs.load(path)
    cli = subprocess.run([str(REPO / "scripts" / "sweep"), str(path), "--out", str(tmp_path / "out")],
                         capture_output=True, text=True, timeout=60)
    assert cli.returncode == 2
    assert f"fmu: missing FMU: {missing} not found" in cli.stderr
    assert not (tmp_path / "out").exists()


def test_the_singularity_map_agrees_with_the_numpy_path_check(tmp_path):
    """On a 5 x 5 subgrid of sweeps/singularity-map.toml: a run the FMU stops at a singularity has a
    planned path on which the numpy model (independent of the FMU) finds det J changing sign, and a
    run that reaches the end has none."""
    from srspm.sweep import plots

    spec = specs.load(REPO / "sweeps" / "singularity-map.toml", fmu=fmu_file())
    spec.grid = {k: v[::3] for k, v in spec.grid.items()}
    frame = engine.run(spec, workers=0)
    assert len(frame) == 25
    crossing = [plots.crosses_singularity(spec, r) for r in frame.to_dict("records")]
    reached = (frame["t_last"] == spec.stop_time).to_list()
    at_singularity = [s == "Discard" and plots._reason(m) == "singularity" for s, m in zip(frame["status"], frame["message"])]
    assert any(reached) and any(at_singularity)
    assert all(c for c, s in zip(crossing, at_singularity) if s)
    assert not any(c for c, r in zip(crossing, reached) if r)
    assert [p.name for p in plots.draw(spec, frame, tmp_path)] == ["singularity-map.png"]


def test_the_cli_writes_the_table_and_the_spec(reference, tmp_path):
    path = write_spec(tmp_path)
    out = tmp_path / "out"
    cli = subprocess.run([str(REPO / "scripts" / "sweep"), str(path), "--workers", "0", "--out", str(out)],
                         capture_output=True, text=True, timeout=120)
    assert cli.returncode == 0, cli.stderr
    assert "20 runs in" in cli.stderr and f"wrote {out / 'results.parquet'}" in cli.stderr
    frame = pd.read_parquet(out / "results.parquet")
    assert list(frame.columns) == ["run", "trajectory.end.c1", "platform.Izz", "trajectory.end.c2", *reference.columns[4:-3],
                                   "status", "message", "t_last", "wall_time"]
    same_table(frame, reference)
    assert (out / "spec.toml").read_text() == path.read_text()
    for picture in ("histograms.png", "scatter.png"):
        assert (out / picture).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", picture


def test_payload_mismatch_spec_and_a_linear_error(tmp_path, variables):
    """sweeps/payload-mismatch.toml is valid against the FMU; on a grid (Booleans too) of payload mass
    and control.payload_known, a known payload is tracked exactly and an unknown one's error is linear
    in its mass (a small disturbance of the PD loop: twice the mass, twice the error)."""
    if "control.payload_known" not in variables:
        pytest.skip("this StewartPlatform.fmu has no payload")
    shipped = specs.load(REPO / "sweeps" / "payload-mismatch.toml", fmu=fmu_file())
    assert len(shipped.runs()) == 200 and shipped.start["control.payload_known"] is False
    text = (REPO / "sweeps" / "payload-mismatch.toml").read_text()
    text = text[: text.index("[monte_carlo]")] + (
        '[grid]\n"payload.mass" = [5.0, 10.0]\n"payload.com.x" = [0.1]\n'
        '[metrics]\nmax_position_error = { output = "error.position", reduce = "max" }\n')
    text = text.replace('"control.payload_known" = false\n', "").replace("[grid]", '[grid]\n"control.payload_known" = [true, false]')
    path = tmp_path / "payload.toml"
    path.write_text(text)
    frame = engine.run(specs.load(path, fmu=fmu_file()), workers=0)
    assert list(frame["status"]) == ["OK"] * 4, list(frame["message"])
    known, unknown = frame[frame["control.payload_known"]], frame[~frame["control.payload_known"]]
    assert known["max_position_error"].max() < 1e-8
    small, large = unknown["max_position_error"]
    assert small > 1e-5 and large / small == pytest.approx(2.0, rel=0.05)
