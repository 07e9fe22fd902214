"""The SPEC of a sweep: a TOML file read, checked against the FMU's modelDescription.xml and expanded
into its runs. The format is documented in the README ("Parameter studies").

Every error is a SpecError whose text starts with the file and the key at fault, e.g.
``sweeps/x.toml: grid."trajectory.end.c9": unknown parameter of StewartPlatform.fmu``.
"""

import difflib
import itertools
import math
import pathlib
import tomllib
from dataclasses import dataclass, field

import numpy as np
from fmpy import read_model_description

from .worker import REDUCTIONS

TOP_KEYS = ("description", "fmu", "stop_time", "step", "start", "grid", "monte_carlo", "metrics", "plot")
ROW_COLUMNS = ("run", "status", "message", "t_last", "wall_time")  # besides parameters and metrics
PLOT_KINDS = {"singularity-map": ("x", "y", "value"), "monte-carlo": ("error", "mismatch")}


class SpecError(ValueError):
    """A SPEC the sweep cannot run; the message names the file and the key."""


@dataclass
class Spec:
    path: pathlib.Path
    fmu: pathlib.Path
    stop_time: float
    step: float
    start: dict
    grid: dict  # name → list of values, in the file's order
    monte_carlo: dict  # name → ("uniform" | "normal", a, b)
    samples: int
    seed: int
    metrics: dict  # name → ([outputs], reduction)
    plot: dict
    description: str = ""
    model_name: str = ""
    defaults: dict = field(default_factory=dict)  # every parameter's start value in the FMU

    @property
    def parameters(self):
        return list(self.grid) + list(self.monte_carlo)

    def setup(self):
        """What each run needs besides its values (sent once per task; small)."""
        return {
            "start": dict(self.start),
            "stop_time": self.stop_time,
            "step": self.step,
            "metrics": {k: [list(o), r] for k, (o, r) in self.metrics.items()},
        }

    def runs(self):
        """The runs as [{parameter: value}], index = position: the grid's product (last key fastest)
        times the Monte Carlo samples, drawn in the file's order from one generator seeded by `seed`."""
        points = [dict(zip(self.grid, p)) for p in itertools.product(*self.grid.values())] or [{}]
        draws = [{}]
        if self.monte_carlo:
            rng = np.random.default_rng(self.seed)
            columns = {}
            for name, (law, a, b) in self.monte_carlo.items():
                columns[name] = rng.uniform(a, b, self.samples) if law == "uniform" else rng.normal(a, b, self.samples)
            draws = [{n: float(c[i]) for n, c in columns.items()} for i in range(self.samples)]
        return [{**p, **d} for p in points for d in draws]


def _fail(where, key, message):
    raise SpecError(f"{where}: {key}: {message}")


def _number(where, key, value):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        _fail(where, key, f"must be a finite number, got {value!r}")
    return float(value)


def _suggest(name, names):
    close = difflib.get_close_matches(name, names, n=3, cutoff=0.6)
    return f" (did you mean {', '.join(close)}?)" if close else ""


class _Checker:
    """The FMU's variables, and the checks of names and values against them."""

    def __init__(self, where, fmu):
        self.where = where
        self.fmu = fmu
        try:
            md = read_model_description(str(fmu))
        except Exception as e:  # noqa: BLE001 - any unreadable archive is the same error for the user
            _fail(where, "fmu", f"{fmu} is not a readable FMU: {e}")
        if md.fmiVersion != "2.0" or md.coSimulation is None:
            _fail(where, "fmu", f"{fmu.name} is not an FMI 2.0 Co-Simulation FMU")
        self.md = md
        self.vars = {v.name: v for v in md.modelVariables}
        self.settable = [n for n, v in self.vars.items() if v.causality in ("parameter", "input")]
        self.outputs = [n for n, v in self.vars.items() if v.causality in ("output", "local") and v.type == "Real"]

    def parameter(self, key, name):
        if name not in self.settable:
            what = "is not a parameter or input" if name in self.vars else "unknown parameter"
            _fail(self.where, key, f"{what} of {self.fmu.name}{_suggest(name, self.settable)}")
        return self.vars[name]

    def output(self, key, name):
        if not isinstance(name, str) or name not in self.outputs:
            _fail(self.where, key, f"unknown output {name!r} of {self.fmu.name}{_suggest(str(name), self.outputs)}")

    def value(self, key, name, value):
        """A start or grid value of the variable's type, inside its declared min/max."""
        v = self.vars[name]
        if v.type == "Boolean":
            if not isinstance(value, bool):
                _fail(self.where, key, f"{name} is Boolean: true or false, got {value!r}")
            return value
        if v.type not in ("Real", "Integer"):
            _fail(self.where, key, f"{name} is of type {v.type}: the sweep sets Real, Integer and Boolean")
        if v.type == "Integer" and (isinstance(value, bool) or not isinstance(value, int)):
            _fail(self.where, key, f"{name} is an Integer, got {value!r}")
        x = _number(self.where, key, value)
        self.inside(key, name, x, x)
        return int(value) if v.type != "Real" else x

    def inside(self, key, name, lo, hi):
        v = self.vars[name]
        vmin = float(v.min) if v.min is not None else -math.inf
        vmax = float(v.max) if v.max is not None else math.inf
        if lo < vmin or hi > vmax:
            _fail(self.where, key, f"bad range: {name} takes [{v.min}, {v.max}], got [{lo}, {hi}]")


def _grid_values(c, key, name, entry):
    where = c.where
    if isinstance(entry, list):
        if not entry:
            _fail(where, key, "bad range: an empty list")
        return [c.value(f"{key}[{i}]", name, x) for i, x in enumerate(entry)]
    if not isinstance(entry, dict):
        _fail(where, key, f"a list of values or {{from, to, steps}}, got {entry!r}")
    extra = set(entry) - {"from", "to", "steps"}
    missing = {"from", "to", "steps"} - set(entry)
    if extra or missing:
        _fail(where, key, f"bad range: {{from, to, steps}} expected; {'unknown ' + ', '.join(sorted(extra)) if extra else 'missing ' + ', '.join(sorted(missing))}")
    lo, hi = _number(where, f"{key}.from", entry["from"]), _number(where, f"{key}.to", entry["to"])
    steps = entry["steps"]
    if isinstance(steps, bool) or not isinstance(steps, int) or steps < 2:
        _fail(where, f"{key}.steps", f"bad range: an integer >= 2, got {steps!r}")
    if not lo < hi:
        _fail(where, key, f"bad range: from = {lo} must be less than to = {hi}")
    if c.vars[name].type != "Real":
        _fail(where, key, f"{name} is not Real: give its values as a list")
    c.inside(key, name, lo, hi)
    return [float(x) for x in np.linspace(lo, hi, steps)]


def _law(c, key, name, entry):
    where = c.where
    if c.vars[name].type != "Real":
        _fail(where, key, f"{name} is not Real: sample it on a grid (a list) instead")
    if not isinstance(entry, dict) or len(entry) != 1 or next(iter(entry)) not in ("uniform", "normal"):
        _fail(where, key, f"bad range: {{uniform = [a, b]}} or {{normal = [mu, sigma]}} expected, got {entry!r}")
    law, pair = next(iter(entry.items()))
    if not isinstance(pair, list) or len(pair) != 2:
        _fail(where, f"{key}.{law}", f"bad range: two numbers expected, got {pair!r}")
    a, b = (_number(where, f"{key}.{law}", x) for x in pair)
    if law == "uniform":
        if not a < b:
            _fail(where, f"{key}.uniform", f"bad range: a = {a} must be less than b = {b}")
        c.inside(f"{key}.uniform", name, a, b)
    elif not b > 0:
        _fail(where, f"{key}.normal", f"bad range: sigma must be > 0, got {b}")
    return (law, a, b)


def _int(where, key, value, least):
    if isinstance(value, bool) or not isinstance(value, int) or value < least:
        _fail(where, key, f"an integer >= {least}, got {value!r}")
    return value


def _table(where, raw, key):
    value = raw.get(key, {})
    if not isinstance(value, dict):
        _fail(where, key, f"a table expected, got {value!r}")
    return value


def load(path, fmu=None):
    """Reads and checks a SPEC; `fmu` overrides its `fmu` key (e.g. to sweep an FMU built elsewhere)."""
    path = pathlib.Path(path)
    where = str(path)
    try:
        raw = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise SpecError(f"{where}: no such SPEC file") from None
    except tomllib.TOMLDecodeError as e:
        raise SpecError(f"{where}: not valid TOML: {e}") from None
    for key in raw:
        if key not in TOP_KEYS:
            _fail(where, key, f"unknown key{_suggest(key, TOP_KEYS)}; the keys are {', '.join(TOP_KEYS)}")

    if fmu is None:
        if "fmu" not in raw:
            _fail(where, "fmu", "missing: the path of the FMU (relative to the SPEC file)")
        if not isinstance(raw["fmu"], str):
            _fail(where, "fmu", f"a path expected, got {raw['fmu']!r}")
        fmu = path.parent / raw["fmu"]
    fmu = pathlib.Path(fmu).resolve()
    if not fmu.is_file():
        _fail(where, "fmu", f"missing FMU: {fmu} not found (build it with scripts/build-fmu)")
    c = _Checker(where, fmu)

    for key in ("stop_time", "step"):
        if key not in raw:
            _fail(where, key, "missing")
    stop_time, step = _number(where, "stop_time", raw["stop_time"]), _number(where, "step", raw["step"])
    if stop_time <= 0:
        _fail(where, "stop_time", f"must be > 0, got {stop_time}")
    if not 0 < step <= stop_time:
        _fail(where, "step", f"must be in (0, stop_time], got {step}")
    n = round(stop_time / step)
    if abs(n * step - stop_time) > 1e-9 * stop_time:
        _fail(where, "step", f"stop_time = {stop_time} is not a whole number of steps of {step}")

    start = {}
    for name, value in _table(where, raw, "start").items():
        c.parameter(f'start."{name}"', name)
        start[name] = c.value(f'start."{name}"', name, value)

    grid = {}
    for name, entry in _table(where, raw, "grid").items():
        key = f'grid."{name}"'
        c.parameter(key, name)
        if name in start:
            _fail(where, key, "also a fixed start value: give it in one place")
        grid[name] = _grid_values(c, key, name, entry)

    mc_raw = dict(_table(where, raw, "monte_carlo"))
    samples = seed = 0
    monte_carlo = {}
    if mc_raw:
        for key in ("samples", "seed"):
            if key not in mc_raw:
                _fail(where, f"monte_carlo.{key}", "missing")
        samples = _int(where, "monte_carlo.samples", mc_raw.pop("samples"), 1)
        seed = _int(where, "monte_carlo.seed", mc_raw.pop("seed"), 0)
        for name, entry in mc_raw.items():
            key = f'monte_carlo."{name}"'
            c.parameter(key, name)
            if name in start or name in grid:
                _fail(where, key, "already fixed or on the grid: give it in one place")
            monte_carlo[name] = _law(c, key, name, entry)
        if not monte_carlo:
            _fail(where, "monte_carlo", "no parameter to sample")

    metrics = {}
    metrics_raw = _table(where, raw, "metrics")
    if not metrics_raw:
        _fail(where, "metrics", "missing: at least one {output, reduce}")
    taken = set(ROW_COLUMNS) | set(grid) | set(monte_carlo)
    for name, entry in metrics_raw.items():
        key = f"metrics.{name}"
        if name in taken:
            _fail(where, key, f"the name of a column already in the table ({', '.join(ROW_COLUMNS)} and the parameters)")
        if not isinstance(entry, dict) or set(entry) != {"output", "reduce"}:
            _fail(where, key, f"{{output = NAME, reduce = ...}} expected, got {entry!r}")
        outputs = entry["output"] if isinstance(entry["output"], list) else [entry["output"]]
        if not outputs:
            _fail(where, f"{key}.output", "an empty list")
        for i, output in enumerate(outputs):
            c.output(f"{key}.output" + (f"[{i}]" if isinstance(entry["output"], list) else ""), output)
        if entry["reduce"] not in REDUCTIONS:
            _fail(where, f"{key}.reduce", f"unknown metric {entry['reduce']!r}: one of {', '.join(REDUCTIONS)}")
        if entry["reduce"] == "final" and len(outputs) > 1:
            _fail(where, f"{key}.reduce", "final takes one output, not a list")
        metrics[name] = (outputs, entry["reduce"])

    plot = dict(_table(where, raw, "plot"))
    if plot:
        kind = plot.get("kind")
        if kind not in PLOT_KINDS:
            _fail(where, "plot.kind", f"unknown plot {kind!r}: one of {', '.join(PLOT_KINDS)}")
        for key in plot:
            if key != "kind" and key not in PLOT_KINDS[kind]:
                _fail(where, f"plot.{key}", f"unknown key for a {kind}: {', '.join(PLOT_KINDS[kind])}")
        if kind == "singularity-map":
            for key in ("x", "y"):
                if plot.get(key) not in grid:
                    _fail(where, f"plot.{key}", f"a parameter of the grid expected, got {plot.get(key)!r}")
            if plot.get("value") not in metrics:
                _fail(where, "plot.value", f"a metric expected, got {plot.get('value')!r}")
        else:
            if plot.get("error") not in metrics:
                _fail(where, "plot.error", f"a metric expected, got {plot.get('error')!r}")
            plot["mismatch"] = plot.get("mismatch", list(monte_carlo))
            for name in plot["mismatch"]:
                if name not in grid and name not in monte_carlo:
                    _fail(where, "plot.mismatch", f"a swept parameter expected, got {name!r}")

    defaults = {n: c.vars[n].start for n in c.settable}
    return Spec(path, fmu, stop_time, step, start, grid, monte_carlo, samples, seed, metrics, plot,
                description=str(raw.get("description", "")), model_name=c.md.modelName, defaults=defaults)
