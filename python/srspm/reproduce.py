#!/usr/bin/env python3
"""Reproduces Section 5 of Anwar & Bandyopadhyay (Fig. 4) with the StewartPlatform FMU, states each of
the paper's claims beside what the reproduction measures, and adds the findings of docs/model.md,
"Findings" (the singularity on the paper's path and the growth constant of the actuated forces near it,
the minimum-norm forces on the passive joints, the verified half-way path).

Usage: scripts/reproduce [--fmu PATH] [--out DIR]   (or, once it built the FMU: .venv/bin/srspm-reproduce)

The FMU is driven through fmpy's FMU2Slave in 1 ms communication steps (srspm.fmu),
not through simulate_fmu: in the actuated mode on the paper's path the FMU answers fmi2Discard at the
singularity, and we keep the outputs up to the last good step.
"""

import argparse
import json
import os
import re
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

from .reference import (  # noqa: E402
    HALFWAY_END_C,
    HALFWAY_END_POSE,
    KP,
    KV,
    OUTPUTS,
    PAPER_END_C,
    PAPER_END_POSE,
    START_POSE,
    STATUS_NAMES,
    STEP,
    STROKE_MAX_M,
    STROKE_MIN_M,
    Geometry,
    path_check,
    rotation,
)

from .fmu import Packaged  # noqa: E402

GEOMETRY = Geometry()
PAPER_CPU_S = {1.0: 600.0, 2.0: 1200.0}  # "approximately 10 minutes ... and 20 minutes"
PAPER_TRACKING_ERROR_M = 1e-5
OFFSET_X_M = 1e-3  # initial.offset.x of the offset-decay runs

# The laws the cases use, by meaning; srspm.fmu.control_modes maps them to the FMU's
# control.mode values (docs/model.md, "Control modes": 1 actuated, 2 eq 17 as printed, 3 the
# minimum-norm F). Where the FMU lacks eq 17 as printed, its rows run the minimum-norm law instead and
# say so: both give the same motion, not the same forces.
PAPER_LAW, MIN_NORM_LAW, ACTUATED_LAW = "eq17", "min_norm", "actuated"

# name: (label, end c, t_f, law, extra FMU parameters)
CASES = {
    "fast_eq17": ("fast, eq 17", PAPER_END_C, 1.0, PAPER_LAW, {}),
    "slow_eq17": ("slow, eq 17", PAPER_END_C, 2.0, PAPER_LAW, {}),
    "fast_min_norm": ("fast, min-norm", PAPER_END_C, 1.0, MIN_NORM_LAW, {}),
    "slow_min_norm": ("slow, min-norm", PAPER_END_C, 2.0, MIN_NORM_LAW, {}),
    "fast_actuated": ("fast, actuated", PAPER_END_C, 1.0, ACTUATED_LAW, {}),
    "slow_actuated": ("slow, actuated", PAPER_END_C, 2.0, ACTUATED_LAW, {}),
    "halfway_actuated": ("half-way, actuated", HALFWAY_END_C, 1.0, ACTUATED_LAW, {}),
    # The paper explains its errors by the controller's sampled non-linear terms: the FMU's
    # control.sample_period (zero-order hold) gives that.
    "fast_eq17_sampled_1ms": ("fast, eq 17, sampled 1 ms", PAPER_END_C, 1.0, PAPER_LAW, {"control.sample_period": 1e-3}),
    "slow_eq17_sampled_1ms": ("slow, eq 17, sampled 1 ms", PAPER_END_C, 2.0, PAPER_LAW, {"control.sample_period": 1e-3}),
    "fast_eq17_sampled_10ms": ("fast, eq 17, sampled 10 ms", PAPER_END_C, 1.0, PAPER_LAW, {"control.sample_period": 1e-2}),
    "slow_eq17_sampled_10ms": ("slow, eq 17, sampled 10 ms", PAPER_END_C, 2.0, PAPER_LAW, {"control.sample_period": 1e-2}),
    # An initial offset decays as e0 (1 + ωt) e^(−ωt), ω = √kp, whatever the speed of the path.
    "fast_eq17_offset": ("fast, eq 17, offset x 1 mm", PAPER_END_C, 1.0, PAPER_LAW, {"initial.offset.x": OFFSET_X_M}),
    "slow_eq17_offset": ("slow, eq 17, offset x 1 mm", PAPER_END_C, 2.0, PAPER_LAW, {"initial.offset.x": OFFSET_X_M}),
}
# Rows of the printed table (the rest feed the comparison and the figures).
TABLE = ["fast_eq17", "fast_min_norm", "fast_actuated", "slow_eq17", "slow_min_norm", "slow_actuated",
         "halfway_actuated", "fast_eq17_sampled_1ms", "slow_eq17_sampled_1ms", "fast_eq17_sampled_10ms",
         "slow_eq17_sampled_10ms"]
FORCE_NAMES = [f"leg[{i}].force" for i in range(1, 7)]


# ---------------------------------------------------------------------------------------
# Running the FMU
# ---------------------------------------------------------------------------------------
def run(fmu, modes, end_c, tf, law, extra):
    """One co-simulation from 0 to t_f in 1 ms steps: the outputs at t = 0 and at every good step."""
    values = {
        **dict(zip(("trajectory.end.c1", "trajectory.end.c2", "trajectory.end.c3"), end_c)),
        "trajectory.duration": tf,
        "control.kp": KP,
        "control.kv": KV,
        "control.mode": modes[law] if modes[law] is not None else modes[MIN_NORM_LAW],
        **extra,
    }
    s = fmu.slave("srspm")
    wall0 = time.perf_counter()
    status = s.initialize(values, stop_time=tf)
    if status > 1:
        sys.exit(f"exitInitializationMode failed: {s.log_text()}")
    init_log = [m for st, _, m in s.messages if st != 0]
    n_init = len(s.messages)
    times, rows, status = s.run_until_stopped(tf, OUTPUTS)
    wall = time.perf_counter() - wall0
    stopped = None
    if status > 1:
        msgs = [m for st, _, m in s.messages[n_init:] if st != 0]
        stopped = {"status": STATUS_NAMES[status], "last_good_t": float(times[-1]),
                   "message": msgs[-1] if msgs else ""}
    s.close()
    out = {"t": times, **{name: rows[:, i] for i, name in enumerate(OUTPUTS)}}
    return out, {"init_log": init_log, "stopped": stopped, "wall_s": wall, "control_mode": values["control.mode"]}


# ---------------------------------------------------------------------------------------
# Measurements
# ---------------------------------------------------------------------------------------
def leg_forces(out):
    return np.column_stack([out[n] for n in FORCE_NAMES])


def growth_constant(out, t_star, points=10):
    """K = lim |F|·(t* − t) of the actuated forces approaching the crossing at t*, |F| the largest leg
    force (and, beside it, the Euclidean norm of the six): the products at the last `points` steps,
    fitted as K + a (t* − t) (a from the regular part of F), and the same fit over the last half of
    them as the convergence check."""
    t, f = out["t"], np.abs(leg_forces(out))
    d = t_star - t
    if len(t) < points or d[-1] <= 0:
        return None

    def fit(norm, n):
        a = np.column_stack([np.ones(n), d[-n:]])
        return float(np.linalg.lstsq(a, norm[-n:] * d[-n:], rcond=None)[0][0])

    f_max, f_2 = f.max(axis=1), np.linalg.norm(f, axis=1)
    k, k_half = fit(f_max, points), fit(f_max, points // 2)
    return {"growth_constant_N_s": k, "growth_constant_from_last_half_N_s": k_half,
            "growth_constant_relative_spread": abs(k - k_half) / abs(k),
            "growth_constant_euclidean_norm_N_s": fit(f_2, points),
            "growth_constant_leg": int(np.argmax(f[-1])) + 1,
            "product_at_last_step_N_s": float(f_max[-1] * d[-1]),
            "last_step_gap_s": float(d[-1]), "peak_at_last_good_step_N": float(f_max[-1])}


def decay_times(out, e0, fractions=(1e-1, 1e-2, 1e-3)):
    """The first time error.position falls below each fraction of e0."""
    e, t = out["error.position"], out["t"]
    return {f"{fr:g}": float(t[np.argmax(e < fr * e0)]) if (e < fr * e0).any() else None for fr in fractions}


def critically_damped_time(fraction, omega=np.sqrt(KP)):
    """t with (1 + ωt) e^(−ωt) = fraction (eq 22 with K_v = 2√kp, eq 23), by bisection."""
    lo, hi = 0.0, 50.0 / omega
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if (1 + omega * mid) * np.exp(-omega * mid) > fraction else (lo, mid)
    return 0.5 * (lo + hi)


def case_summary(name, out, info, check, modes):
    label, end_c, tf, law, extra = CASES[name]
    f = np.abs(leg_forces(out))
    t = out["t"]
    moving = t < tf - 1e-12
    at_tf = np.isclose(t, tf, atol=1e-9)
    mode = info["control_mode"]
    ran_law = law if modes[law] is not None else MIN_NORM_LAW
    crossings = [{"t_s": c["tau"] * tf, "path_fraction": c["path_fraction"]} for c in check["crossings"]]
    s = {
        "label": label,
        "end_c": list(map(float, end_c)),
        "t_f_s": tf,
        "law": law,
        "control_mode": mode,
        "law_run": ran_law,
        "parameters": extra,
        "completed": info["stopped"] is None,
        "stopped": info["stopped"],
        "simulated_until_s": float(t[-1]),
        "start_force_max_N": float(f[0].max()),
        "peak_force_during_motion_N": {f"leg{i + 1}": float(f[moving, i].max()) for i in range(6)},
        "peak_force_during_motion_max_N": float(f[moving].max()),
        "holding_force_at_t_f_max_N": float(f[at_tf].max()) if at_tf.any() else None,
        "max_error_position_m": float(out["error.position"].max()),
        "max_error_orientation_rad": float(out["error.orientation"].max()),
        "max_error_p1_x_m": float(np.abs(out["error.p1_x"]).max()),
        "max_effort_passive": float(out["effort.passive"].max()),
        "max_constraint_residual": float(out["constraint.residual"].max()),
        "singularity": {
            "fmu_init_log": info["init_log"],
            "numpy_det_sign_changes": crossings,
            "numpy_max_cond_J_on_path": float(check["cond"].max()),
            "fmu_max_jacobian_condition_simulated": float(out["jacobian.condition"].max()),
        },
        "wall_time_s": info["wall_s"],
    }
    if law == ACTUATED_LAW and info["stopped"] is not None and crossings:
        s["growth"] = growth_constant(out, crossings[0]["t_s"])
        m = re.search(r"singularity at t = ([0-9.]+) s", info["stopped"]["message"])
        s["growth"]["fmu_located_crossing_s"] = float(m.group(1)) if m else None
        s["growth"]["numpy_crossing_s"] = crossings[0]["t_s"]
    return s


# ---------------------------------------------------------------------------------------
# Figures
# ---------------------------------------------------------------------------------------
COLORS = {"fast": "tab:red", "slow": "tab:blue", "halfway": "tab:green"}
B_PTS, A_PTS = GEOMETRY.b, GEOMETRY.a


def fig4(runs, summary, same_law, path):
    fig = plt.figure(figsize=(14, 13))
    gs = fig.add_gridspec(4, 2, height_ratios=[1, 0.13, 1, 0.13], hspace=0.35, wspace=0.32,
                          left=0.07, right=0.93, top=0.93, bottom=0.02)
    ax_a, ax_b = fig.add_subplot(gs[0, 0]), fig.add_subplot(gs[0, 1])
    ax_c, ax_d = fig.add_subplot(gs[2, 0]), fig.add_subplot(gs[2, 1])
    leg_ab = fig.add_subplot(gs[1, :])
    leg_c, leg_d = fig.add_subplot(gs[3, 0]), fig.add_subplot(gs[3, 1])
    for la in (leg_ab, leg_c, leg_d):
        la.axis("off")
    paper_label = "min-norm (this FMU has no eq 17 as printed)" if same_law else "eq 17 as printed"
    for ax, leg in ((ax_a, 1), (ax_b, 4)):
        values = []
        for speed in ("fast", "slow"):
            col = COLORS[speed]
            o = runs[f"{speed}_eq17"]
            values.append(o[f"leg[{leg}].force"])
            ax.plot(o["t"], o[f"leg[{leg}].force"], color=col, lw=1.6, label=f"{speed}, {paper_label}")
            if not same_law:
                o = runs[f"{speed}_min_norm"]
                ax.plot(o["t"], o[f"leg[{leg}].force"], color=col, lw=1.0, ls="-.", label=f"{speed}, min-norm F")
            o = runs[f"{speed}_actuated"]
            values.append(o[f"leg[{leg}].force"])
            ax.plot(o["t"], o[f"leg[{leg}].force"], color=col, lw=1.6, ls="--", label=f"{speed}, actuated")
            if summary[f"{speed}_actuated"]["stopped"] is not None:
                ax.plot(o["t"][-1], o[f"leg[{leg}].force"][-1], "x", color=col, ms=10, mew=2.5,
                        label=f"{speed}, actuated: fmi2Discard after t = {o['t'][-1]:.3f} s")
            for c in summary[f"{speed}_eq17"]["singularity"]["numpy_det_sign_changes"]:
                ax.axvline(c["t_s"], color=col, lw=0.8, ls=":")
        ax.set_yscale("symlog", linthresh=1e3, linscale=0.6)
        v = np.concatenate(values)
        top = 10 ** np.ceil(np.log10(np.abs(v).max() * 1.5))
        lo, hi = (0, top) if v.min() >= 0 else (-top, 0) if v.max() <= 0 else (-top, top)
        ax.set_ylim(lo, hi)
        decades = [10.0**k for k in range(3, int(round(np.log10(top))) + 1)]
        ax.set_yticks(sorted({0.0} | {d for d in decades if d <= hi} | {-d for d in decades if -d >= lo}))
        ax.set_xlabel("time t (s)")
        ax.set_ylabel(f"force in leg {leg} (N; symlog: linear within ±1000 N)")
        ax.grid(True, which="both", alpha=0.3)
        if leg == 1:
            h, lab = ax.get_legend_handles_labels()
            leg_ab.legend(h, lab, fontsize=8.5, loc="center", ncol=3,
                          title="(a) and (b): lines (dotted verticals: det J = 0 on the planned path, numpy)",
                          title_fontsize=8.5)
        ins = ax.inset_axes([0.07, 0.56, 0.25, 0.32] if v.min() >= 0 else [0.07, 0.62, 0.25, 0.28])
        for speed in ("fast", "slow"):
            for key, ls in ((f"{speed}_eq17", "-"), (f"{speed}_min_norm", "-.")):
                if ls == "-." and same_law:
                    continue
                o = runs[key]
                ins.plot(o["t"], o[f"leg[{leg}].force"], color=COLORS[speed], lw=1.2, ls=ls)
        ins.set_title(f"{paper_label}{'' if same_law else ' / min-norm'}, linear (N)", fontsize=7)
        ins.tick_params(labelsize=7)
        ins.grid(True, alpha=0.3)
    ax_a.set_title("(a) Force in the first leg")
    ax_b.set_title("(b) Force in the fourth leg")

    floor = 1e-16
    for speed in ("fast", "slow"):
        col = COLORS[speed]
        for key, ls, what in ((f"{speed}_eq17_sampled_1ms", "-", "sampled 1 ms"),
                              (f"{speed}_eq17_sampled_10ms", "--", "sampled 10 ms"),
                              (f"{speed}_eq17_offset", ":", f"continuous, offset x {OFFSET_X_M * 1e3:g} mm")):
            o = runs[key]
            ax_c.semilogy(o["t"], np.maximum(o["error.position"], floor), color=col, lw=1.4, ls=ls,
                          label=f"{speed}, {what}")
    ax_c.set_ylim(1e-12, 1e-2)
    ax_c.set_xlabel("time t (s)")
    ax_c.set_ylabel("Cartesian distance |p − p_ref| (m, log)")
    ax_c.set_title("(c) Tracking error (Cartesian distance). With continuous control and no offset it is 0\n"
                   "(the path only rotates); an offset decays at the same rate fast and slow", fontsize=9.5)
    h, lab = ax_c.get_legend_handles_labels()
    leg_c.legend(h, lab, fontsize=8, loc="center", ncol=2)
    ax_c.grid(True, which="both", alpha=0.3)

    for speed in ("fast", "slow"):
        for key, ls, what in ((f"{speed}_eq17_sampled_1ms", "-", "controller sampled every 1 ms"),
                              (f"{speed}_eq17_sampled_10ms", "--", "controller sampled every 10 ms")):
            o = runs[key]
            ax_d.plot(o["t"], o["error.p1_x"], color=COLORS[speed], lw=1.4, ls=ls, label=f"{speed}, {what}")
        o = runs[f"{speed}_eq17"]
        ax_d.plot(o["t"], o["error.p1_x"], color=COLORS[speed], lw=1.0, ls=":",
                  label=f"{speed}, continuous control (|e| ≤ {np.abs(o['error.p1_x']).max():.1e} m)")
    ax_d.set_yscale("symlog", linthresh=1e-10, linscale=0.5)
    for sign in (1, -1):
        ax_d.axhline(sign * PAPER_TRACKING_ERROR_M, color="gray", ls="--", lw=0.8)
    ax_d.text(1.55, 1.3e-5, "±1e-5 m (paper)", fontsize=8, color="gray")
    ax_d.set_xlabel("time t (s)")
    ax_d.set_ylabel("x error of point p₁ (m; symlog, linear within ±1e-10 m)")
    ax_d.set_title("(d) Error in the x coordinate of point p₁\n(the paper reports tracking errors of order 1e-5 m)")
    h, lab = ax_d.get_legend_handles_labels()
    leg_d.legend(h, lab, fontsize=8, loc="center", ncol=1)
    ax_d.grid(True, which="both", alpha=0.3)
    fig.suptitle("Fig. 4 reproduced: paper's path c = (0.2056, 0.3408, 0.5760) → (0.4, 0.6, 0.9), p fixed, "
                 "kp = 2000, kv = 2√kp, 1 ms communication step", fontsize=11, y=0.985)
    fig.savefig(path, dpi=130)
    plt.close(fig)


def singularity_fig(checks, runs, path):
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(10, 8.5), sharex=True)
    for key, label, col in (("paper", "paper's path (end c = 0.4, 0.6, 0.9)", COLORS["fast"]),
                            ("halfway", "half-way path (end c = 0.3028, 0.4704, 0.7380)", COLORS["halfway"])):
        ch = checks[key]
        ax1.plot(ch["tau"], ch["det"], color=col, lw=1.8, label=f"det J, numpy, {label}")
        ax2.semilogy(ch["tau"], ch["cond"], color=col, lw=1.8, label=f"cond J, numpy, {label}")
        for c in ch["crossings"]:
            for ax in (ax1, ax2):
                ax.axvline(c["tau"], color=col, ls=":", lw=1.2)
            ax1.plot([c["tau"]], [0.0], "o", color=col, ms=7)
            ax1.annotate(f"det J = 0 at τ = {c['tau']:.4f}\n(t = {c['tau']:.3f} s fast, {2 * c['tau']:.3f} s slow;\n"
                         f"{100 * c['path_fraction']:.2f} % of the path)",
                         xy=(c["tau"], 0), xytext=(0.45, 0.55), textcoords="axes fraction",
                         arrowprops=dict(arrowstyle="->", color=col), fontsize=9, color=col)
    styles = {"fast_eq17": ("k", 5, 1.0), "slow_eq17": ("tab:purple", 9, 2.0), "halfway_actuated": ("tab:olive", 5, 1.0)}
    for name, (col, every, tf) in styles.items():
        o = runs[name]
        tau = o["t"] / tf
        m = tau <= 1.0
        ax2.plot(tau[m][::every], o["jacobian.condition"][m][::every], ls="none", marker=".", ms=3, color=col,
                 label=f"FMU output jacobian.condition, {CASES[name][0]} run (τ = t / t_f)")
    ax1.axhline(0, color="gray", lw=0.8)
    ax1.set_ylabel("det J (6×6 leg Jacobian, m³)")
    ax1.set_title("Singularity check along the cubic path: J rows [uᵢ, (R aᵢ) × uᵢ], numpy "
                  "(docs/model.md, \"Findings\")")
    ax1.legend(fontsize=8, loc="lower right")
    ax1.grid(True, alpha=0.3)
    ax2.axhline(100, color="gray", lw=0.8, ls="--")
    ax2.text(0.01, 115, "cond J = 100", fontsize=8, color="gray")
    ax2.set_ylabel("cond J (2-norm, log)")
    ax2.set_xlabel("normalised time τ = t / t_f (the pose moves by 3τ² − 2τ³ of the way)")
    ax2.legend(fontsize=8, loc="upper left")
    ax2.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def motion_fig(run_out, path, n_frames=5):
    fig = plt.figure(figsize=(16, 8))
    t = run_out["t"]
    idx = np.linspace(0, len(t) - 1, n_frames).round().astype(int)
    cmap = plt.get_cmap("viridis")
    for view in (0, 1):
        ax = fig.add_subplot(1, 2, view + 1, projection="3d")
        if view == 0:
            base = np.vstack([B_PTS, B_PTS[:1]])
            ax.add_collection3d(Poly3DCollection([B_PTS], facecolor="lightgray", edgecolor="k", alpha=0.5))
            ax.plot(base[:, 0], base[:, 1], base[:, 2], "k-", lw=2, label="base hexagon (z = 0)")
            for i, (x, y, z) in enumerate(B_PTS):
                ax.text(x, y, z - 0.08, f"b{i + 1}", fontsize=8)
        for j, k in enumerate(idx):
            col = cmap(j / max(1, n_frames - 1))
            pose = np.array([run_out[n][k] for n in ("pose.x", "pose.y", "pose.z", "pose.c1", "pose.c2", "pose.c3")])
            p, c = pose[:3], pose[3:]
            top = GEOMETRY.tops(pose)
            ax.add_collection3d(Poly3DCollection([top], facecolor=col, edgecolor=col, alpha=0.12))
            loop = np.vstack([top, top[:1]])
            ax.plot(loop[:, 0], loop[:, 1], loop[:, 2], "-", color=col, lw=2, label=f"platform at t = {t[k]:.2f} s")
            for i in range(6):
                # in the close-up, only the top 0.25 m of each leg (mplot3d does not clip)
                lo = B_PTS[i] if view == 0 else top[i] - 0.25 * (top[i] - B_PTS[i]) / np.linalg.norm(top[i] - B_PTS[i])
                ax.plot([lo[0], top[i, 0]], [lo[1], top[i, 1]], [lo[2], top[i, 2]], "-", color=col, lw=1.0, alpha=0.8)
                # the drawing must agree with the FMU's own leg lengths
                l_fmu = run_out[f"leg[{i + 1}].length"][k]
                assert abs(np.linalg.norm(top[i] - B_PTS[i]) - l_fmu) < 1e-6, "leg length mismatch vs FMU"
            if j in (0, n_frames - 1):
                for i in range(6):
                    ax.text(*top[i], f" p{i + 1}", fontsize=8, color=col)
            ex = p + rotation(c) @ np.array([0.45, 0, 0])  # the platform's x axis, to show the rotation
            ax.plot([p[0], ex[0]], [p[1], ex[1]], [p[2], ex[2]], "-", color=col, lw=3.5)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_zlabel("z (m)")
        if view == 0:
            ax.set_xlim(-1, 1)
            ax.set_ylim(-0.6, 1.4)
            ax.set_zlim(0, 2.0)
            ax.view_init(elev=18, azim=-60)
            ax.set_title("whole mechanism (legs drawn b_i → p + R a_i)", fontsize=10)
            ax.legend(fontsize=8, loc="upper left")
        else:
            ax.set_xlim(-0.3, 1.0)
            ax.set_ylim(0.05, 1.35)
            ax.set_zlim(1.05, 2.35)
            ax.view_init(elev=55, azim=-100)
            ax.set_title("close-up on the platform (top 0.25 m of the legs; thick stroke = platform x axis)", fontsize=10)
        ax.set_box_aspect((1, 1, 1))
    fig.suptitle("Half-way path (actuated mode, t_f = 1 s) at 5 instants: p fixed at (0.352, 0.704, 1.704) m; "
                 "c from (0.2056, 0.3408, 0.5760) to (0.3028, 0.4704, 0.7380), a rotation of ~16°", fontsize=11)
    fig.subplots_adjust(left=0.02, right=0.98, bottom=0.03, top=0.88, wspace=0.08)
    fig.savefig(path, dpi=120)
    plt.close(fig)


# ---------------------------------------------------------------------------------------
# Printing
# ---------------------------------------------------------------------------------------
def status_text(s):
    if s["completed"]:
        return "completed"
    return f"{s['stopped']['status']} after t = {s['stopped']['last_good_t']:.3f} s (singularity)"


def table(summary, same_law):
    """The Markdown table of the README, from the measured summary."""
    lines = ["| case | control.mode | wall time | paper's CPU time | max p1_x error | peak leg force, t < t_f "
             "| leg force at t_f | K (N·s) | status |",
             "|---|---|---|---|---|---|---|---|---|"]
    for name in TABLE:
        if same_law and "min_norm" in name:
            continue
        s = summary[name]
        label = s["label"] if not (same_law and s["law"] == PAPER_LAW) else s["label"].replace("eq 17", "min-norm")
        sampled = "control.sample_period" in s["parameters"]
        hold = s["holding_force_at_t_f_max_N"]
        hold = f"{hold:.1f} N" if hold is not None and not sampled else "-"
        growth = s.get("growth")
        k = f"{growth['growth_constant_N_s']:.0f} (leg {growth['growth_constant_leg']})" if growth else "-"
        peak = "K / (t* − t)" if growth else f"{s['peak_force_during_motion_max_N']:.1f} N"
        cpu = f"{PAPER_CPU_S[s['t_f_s']]:.0f} s" if not name.startswith("halfway") else "-"
        lines.append(f"| {label} | {s['control_mode']} | {s['wall_time_s']:.3f} s | {cpu} "
                     f"| {s['max_error_p1_x_m']:.1e} m | {peak} | {hold} | {k} "
                     f"| {status_text(s)} |")
    return "\n".join(lines)


def comparison(summary, checks, same_law):
    """The paper's claims, each with what this reproduction measures."""
    S = summary
    fs, ss = S["fast_eq17_sampled_1ms"], S["slow_eq17_sampled_1ms"]
    f10, s10 = S["fast_eq17_sampled_10ms"], S["slow_eq17_sampled_10ms"]
    fe, se = S["fast_eq17"], S["slow_eq17"]
    out = []
    w = out.append
    w("The paper's claims (Sec. 5) and this reproduction")
    if same_law:
        w("  (this FMU has no eq 17 as printed: its 'eq 17' rows run the minimum-norm law, control.mode = 2)")
    w("1. 'the tracking errors as well as the actuator efforts are higher for the fast motion than the slow'")
    w(f"   - error floor, controller sampled every 1 ms: fast {fs['max_error_p1_x_m']:.2e} m, slow "
      f"{ss['max_error_p1_x_m']:.2e} m (p1_x): {'agrees' if fs['max_error_p1_x_m'] > ss['max_error_p1_x_m'] else 'differs'}")
    w(f"   - continuous control: fast {fe['max_error_p1_x_m']:.1e} m, slow {se['max_error_p1_x_m']:.1e} m: both at the "
      "integrator's tolerance; without sampling the speed makes no difference")
    w(f"   - start forces, paper's law (max |leg force| at t = 0): fast {fe['start_force_max_N']:.1f} N, slow "
      f"{se['start_force_max_N']:.1f} N: {'agrees' if fe['start_force_max_N'] > se['start_force_max_N'] else 'differs'}")
    fa, sa = S["fast_actuated"], S["slow_actuated"]
    w(f"   - start forces, actuated mode: fast {fa['start_force_max_N']:.1f} N, slow {sa['start_force_max_N']:.1f} N: "
      f"{'agrees' if fa['start_force_max_N'] > sa['start_force_max_N'] else 'differs (slow is higher)'}")
    w(f"   - peak leg force during the motion (t < t_f): fast {fe['peak_force_during_motion_max_N']:.1f} N, slow "
      f"{se['peak_force_during_motion_max_N']:.1f} N: "
      f"{'agrees' if fe['peak_force_during_motion_max_N'] > se['peak_force_during_motion_max_N'] else 'differs (slow is higher)'}")
    w(f"   - holding force at t_f (the path's acceleration drops to zero): fast {fe['holding_force_at_t_f_max_N']:.1f} N, "
      f"slow {se['holding_force_at_t_f_max_N']:.1f} N: statics, the same pose")
    fo, so = S["fast_eq17_offset"], S["slow_eq17_offset"]
    w("2. 'the errors are brought down faster when in slow motion than the fast'")
    w(f"   - an initial offset initial.offset.x = {OFFSET_X_M * 1e3:g} mm, continuous control: |p − p_ref| falls below")
    for fr in fo["decay_times_s"]:
        w(f"     {float(fr):g}·e0 at t = {fo['decay_times_s'][fr]:.3f} s fast, {so['decay_times_s'][fr]:.3f} s slow "
          f"(e0 (1 + ωt) e^(−ωt), ω = √kp: {critically_damped_time(float(fr)):.3f} s)")
    w("     differs: the decay rate is set by kp and kv (eq 22), the same at both speeds;")
    w(f"   - only the floor left by sampling differs (1 ms: {fs['max_error_p1_x_m']:.2e} m fast, "
      f"{ss['max_error_p1_x_m']:.2e} m slow)")
    w("3. 'tracking error of the order of 1e-5 m'")
    w(f"   - controller sampled every 1 ms: {fs['max_error_p1_x_m']:.2e} m fast, {ss['max_error_p1_x_m']:.2e} m slow")
    w(f"   - controller sampled every 10 ms: {f10['max_error_p1_x_m']:.2e} m fast, {s10['max_error_p1_x_m']:.2e} m slow")
    w(f"   - continuous control: {fe['max_error_p1_x_m']:.1e} m: the paper's figure is that of a controller sampled "
      "at about 10 ms")
    w("4. CPU time 10 min (fast) and 20 min (slow)")
    w(f"   - wall time here: {fe['wall_time_s']:.3f} s fast, {se['wall_time_s']:.3f} s slow, through fmpy at 1 ms steps "
      f"({600 / fe['wall_time_s']:.0f}× and {1200 / se['wall_time_s']:.0f}× faster)")
    w("5. the path is taken as non-singular")
    for c in checks["paper"]["crossings"]:
        w(f"   - differs: det J changes sign at {100 * c['path_fraction']:.2f} % of the path (τ = {c['tau']:.6f}; "
          f"t = {c['tau']:.6f} s fast, {2 * c['tau']:.6f} s slow)")
    for speed in ("fast", "slow"):
        g = S[f"{speed}_actuated"].get("growth")
        if g:
            w(f"   - {speed}, actuated: the largest leg force (leg {g['growth_constant_leg']}) grows as K/|t − t*|, "
              f"K = {g['growth_constant_N_s']:.1f} N·s (fit over the last 10 ms; "
              f"{g['growth_constant_from_last_half_N_s']:.1f} over the last 5; |f|₂: "
              f"{g['growth_constant_euclidean_norm_N_s']:.1f} N·s; FMU's located t* = "
              f"{g['fmu_located_crossing_s']:.6f} s); the peak at the last good step, {g['peak_at_last_good_step_N']:.3g} N, "
              f"is K over a gap of {g['last_step_gap_s'] * 1e3:.3f} ms")
    if not same_law:
        w("6. eq 17 as printed against the minimum-norm F, fast: peak leg force "
          f"{fe['peak_force_during_motion_max_N']:.1f} N against {S['fast_min_norm']['peak_force_during_motion_max_N']:.1f} N, "
          f"passive effort {fe['max_effort_passive']:.1f} against {S['fast_min_norm']['max_effort_passive']:.1f}")
    lengths = np.concatenate([checks["paper"]["lengths"].ravel(), checks["halfway"]["lengths"].ravel()])
    inside = STROKE_MIN_M <= lengths.min() and lengths.max() <= STROKE_MAX_M
    w(f"Leg lengths along the paths: {lengths.min():.4f} to {lengths.max():.4f} m, "
      f"{'inside' if inside else 'OUTSIDE'} the stroke limits "
      f"{STROKE_MIN_M} to {STROKE_MAX_M} m (docs/model.md, \"Stroke limits\")")
    return "\n".join(out)


# ---------------------------------------------------------------------------------------
DEFAULT_FMU = "target/fmu/StewartPlatform.fmu"


def parse(argv=None):
    """The arguments; scripts/reproduce calls this before it builds anything, so that a bad one costs no
    build. `fmu` is None for the default FMU, which scripts/reproduce builds."""
    ap = argparse.ArgumentParser(prog="scripts/reproduce", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", metavar="PATH", help=f"the FMU to reproduce with (default: {DEFAULT_FMU}, "
                    "which scripts/reproduce builds first)")
    ap.add_argument("--out", metavar="DIR", default="results", help="where the figures and tables go (default: results)")
    return ap.parse_args(argv)


def main(argv=None):
    args = parse(argv)
    args.fmu = args.fmu or DEFAULT_FMU
    if not os.path.isfile(args.fmu):
        sys.exit(f"no FMU at {args.fmu}: scripts/reproduce builds it (or scripts/build-fmu)")
    os.makedirs(args.out, exist_ok=True)
    total0 = time.perf_counter()

    checks = {"paper": path_check(GEOMETRY, START_POSE, PAPER_END_POSE),
              "halfway": path_check(GEOMETRY, START_POSE, HALFWAY_END_POSE)}
    fmu = Packaged(args.fmu)
    modes = fmu.control_modes()
    same_law = modes[PAPER_LAW] is None
    runs, summary = {}, {}
    try:
        for name, (_, end_c, tf, law, extra) in CASES.items():
            if same_law and law == MIN_NORM_LAW:
                continue  # the same run as the eq 17 row
            out, info = run(fmu, modes, end_c, tf, law, extra)
            runs[name] = out
            ck = checks["halfway" if name.startswith("halfway") else "paper"]
            summary[name] = case_summary(name, out, info, ck, modes)
        if same_law:
            for speed in ("fast", "slow"):
                runs[f"{speed}_min_norm"] = runs[f"{speed}_eq17"]
                summary[f"{speed}_min_norm"] = {**summary[f"{speed}_eq17"], "law": MIN_NORM_LAW}
    finally:
        fmu.close()
    for name in ("fast_eq17_offset", "slow_eq17_offset"):
        summary[name]["decay_times_s"] = decay_times(runs[name], OFFSET_X_M)

    fig4(runs, summary, same_law, os.path.join(args.out, "fig4.png"))
    singularity_fig(checks, runs, os.path.join(args.out, "singularity.png"))
    motion_fig(runs["halfway_actuated"], os.path.join(args.out, "motion.png"))

    growth = {name: summary[name]["growth"] for name in ("fast_actuated", "slow_actuated") if summary[name].get("growth")}
    md_table = table(summary, same_law)
    summary_all = {
        "cases": summary,
        "growth_constant_N_s": {name: g["growth_constant_N_s"] for name, g in growth.items()},
        "control_modes": modes,
        "eq17_as_printed_in_fmu": not same_law,
        "settings": {"communication_step_s": STEP, "kp": KP, "kv": KV, "start_pose": list(START_POSE),
                     "fmu": os.path.abspath(args.fmu)},
        "paper": {"cpu_time_s": {"fast": 600.0, "slow": 1200.0}, "tracking_error_m": PAPER_TRACKING_ERROR_M},
        "numpy_path_check": {k: {"crossings": c["crossings"], "max_cond_J": float(c["cond"].max()),
                                 "leg_length_range_m": [float(c["lengths"].min()), float(c["lengths"].max())]}
                             for k, c in checks.items()},
        "total_wall_time_s": time.perf_counter() - total0,
    }
    with open(os.path.join(args.out, "summary.json"), "w") as f:
        json.dump(summary_all, f, indent=2)
    with open(os.path.join(args.out, "table.md"), "w") as f:
        f.write(md_table + "\n")

    print("\nPaper (Anwar & Bandyopadhyay, Sec. 5) vs this reproduction (StewartPlatform FMU, fmpy, 1 ms steps)\n")
    print(md_table)
    print()
    print(comparison(summary, checks, same_law))
    print(f"\nwrote {args.out}/fig4.png, singularity.png, motion.png, summary.json, table.md "
          f"(total {summary_all['total_wall_time_s']:.1f} s)")


if __name__ == "__main__":
    main()
