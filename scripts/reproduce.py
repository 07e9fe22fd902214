#!/usr/bin/env python3
"""Reproduces Section 5 of Anwar & Bandyopadhyay (Fig. 4) with the StewartPlatform FMU,
plus the two findings of REFERENCE.md (the singularity on the paper's path, and the
minimum-norm forces on the passive joints), and compares the speed with the paper.

Usage: .venv/bin/python scripts/reproduce.py [--fmu target/fmu/StewartPlatform.fmu] [--out results/]

The FMU is driven through fmpy's FMU2Slave in a loop of 1 ms communication steps, not
through simulate_fmu: in the actuated mode on the paper's path the FMU answers fmi2Discard
at the singularity, and we keep the outputs up to the last good step.
"""

import argparse
import json
import os
import shutil
import sys
import tempfile
import time
from ctypes import byref

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import calloc, extract, free, read_model_description  # noqa: E402
from fmpy.fmi1 import FMICallException  # noqa: E402
from fmpy.fmi2 import (  # noqa: E402
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

try:
    from fmpy.logging import addLoggerProxy
except ImportError:  # older fmpy: messages arrive unformatted, which is fine for this FMU
    addLoggerProxy = None

# ---------------------------------------------------------------------------------------
# The paper's cases (Section 5) and the reference data (REFERENCE.md)
# ---------------------------------------------------------------------------------------
STEP = 1e-3  # communication step, s
KP = 2000.0
KV = 2.0 * np.sqrt(KP)
START_P = np.array([0.3520, 0.7040, 1.7040])
START_C = np.array([0.2056, 0.3408, 0.5760])
PAPER_END_C = np.array([0.4, 0.6, 0.9])
HALFWAY_END_C = np.array([0.3028, 0.4704, 0.7380])
R_B, R_T, GAMMA_B, GAMMA_T = 1.0, 0.5803, 0.2985, 0.6573
PAPER_CPU_S = {"fast": 600.0, "slow": 1200.0}  # "approximately 10 minutes ... and 20 minutes"
PAPER_TRACKING_ERROR_M = 1e-5

MODE_ACTUATED, MODE_PAPER = 1, 2

CASES = [
    # name, label, end c, t_f, control.mode[, control.sample_period (s); default 0 = continuous]
    ("fast_paper", "fast (t_f = 1 s), paper mode", PAPER_END_C, 1.0, MODE_PAPER),
    ("fast_actuated", "fast (t_f = 1 s), actuated mode", PAPER_END_C, 1.0, MODE_ACTUATED),
    ("slow_paper", "slow (t_f = 2 s), paper mode", PAPER_END_C, 2.0, MODE_PAPER),
    ("slow_actuated", "slow (t_f = 2 s), actuated mode", PAPER_END_C, 2.0, MODE_ACTUATED),
    ("halfway_actuated", "half-way path (t_f = 1 s), actuated mode", HALFWAY_END_C, 1.0, MODE_ACTUATED),
    # Extra: the paper explains its errors by the controller's sampled non-linear terms. The FMU's
    # control.sample_period (zero-order hold) gives that; 1 ms = the communication step.
    ("fast_paper_sampled", "fast, paper mode, controller sampled every 1 ms", PAPER_END_C, 1.0, MODE_PAPER, 1e-3),
    ("slow_paper_sampled", "slow, paper mode, controller sampled every 1 ms", PAPER_END_C, 2.0, MODE_PAPER, 1e-3),
]

OUTPUTS = (
    ["pose.x", "pose.y", "pose.z", "pose.c1", "pose.c2", "pose.c3"]
    + ["reference.c1", "reference.c2", "reference.c3"]
    + [f"leg[{i}].length" for i in range(1, 7)]
    + [f"leg[{i}].force" for i in range(1, 7)]
    + ["error.position", "error.orientation", "error.p1_x", "effort.passive"]
    + ["jacobian.condition", "constraint.residual"]
)
STATUS = ["OK", "WARNING", "DISCARD", "ERROR", "FATAL", "PENDING"]


# ---------------------------------------------------------------------------------------
# Running the FMU
# ---------------------------------------------------------------------------------------
class Fmu:
    def __init__(self, path):
        self.path = path
        self.md = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.dir = extract(path, unzipdir=tempfile.mkdtemp(prefix="srspm-"))
        self.log = []

        def logger(_env, _name, status, category, message):
            self.log.append(
                {
                    "status": STATUS[status] if 0 <= status < len(STATUS) else str(status),
                    "category": category.decode(errors="replace"),
                    "message": message.decode(errors="replace"),
                }
            )

        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(logger)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        if addLoggerProxy is not None:
            addLoggerProxy(byref(cb))
        self.callbacks = cb
        self._logger = logger  # keep the ctypes callback alive

    def close(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def run(self, end_c, tf, mode, sample_period=0.0, stop_time=None):
        """One co-simulation from 0 to stop_time (default t_f) in 1 ms steps.
        Returns the outputs at every good communication point (t = 0 included)."""
        stop_time = tf if stop_time is None else stop_time
        self.log.clear()
        vr = self.vr
        s = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName="srspm",
        )
        wall0 = time.perf_counter()
        s.instantiate(callbacks=self.callbacks, loggingOn=True)
        s.setupExperiment(startTime=0.0, stopTime=stop_time)
        s.enterInitializationMode()
        reals = {
            "trajectory.end.c1": end_c[0],
            "trajectory.end.c2": end_c[1],
            "trajectory.end.c3": end_c[2],
            "trajectory.duration": tf,
            "control.kp": KP,
            "control.kv": KV,
            "control.sample_period": sample_period,
        }
        s.setReal([vr[k] for k in reals], list(reals.values()))
        s.setInteger([vr["control.mode"]], [mode])
        s.exitInitializationMode()
        init_log = list(self.log)
        refs = [vr[n] for n in OUTPUTS]
        n = int(round(stop_time / STEP))
        rows = [[0.0] + list(s.getReal(refs))]
        stopped = None
        for k in range(n):
            t = k * STEP
            try:
                s.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)
            except FMICallException as e:
                msgs = [m["message"] for m in self.log[len(init_log):] if m["status"] != "OK"]
                stopped = {
                    "status": STATUS[e.status] if 0 <= e.status < len(STATUS) else str(e.status),
                    "discarded_step_from_t": t,
                    "discarded_step_to_t": t + STEP,
                    "last_good_t": rows[-1][0],
                    "message": msgs[-1] if msgs else str(e),
                }
                break
            rows.append([(k + 1) * STEP] + list(s.getReal(refs)))
        try:
            s.terminate()
        except FMICallException:
            pass  # after a Discard the instance may refuse; we free it anyway
        s.freeInstance()
        wall = time.perf_counter() - wall0
        data = np.array(rows)
        out = {"t": data[:, 0]}
        for i, name in enumerate(OUTPUTS):
            out[name] = data[:, i + 1]
        return out, {"init_log": init_log, "log": list(self.log), "stopped": stopped, "wall_s": wall}


# ---------------------------------------------------------------------------------------
# Independent numpy check of the singularity (REFERENCE.md)
# ---------------------------------------------------------------------------------------
def ring(r, g):
    ang = np.deg2rad([60, 60, 180, 180, 300, 300]) + np.array([-g, g, -g, g, -g, g])
    return np.stack([r * np.cos(ang), r * np.sin(ang), np.zeros(6)], axis=1)


B_PTS = ring(R_B, GAMMA_B)
A_PTS = ring(R_T, GAMMA_T)


def rot(c):
    c = np.asarray(c, float)
    cc = c @ c
    cx = np.array([[0, -c[2], c[1]], [c[2], 0, -c[0]], [-c[1], c[0], 0]])
    return ((1 - cc) * np.eye(3) + 2 * np.outer(c, c) + 2 * cx) / (1 + cc)


def cubic(tau):
    tau = np.clip(tau, 0.0, 1.0)
    return 3 * tau**2 - 2 * tau**3


def jacobian(p, c):
    R = rot(c)
    ra = A_PTS @ R.T
    legs = p + ra - B_PTS
    u = legs / np.linalg.norm(legs, axis=1, keepdims=True)
    return np.hstack([u, np.cross(ra, u)])


def path_check(end_c, n=20001):
    """det J and cond J along the cubic path, as functions of the path fraction s in [0, 1]
    (s = time fraction tau; the pose is start + cubic(tau) (end - start))."""
    tau = np.linspace(0.0, 1.0, n)
    det = np.empty(n)
    cond = np.empty(n)
    for k, tk in enumerate(tau):
        c = START_C + cubic(tk) * (end_c - START_C)
        J = jacobian(START_P, c)
        det[k] = np.linalg.det(J)
        cond[k] = np.linalg.cond(J)
    crossings = []
    for k in np.nonzero(np.sign(det[1:]) != np.sign(det[:-1]))[0]:
        lo, hi = tau[k], tau[k + 1]  # bisection on det along tau
        f = lambda x: np.linalg.det(jacobian(START_P, START_C + cubic(x) * (end_c - START_C)))  # noqa: E731
        flo = f(lo)
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            fm = f(mid)
            if np.sign(fm) == np.sign(flo):
                lo, flo = mid, fm
            else:
                hi = mid
        tc = 0.5 * (lo + hi)
        crossings.append({"tau": tc, "path_fraction": float(cubic(tc))})
    return {"tau": tau, "det": det, "cond": cond, "crossings": crossings}


# ---------------------------------------------------------------------------------------
# Summary
# ---------------------------------------------------------------------------------------
def case_summary(name, label, end_c, tf, mode, out, info, check):
    forces = np.stack([out[f"leg[{i}].force"] for i in range(1, 7)])
    peak = np.abs(forces).max(axis=1)
    warn = [m["message"] for m in info["init_log"] if m["status"] != "OK"]
    sim_time = float(out["t"][-1])
    # The paper's CPU time is for the whole path; we compare like with like only for full runs
    cross = [
        {"t_s": c["tau"] * tf, "path_fraction": c["path_fraction"], "tau": c["tau"]} for c in check["crossings"]
    ]
    return {
        "label": label,
        "end_c": list(map(float, end_c)),
        "t_f_s": tf,
        "control_mode": {1: "actuated", 2: "paper (min-norm)"}[mode],
        "completed": info["stopped"] is None,
        "stopped": info["stopped"],
        "simulated_until_s": sim_time,
        "peak_abs_leg_force_N": {f"leg{i + 1}": float(peak[i]) for i in range(6)},
        "peak_abs_leg_force_max_N": float(peak.max()),
        "max_error_position_m": float(np.abs(out["error.position"]).max()),
        "max_error_orientation_rad": float(np.abs(out["error.orientation"]).max()),
        "max_error_p1_x_m": float(np.abs(out["error.p1_x"]).max()),
        "max_effort_passive": float(np.abs(out["effort.passive"]).max()),
        "max_constraint_residual": float(np.abs(out["constraint.residual"]).max()),
        "singularity": {
            "fmu_init_log": warn,
            "numpy_det_sign_changes": cross,
            "numpy_max_cond_J_on_path": float(check["cond"].max()),
            "numpy_min_abs_det_J_on_path": float(np.abs(check["det"]).min()),
            "fmu_max_jacobian_condition_simulated": float(out["jacobian.condition"].max()),
        },
        "wall_time_s": info["wall_s"],
        "wall_time_per_simulated_s": info["wall_s"] / sim_time if sim_time > 0 else None,
    }


# ---------------------------------------------------------------------------------------
# Figures
# ---------------------------------------------------------------------------------------
COLORS = {"fast": "tab:red", "slow": "tab:blue", "halfway": "tab:green"}


def fig4(runs, summary, path):
    fig = plt.figure(figsize=(14, 13))
    gs = fig.add_gridspec(4, 2, height_ratios=[1, 0.13, 1, 0.13], hspace=0.35, wspace=0.32,
                          left=0.07, right=0.93, top=0.93, bottom=0.02)
    ax_a, ax_b = fig.add_subplot(gs[0, 0]), fig.add_subplot(gs[0, 1])
    ax_c, ax_d = fig.add_subplot(gs[2, 0]), fig.add_subplot(gs[2, 1])
    leg_ab = fig.add_subplot(gs[1, :])
    leg_c, leg_d = fig.add_subplot(gs[3, 0]), fig.add_subplot(gs[3, 1])
    for la in (leg_ab, leg_c, leg_d):
        la.axis("off")
    for ax, leg in ((ax_a, 1), (ax_b, 4)):
        values = []
        for speed in ("fast", "slow"):
            col = COLORS[speed]
            o = runs[f"{speed}_paper"]
            values.append(o[f"leg[{leg}].force"])
            ax.plot(o["t"], o[f"leg[{leg}].force"], color=col, lw=1.6, label=f"{speed}, paper mode (min-norm)")
            o = runs[f"{speed}_actuated"]
            values.append(o[f"leg[{leg}].force"])
            ax.plot(o["t"], o[f"leg[{leg}].force"], color=col, lw=1.6, ls="--", label=f"{speed}, actuated mode")
            st = summary[f"{speed}_actuated"]["stopped"]
            if st is not None:
                ax.plot(o["t"][-1], o[f"leg[{leg}].force"][-1], "x", color=col, ms=10, mew=2.5,
                        label=f"{speed}, actuated: fmi2Discard after t = {o['t'][-1]:.3f} s")
            for c in summary[f"{speed}_paper"]["singularity"]["numpy_det_sign_changes"]:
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
        # linear zoom on the paper-mode forces, which are small and close for fast and slow
        ins = ax.inset_axes([0.07, 0.56, 0.25, 0.32] if v.min() >= 0 else [0.07, 0.62, 0.25, 0.28])
        for speed in ("fast", "slow"):
            o = runs[f"{speed}_paper"]
            ins.plot(o["t"], o[f"leg[{leg}].force"], color=COLORS[speed], lw=1.2)
        ins.set_title("paper mode, linear (N)", fontsize=7.5)
        ins.tick_params(labelsize=7)
        ins.grid(True, alpha=0.3)
    ax_a.set_title("(a) Force in the first leg")
    ax_b.set_title("(b) Force in the fourth leg")

    # (c) tracking error: the position error (left, m) and the orientation error (right, rad)
    ax_c2 = ax_c.twinx()
    floor = 1e-16
    for speed in ("fast", "slow"):
        col = COLORS[speed]
        o = runs[f"{speed}_paper_sampled"]
        ax_c.semilogy(o["t"], np.maximum(o["error.position"], floor), color=col, lw=1.6,
                      label=f"{speed}, sampled control: |p − p_ref| (m, left)")
        ax_c2.semilogy(o["t"], np.maximum(o["error.orientation"], floor), color=col, lw=1.0, ls="-.",
                       label=f"{speed}, sampled control: orientation error (rad, right)")
        o = runs[f"{speed}_paper"]
        ax_c2.semilogy(o["t"], np.maximum(o["error.orientation"], floor), color=col, lw=1.0, ls=":",
                       label=f"{speed}, continuous control: orientation error (rad, right)")
    ax_c.set_ylim(1e-16, 1e-3)
    ax_c2.set_ylim(1e-16, 1e-3)
    ax_c.set_xlabel("time t (s)")
    ax_c.set_ylabel("Cartesian distance |p − p_ref| (m, log)")
    ax_c2.set_ylabel("orientation error: angle of R_refᵀR (rad, log)")
    ax_c.set_title("(c) Tracking error (Cartesian distance), paper mode. The path only rotates (p fixed), so |p − p_ref|\n"
                   "is ~0: exactly 0 with continuous control (not drawable on log), ~1e-8 m with a 1 ms sampled controller",
                   fontsize=9.5)
    h1, l1 = ax_c.get_legend_handles_labels()
    h2, l2 = ax_c2.get_legend_handles_labels()
    leg_c.legend(h1 + h2, l1 + l2, fontsize=8, loc="center", ncol=2)
    ax_c.grid(True, which="both", alpha=0.3)

    for speed in ("fast", "slow"):
        o = runs[f"{speed}_paper_sampled"]
        ax_d.plot(o["t"], o["error.p1_x"], color=COLORS[speed], lw=1.6, label=f"{speed}, paper mode, controller sampled every 1 ms")
        o = runs[f"{speed}_paper"]
        ax_d.plot(o["t"], o["error.p1_x"], color=COLORS[speed], lw=1.2, ls=":",
                  label=f"{speed}, paper mode, continuous control (|e| ≤ {np.abs(o['error.p1_x']).max():.1e} m)")
    ax_d.set_yscale("symlog", linthresh=1e-10, linscale=0.5)
    ax_d.axhline(1e-5, color="gray", ls="--", lw=0.8)
    ax_d.axhline(-1e-5, color="gray", ls="--", lw=0.8)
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
                         f"{100 * c['path_fraction']:.1f} % of the path)",
                         xy=(c["tau"], 0), xytext=(0.45, 0.55), textcoords="axes fraction",
                         arrowprops=dict(arrowstyle="->", color=col), fontsize=9, color=col)
    styles = {"fast_paper": ("k", "-", 5), "slow_paper": ("tab:purple", "--", 9), "halfway_actuated": ("tab:olive", "--", 5)}
    for name, (col, ls, every) in styles.items():
        o = runs[name]
        tf = 2.0 if name.startswith("slow") else 1.0
        tau = o["t"] / tf
        m = tau <= 1.0
        ax2.plot(tau[m][::every], o["jacobian.condition"][m][::every], ls="none", marker=".", ms=3, color=col,
                 label=f"FMU output jacobian.condition, {name.replace('_', ' ')} run (τ = t / t_f)")
    ax1.axhline(0, color="gray", lw=0.8)
    ax1.set_ylabel("det J (6×6 leg Jacobian, m³)")
    ax1.set_title("Singularity check along the cubic path: J rows [uᵢ, (R aᵢ) × uᵢ], computed in numpy from REFERENCE.md")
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


def motion_fig(run, path, n_frames=5):
    fig = plt.figure(figsize=(16, 8))
    t = run["t"]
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
            p = np.array([run["pose.x"][k], run["pose.y"][k], run["pose.z"][k]])
            c = np.array([run["pose.c1"][k], run["pose.c2"][k], run["pose.c3"][k]])
            top = p + A_PTS @ rot(c).T
            ax.add_collection3d(Poly3DCollection([top], facecolor=col, edgecolor=col, alpha=0.12))
            loop = np.vstack([top, top[:1]])
            ax.plot(loop[:, 0], loop[:, 1], loop[:, 2], "-", color=col, lw=2, label=f"platform at t = {t[k]:.2f} s")
            for i in range(6):
                # in the close-up, only the top 0.25 m of each leg (mplot3d does not clip)
                lo = B_PTS[i] if view == 0 else top[i] - 0.25 * (top[i] - B_PTS[i]) / np.linalg.norm(top[i] - B_PTS[i])
                ax.plot([lo[0], top[i, 0]], [lo[1], top[i, 1]], [lo[2], top[i, 2]],
                        "-", color=col, lw=1.0, alpha=0.8)
                # the drawing must agree with the FMU's own leg lengths
                l_fmu = run[f"leg[{i + 1}].length"][k]
                assert abs(np.linalg.norm(top[i] - B_PTS[i]) - l_fmu) < 1e-6, "leg length mismatch vs FMU"
            if j in (0, n_frames - 1):
                for i in range(6):
                    ax.text(*top[i], f" p{i + 1}", fontsize=8, color=col)
            # platform x axis (from p towards its first pair of joints), to show the rotation
            ex = p + rot(c) @ np.array([0.45, 0, 0])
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
            ax.set_title("close-up on the platform (top 0.25 m of the legs; thick stroke = platform x axis)",
                         fontsize=10)
        ax.set_box_aspect((1, 1, 1))
    fig.suptitle("Half-way path (actuated mode, t_f = 1 s) at 5 instants: p fixed at (0.352, 0.704, 1.704) m; "
                 "c from (0.2056, 0.3408, 0.5760) to (0.3028, 0.4704, 0.7380), a rotation of ~16°", fontsize=11)
    fig.subplots_adjust(left=0.02, right=0.98, bottom=0.03, top=0.88, wspace=0.08)
    fig.savefig(path, dpi=120)
    plt.close(fig)


# ---------------------------------------------------------------------------------------
def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", default="target/fmu/StewartPlatform.fmu")
    ap.add_argument("--out", default="results")
    args = ap.parse_args(argv)
    if not os.path.isfile(args.fmu):
        sys.exit(f"no FMU at {args.fmu}: run scripts/build-fmu first")
    os.makedirs(args.out, exist_ok=True)
    total0 = time.perf_counter()

    checks = {"paper": path_check(PAPER_END_C), "halfway": path_check(HALFWAY_END_C)}
    fmu = Fmu(args.fmu)
    runs, summary = {}, {}
    try:
        for name, label, end_c, tf, mode, *sp in CASES:
            out, info = fmu.run(end_c, tf, mode, *sp)
            runs[name] = out
            ck = checks["halfway" if name.startswith("halfway") else "paper"]
            summary[name] = case_summary(name, label, end_c, tf, mode, out, info, ck)
            summary[name]["control_sample_period_s"] = sp[0] if sp else 0.0
    finally:
        fmu.close()

    # the FMU's cond J against numpy's, on the simulated poses (they should agree closely;
    # the tracking error is tiny, so the simulated poses are the planned ones)
    agreement = {}
    for name, o in runs.items():
        cond_np = np.array([np.linalg.cond(jacobian(np.array([o["pose.x"][k], o["pose.y"][k], o["pose.z"][k]]),
                                                    np.array([o["pose.c1"][k], o["pose.c2"][k], o["pose.c3"][k]])))
                            for k in range(len(o["t"]))])
        rel = np.abs(o["jacobian.condition"] - cond_np) / cond_np
        agreement[name] = float(rel.max())
        summary[name]["singularity"]["max_rel_diff_fmu_vs_numpy_cond_J"] = float(rel.max())

    fig4(runs, summary, os.path.join(args.out, "fig4.png"))
    singularity_fig(checks, runs, os.path.join(args.out, "singularity.png"))
    motion_fig(runs["halfway_actuated"], os.path.join(args.out, "motion.png"))

    summary_all = {
        "cases": summary,
        "settings": {"communication_step_s": STEP, "kp": KP, "kv": KV, "start_p_m": START_P.tolist(),
                     "start_c": START_C.tolist(), "fmu": os.path.abspath(args.fmu)},
        "paper": {"cpu_time_s": PAPER_CPU_S, "tracking_error_m": PAPER_TRACKING_ERROR_M},
        "total_wall_time_s": time.perf_counter() - total0,
    }
    with open(os.path.join(args.out, "summary.json"), "w") as f:
        json.dump(summary_all, f, indent=2)

    print_table(summary, checks)
    print(f"\nwrote {args.out}/fig4.png, singularity.png, motion.png, summary.json "
          f"(total {summary_all['total_wall_time_s']:.1f} s)")


def print_table(summary, checks):
    print("\nPaper (Anwar & Bandyopadhyay, Sec. 5) vs this reproduction (StewartPlatform FMU, 1 ms steps)")
    hdr = f"{'case':<18}{'sim. to (s)':>12}{'wall (s)':>10}{'paper CPU (s)':>14}{'speed-up':>11}" \
          f"{'max|e_p| (m)':>14}{'max|e_p1x| (m)':>16}{'paper e (m)':>12}{'max|F| (N)':>12}{'passive':>10}  status"
    print(hdr)
    print("-" * len(hdr))
    for name, s in summary.items():
        speed = name.split("_")[0]
        cpu = PAPER_CPU_S.get(speed)
        ratio = f"{cpu / s['wall_time_s']:.0f}x" if cpu else "-"
        st = "completed" if s["completed"] else f"{s['stopped']['status']} at t = {s['stopped']['discarded_step_to_t']:.3f} s"
        print(f"{name:<18}{s['simulated_until_s']:>12.3f}{s['wall_time_s']:>10.4f}{(f'{cpu:.0f}' if cpu else '-'):>14}"
              f"{ratio:>11}{s['max_error_position_m']:>14.2e}{s['max_error_p1_x_m']:>16.2e}"
              f"{(f'{PAPER_TRACKING_ERROR_M:.0e}' if cpu else '-'):>12}{s['peak_abs_leg_force_max_N']:>12.4g}"
              f"{s['max_effort_passive']:>10.4g}  {st}")
    print("(speed-up = paper CPU time / our wall time; for the actuated runs the paper time is for the whole path,"
          " ours stops at the singularity)")
    for key, ch in checks.items():
        for c in ch["crossings"]:
            print(f"numpy: {key} path: det J changes sign at tau = {c['tau']:.5f} ({100 * c['path_fraction']:.2f} % "
                  f"of the path; t = {c['tau']:.4f} s fast, {2 * c['tau']:.4f} s slow); max cond J = {ch['cond'].max():.4g}")
        if not ch["crossings"]:
            print(f"numpy: {key} path: no sign change of det J; max cond J = {ch['cond'].max():.4g}")
    w = summary["fast_paper"]["singularity"]["fmu_init_log"]
    if w:
        print(f"FMU init log: {w[0]}")


if __name__ == "__main__":
    main()
