"""The pictures of a sweep (matplotlib, no display): a singularity map, or a Monte Carlo's histograms
and scatters. Which one a SPEC's `[plot]` table says; without one, none is drawn."""

import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

from .. import reference as ref  # noqa: E402

POSE_KEYS = ["x", "y", "z", "c1", "c2", "c3"]
GEOMETRY_KEYS = {"geometry.r_b": ref.Geometry.r_b, "geometry.r_t": ref.Geometry.r_t,
                 "geometry.gamma_b": ref.Geometry.gamma_b, "geometry.gamma_t": ref.Geometry.gamma_t}
OK_STATUSES = ("OK", "Warning")


def _value(spec, row, name):
    """A parameter's value in a run: swept, else fixed, else the FMU's start."""
    if row is not None and name in row:
        return float(row[name])
    return float(spec.start.get(name, spec.defaults.get(name)))


def crosses_singularity(spec, row, samples=240):
    """Whether the run's cubic path changes the sign of det J (the numpy model, independent of the
    FMU; docs/model.md, "Geometry"), or None when the SPEC changes the geometry or the path's shape."""
    needed = [*GEOMETRY_KEYS, *(f"trajectory.{end}.{k}" for end in ("start", "end") for k in POSE_KEYS)]
    if any(spec.defaults.get(name) is None for name in needed):
        return None  # not the closed loop's FMU
    for name, value in GEOMETRY_KEYS.items():
        if abs(_value(spec, row, name) - value) > 1e-12:
            return None
    start = [_value(spec, row, f"trajectory.start.{k}") for k in POSE_KEYS]
    end = [_value(spec, row, f"trajectory.end.{k}") for k in POSE_KEYS]
    geometry = ref.Geometry()
    det = [np.linalg.det(geometry.jacobian(ref.cubic_pose(start, end, t))) for t in np.linspace(0, 1, samples + 1)]
    return bool(np.any(np.sign(det[1:]) != np.sign(det[:-1])))


def describe(spec, metric):
    """"max-abs of leg[1].force … leg[6].force": a metric in words."""
    outputs, reduction = spec.metrics[metric]
    return f"{reduction} of {outputs[0] if len(outputs) == 1 else outputs[0] + ' … ' + outputs[-1]}"


def _reason(message):
    """Why a run stopped, from the FMU's message of the refused step (after "discarded:")."""
    refused = message.split("discarded:", 1)[-1]
    return next((k for k in ("stroke", "singularity") if k in refused), "other")


def singularity_map(spec, frame, out):
    x, y, value = spec.plot["x"], spec.plot["y"], spec.plot["value"]
    xs, ys = np.array(spec.grid[x]), np.array(spec.grid[y])
    grid = frame.groupby([y, x], sort=True)  # one run per cell when the grid has no other axis
    z = grid[value].max().unstack().reindex(index=ys, columns=xs).to_numpy()
    stopped = grid["status"].agg(lambda s: any(v not in OK_STATUSES for v in s)).unstack()
    stopped = stopped.reindex(index=ys, columns=xs).to_numpy(dtype=bool)
    why = grid["message"].agg(lambda m: _reason(" ".join(m))).unstack().reindex(index=ys, columns=xs).to_numpy()
    crossing = np.array([[crosses_singularity(spec, {x: xv, y: yv}) for xv in xs] for yv in ys], dtype=object)

    fig, ax = plt.subplots(figsize=(7.5, 7))
    positive = z[np.isfinite(z) & (z > 0)]
    norm = LogNorm(vmin=positive.min(), vmax=positive.max()) if positive.size else None
    mesh = ax.pcolormesh(xs, ys, z, shading="nearest", norm=norm, cmap="viridis")
    fig.colorbar(mesh, ax=ax, label=f"{value} ({describe(spec, value)})")
    yy, xx = np.meshgrid(ys, xs, indexing="ij")
    for reason, marker, label in (("stroke", ".", "run stopped at a stroke limit"),
                                  ("singularity", "x", "run stopped at a singularity"),
                                  ("other", "+", "run stopped otherwise (see the table's message)")):
        cells = stopped & (why == reason)
        if cells.any():
            ax.scatter(xx[cells], yy[cells], s=10, c="0.8", marker=marker, linewidths=0.7, label=label)
    if all(c is not None for c in crossing.flat) and crossing.shape[0] > 1 and crossing.shape[1] > 1:
        field = crossing.astype(float)
        ax.contour(xs, ys, field, levels=[0.5], colors="red", linewidths=1.5)
        hatched = ax.contourf(xs, ys, field, levels=[0.5, 1.5], colors="none", hatches=["//"])
        hatched.set_edgecolor("red")
        ax.fill([], [], facecolor="none", edgecolor="red", hatch="//", label="path crosses det J = 0 (numpy model)")
    others = {k[len("trajectory.end."):]: _value(spec, None, k) for k in ("trajectory.end.c1", "trajectory.end.c2",
                                                                         "trajectory.end.c3") if k not in (x, y)}
    if {x, y} == {"trajectory.end.c1", "trajectory.end.c2"}:
        pick = (0, 1) if x == "trajectory.end.c1" else (1, 0)
        for c, marker, label in ((ref.PAPER_END_C, "*", "the paper's end pose"),
                                 (ref.HALFWAY_END_C, "o", "the half-way pose")):
            ax.plot(c[pick[0]], c[pick[1]], marker=marker, ms=13, mfc="none", mec="orange", mew=2, ls="none",
                    label=f"{label} (c3 = {c[2]:g})")
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    fixed = ", ".join(f"{k} = {v:g}" for k, v in others.items())
    ax.set_title(f"{spec.model_name}: {value} over the end orientation" + (f"\n({fixed})" if fixed else ""))
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=2, fontsize=7)
    path = pathlib.Path(out) / "singularity-map.png"
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return [path]


def _panels(n, max_cols, height):
    """A figure of n panels in rows of at most max_cols: (figure, the n axes)."""
    cols = min(max_cols, n)
    rows = -(-n // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, height * rows), squeeze=False)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    return fig, axes.flat[:n]


def monte_carlo(spec, frame, out):
    error, mismatch = spec.plot["error"], spec.plot["mismatch"]
    ok = frame["status"].isin(OK_STATUSES)
    names = list(spec.metrics)
    fig, axes = _panels(len(names), 3, 3.4)
    for ax, name in zip(axes, names):
        ax.tick_params(axis="x", labelrotation=25)
        values = frame.loc[ok, name].to_numpy(dtype=float)
        ax.hist(values[np.isfinite(values)], bins=30, color="tab:blue")
        ax.set_xlabel(f"{name}\n({describe(spec, name)})")
        ax.set_ylabel("runs")
    fig.suptitle(f"{spec.model_name}: {ok.sum()} of {len(frame)} runs completed")
    fig.tight_layout()
    histograms = pathlib.Path(out) / "histograms.png"
    fig.savefig(histograms, dpi=130)
    plt.close(fig)

    fig, axes = _panels(len(mismatch), 4, 3.6)
    for ax, name in zip(axes, mismatch):
        ax.scatter(frame.loc[ok, name], frame.loc[ok, error], s=8, label="completed")
        if (~ok).any():
            ax.scatter(frame.loc[~ok, name], frame.loc[~ok, error], s=14, marker="x", c="red", label="stopped")
            ax.legend(fontsize=7)
        ax.set_xlabel(name)
        ax.set_ylabel(error)
    fig.suptitle(f"{spec.model_name}: {error} against the mismatch")
    fig.tight_layout()
    scatter = pathlib.Path(out) / "scatter.png"
    fig.savefig(scatter, dpi=130)
    plt.close(fig)
    return [histograms, scatter]


def draw(spec, frame, out):
    """The pictures the SPEC's [plot] asks for; returns their paths."""
    kind = spec.plot.get("kind")
    if kind == "singularity-map":
        return singularity_map(spec, frame, out)
    if kind == "monte-carlo":
        return monte_carlo(spec, frame, out)
    return []
