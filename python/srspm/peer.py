"""MuJoCo side by side: the same platform, path and control law in MuJoCo, against StewartPlatform.fmu.

    scripts/bench --peer            (or: .venv/bin/srspm-peer [--fmu PATH] [--repeats N])

Needs `mujoco` (the package's `peer` extra, scripts/setup-venv peer; kept out of the test set) and gcc.

The model. Every number comes from the FMU's modelDescription start values (geometry.*, platform.*,
leg.*, gravity, trajectory.*, control.kp/kv), checked first against docs/model.md ("Geometry",
"Mass data", "Cases") as srspm.reference holds them. The MJCF has, per leg, a body at b_i with
two hinges, y then x, so that the leg turns by R_y(φ) R_x(ψ) (MuJoCo turns a later joint's axis with the
earlier joints), carrying the lower part (mass, centre of mass d_a along the leg, inertia in the leg
frame); a child body on a slider along the leg's z carrying the upper part (centre of mass d_b below the
top joint) and a site at the top joint; a motor on the slider (the leg force, positive extending). The
platform is a free body (mass, inertia in the platform frame) with sites at the a_i; six `connect`
equality constraints join each top-joint site to its platform site. Gravity 9.81 along −z, contacts
off. The state is set from the pose by the inverse kinematics of docs/model.md, "Coordinates and
constraints" (the loops start closed).

The loop closure. MuJoCo's equality constraints are soft: the constrained acceleration solves a
regularized problem (impedance d < 1), with a reference acceleration −b v − k r pulling the violation r
back. The bench uses the stiffest settings that stay stable, found by scanning them against the
violation along the path (`--scan` prints the scan): solimp = (0.9999, 0.9999, 0.001, 0.5, 2), the
largest impedance MuJoCo allows (mjMAXIMP; with dmin = dmax, width, midpoint and power do not act);
solref = (2 h, 0.5) for Euler and implicitfast and (2 h, 0.25) for RK4: the smallest time constant
MuJoCo accepts without disabling its safety clamp (`refsafe`), at the lowest damping ratio that does
not diverge (0.25 diverges with Euler, 0.1 with RK4; direct stiffness and damping (−1/h², −1/h) is the
same as (2 h, 0.5), and the stiffer or more damped direct settings tried diverge with Euler). They are
set on each `connect`, which is what the global `o_solref`/`o_solimp` override would set. The Newton
solver with 100 iterations, 50 line-search iterations and tolerance 1e-15 converges each step's solve
to rounding. The violation |top-joint site − platform site| is printed beside each row.

The controller (benches/peer/peer.c, built here into a shared library and called through ctypes on
the mjModel/mjData that Python's mujoco holds, one call per run, so that the cost measured is MuJoCo's
and C's, not Python's). The law is the project's (docs/model.md, "Control modes", actuated):
F' = ẍ_d + K_v ė + K_p e in the pose coordinates (p, c) from the cubic path, turned into the platform's
twist acceleration (ω̇ = H c̈ + Ḣ ċ), and the six leg forces that give the platform that acceleration:

* the rigid law, which the loop runs: the legs' joint accelerations from the loop closures,
  Jc q̈ = −J̇c q̇ (Jc and J̇c from mj_jacSite and mj_jacDot at the two sites of each connect), then
  MuJoCo's inverse dynamics M q̈ + c (mj_rne) = B f + Jcᵀ λ, solved for the six leg forces f and the 18
  constraint forces λ. It needs only the position and velocity stages, so it runs between mj_step1 and
  mj_step2, as MuJoCo intends for control (RK4 cannot be split: mj_step1, the law, mj_step);
* the soft law, for comparison only: the forces that give the platform that acceleration in MuJoCo's
  own soft constrained dynamics. With equality constraints only the constrained dynamics is a linear
  solve, so the platform's acceleration is affine in the actuator forces: one mj_forward at zero force
  and six mj_forwardSkip (acceleration stage only) at unit forces give the 6×6 map exactly, and a solve
  gives the forces. They differ from the rigid ones by about 1 − d = 1e-4, the constraints' softness.

The forces are held over each step (MuJoCo's ctrl), as a digital controller would hold them; the FMU
evaluates its controller inside its integrator, continuously. So MuJoCo's tracking error is that of a
controller sampled at its step, on top of its integrator's.

The checks. Each law's forces against the FMU's `leg[i].force`: at rest (the start pose held,
trajectory.end = start: statics), and along the default half-way path (actuated mode) at every 1 ms
output, with MuJoCo set to the FMU's pose and the path's rate there (the FMU does not output its rate).
Agreement is max |Δf| / max |f|.

The figures. Cost: median wall time over the repeats of the whole 1 s path (control and step), per
simulated second and per step. Error: max over legs and time of |(p + R a_i) − (p_d + R_d a_i)|, the
actual against the planned top joints, from MuJoCo's state after each step and from the FMU's pose.*
and reference.* outputs after each fmi2DoStep. The FMU's cost is 1000 fmi2DoStep calls of 1 ms through
fmpy's FMU2Slave (outputs not read in the timed runs), timed before and after the peer's rows; beside
it the binding's median of `cargo bench -p srspm-fmus` (the same step without FFI; `--no-cargo` skips
it). "Physics alone" is plain mj_step at fixed forces, MuJoCo without the controller. Ratios are the
peer's cost per simulated second ÷ this project's, and its error ÷ the FMU's.
"""

import argparse
import ctypes
import math
import os
import platform
import statistics
import subprocess
import sys
import time
from datetime import date
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

try:
    import mujoco
except ImportError:  # pragma: no cover - the peer's package is in the `peer` extra only; main says so
    mujoco = None

from .reference import (  # noqa: E402
    FORCES,
    HALFWAY_END_POSE,
    KP,
    KV,
    POSE,
    REFERENCE,
    START_POSE,
    Geometry,
    cubic,
    mass_data,
    ring,
    rotation,
)

ROOT = Path(__file__).resolve().parents[2]  # the checkout: benches/peer/peer.c, target/
STEPS = (1e-3, 1e-4, 1e-5)
INTEGRATORS = ("Euler", "implicitfast", "RK4")
SOLIMP = (0.9999, 0.9999, 0.001, 0.5, 2.0)  # mjMAXIMP: the largest impedance MuJoCo allows
# The stiffest loop closure that stays stable for each integrator (`--scan`): the smallest time constant
# `refsafe` allows, 2 h, and the lowest damping ratio that does not diverge.
SOLREF = {"Euler": lambda h: (2 * h, 0.5), "implicitfast": lambda h: (2 * h, 0.5), "RK4": lambda h: (2 * h, 0.25)}
FMU_STEP = 1e-3
RIGID, SOFT = 0, 1  # the controller's laws in benches/peer/peer.c
FORCE_TOLERANCE = 1e-6  # the peer's controller must give the FMU's leg forces to this, relative
LEG_NAMES = ("lower.mass", "lower.com", "lower.Ixx", "lower.Iyy", "lower.Izz",
             "upper.mass", "upper.com", "upper.Ixx", "upper.Iyy", "upper.Izz")


# ----------------------------------------------------------------------------- parameters


def parameters(fmu_path):
    """The FMU's start values by name, checked against docs/model.md as the reference module has them."""
    md = read_model_description(str(fmu_path))
    par = {v.name: float(v.start) for v in md.modelVariables
           if v.causality == "parameter" and v.start is not None and v.type in ("Real", "Integer")}
    docs = {"geometry.r_b": Geometry.r_b, "geometry.r_t": Geometry.r_t, "geometry.gamma_b": Geometry.gamma_b,
            "geometry.gamma_t": Geometry.gamma_t, "gravity": 9.81, "control.kp": KP, "control.kv": KV}
    for k, name in enumerate(("x", "y", "z", "c1", "c2", "c3")):
        docs[f"trajectory.start.{name}"] = START_POSE[k]
        docs[f"trajectory.end.{name}"] = HALFWAY_END_POSE[k]
    # The plate's inertias are held to 5 digits (docs/model.md, "Mass data": within 3e-5).
    same = lambda name, value: math.isclose(par[name], value, rel_tol=5e-5)  # noqa: E731
    for name, value in docs.items():
        if not same(name, value):
            sys.exit(f"parameter {name}: the FMU's start value {par[name]} differs from docs/model.md ({value})")
    # Mass data may lag behind the page in an older FMU: the peer takes the FMU's, and says so.
    stale = [f"{n} {par[n]:g} (docs {v:g})" for n, v in mass_data().items() if not same(n, v)]
    return par, stale


def pose_vector(par, which):
    return np.array([par[f"trajectory.{which}.{n}"] for n in ("x", "y", "z", "c1", "c2", "c3")])


# ----------------------------------------------------------------------------- the MJCF


def vec(v):
    return " ".join(f"{x:.17g}" for x in v)


def mjcf(par, h, integrator, solref):
    """The platform in MJCF, from the parameters (see the module docstring)."""
    b = ring(par["geometry.r_b"], par["geometry.gamma_b"])
    a = ring(par["geometry.r_t"], par["geometry.gamma_t"])
    lo = {n: par[f"leg.{n}"] for n in LEG_NAMES}
    eq = f'solref="{vec(solref)}" solimp="{vec(SOLIMP)}"'
    legs, connects, motors, sites = [], [], [], []
    for i in range(6):
        legs.append(f"""
    <body name="lower{i}" pos="{vec(b[i])}">
      <joint name="phi{i}" type="hinge" axis="0 1 0"/>
      <joint name="psi{i}" type="hinge" axis="1 0 0"/>
      <inertial pos="0 0 {lo['lower.com']!r}" mass="{lo['lower.mass']!r}"
                diaginertia="{lo['lower.Ixx']!r} {lo['lower.Iyy']!r} {lo['lower.Izz']!r}"/>
      <body name="upper{i}">
        <joint name="l{i}" type="slide" axis="0 0 1"/>
        <inertial pos="0 0 {-lo['upper.com']!r}" mass="{lo['upper.mass']!r}"
                  diaginertia="{lo['upper.Ixx']!r} {lo['upper.Iyy']!r} {lo['upper.Izz']!r}"/>
        <site name="top{i}"/>
      </body>
    </body>""")
        sites.append(f'<site name="a{i}" pos="{vec(a[i])}"/>')
        connects.append(f'<connect site1="top{i}" site2="a{i}" {eq}/>')
        motors.append(f'<motor joint="l{i}" gear="1"/>')
    nl = "\n      "
    return f"""<mujoco model="srspm">
  <option timestep="{h!r}" integrator="{integrator}" gravity="0 0 {-par['gravity']!r}"
          solver="Newton" iterations="100" ls_iterations="50" tolerance="1e-15">
    <flag contact="disable"/>
  </option>
  <worldbody>{''.join(legs)}
    <body name="platform">
      <freejoint name="platform"/>
      <inertial pos="0 0 0" mass="{par['platform.mass']!r}"
                diaginertia="{par['platform.Ixx']!r} {par['platform.Iyy']!r} {par['platform.Izz']!r}"/>
      {nl.join(sites)}
    </body>
  </worldbody>
  <equality>
    {(nl[:-2]).join(connects)}
  </equality>
  <actuator>
    {(nl[:-2]).join(motors)}
  </actuator>
</mujoco>"""


# ----------------------------------------------------------------------------- the C controller


def build_library():
    """benches/peer/peer.c against the libmujoco that the Python package ships (and has loaded)."""
    pkg = Path(mujoco.__file__).parent
    lib = next(pkg.glob("libmujoco.so*"))
    out = ROOT / "target" / "peer" / "libpeer.so"
    out.parent.mkdir(parents=True, exist_ok=True)
    src = ROOT / "benches" / "peer" / "peer.c"
    cmd = ["gcc", "-O2", "-shared", "-fPIC", "-std=c99", "-Wall", "-Werror", str(src), f"-I{pkg / 'include'}",
           str(lib), f"-Wl,-rpath,{pkg}", "-lm", "-o", str(out)]
    try:
        subprocess.run(cmd, check=True)
    except (OSError, subprocess.CalledProcessError) as e:
        sys.exit(f"building {src.relative_to(ROOT)} failed ({e}); the peer bench needs gcc")
    c = ctypes.CDLL(str(out))
    dp, ip, vp = ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_int), ctypes.c_void_p
    c.peer_control.argtypes = [vp, vp, dp, ip, ctypes.c_int, dp]
    c.peer_control.restype = ctypes.c_double
    c.peer_run.argtypes = [vp, vp, dp, ip, ctypes.c_int, ctypes.c_int, ctypes.c_int, dp]
    c.peer_run.restype = ctypes.c_int
    c.peer_steps.argtypes = [vp, vp, ctypes.c_int]
    return c


class Peer:
    """One MuJoCo model of the platform with the C controller."""

    def __init__(self, lib, par, h, integrator, solref=None, end=None):
        self.lib, self.par, self.h = lib, par, h
        self.solref = solref if solref is not None else SOLREF[integrator](h)
        self.model = mujoco.MjModel.from_xml_string(mjcf(par, h, integrator, self.solref))
        self.data = mujoco.MjData(self.model)
        self.x0 = pose_vector(par, "start")
        self.xf = pose_vector(par, "end") if end is None else np.asarray(end, dtype=float)
        self.tf = par["trajectory.duration"]
        self.a = ring(par["geometry.r_t"], par["geometry.gamma_t"])
        self.b = ring(par["geometry.r_b"], par["geometry.gamma_b"])
        m = self.model
        jnt = lambda name: mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, name)  # noqa: E731
        self.free = jnt("platform")
        cfg = np.concatenate([self.x0, self.xf, [self.tf, par["control.kp"], par["control.kv"]], self.a.ravel()])
        self.cfg = (ctypes.c_double * len(cfg))(*cfg)
        idx = [m.jnt_qposadr[self.free], m.jnt_dofadr[self.free],
               mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "platform"), m.nu]
        idx += [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, f"{s}{i}") for s in ("top", "a") for i in range(6)]
        self.idx = (ctypes.c_int * len(idx))(*idx)
        self.legs = [(m.jnt_qposadr[jnt(f"phi{i}")], m.jnt_qposadr[jnt(f"psi{i}")], m.jnt_qposadr[jnt(f"l{i}")],
                      m.jnt_dofadr[jnt(f"phi{i}")], m.jnt_dofadr[jnt(f"psi{i}")], m.jnt_dofadr[jnt(f"l{i}")])
                     for i in range(6)]
        self.set_state(self.x0, np.zeros(6))

    def set_state(self, x, x_dot, t=0.0):
        """MuJoCo's state at the pose x = (p, c) with rate ẋ: the legs by inverse kinematics, their
        rates from the top joints' velocities v_i = ṗ + ω × R a_i (docs/model.md, "Coordinates and
        constraints"); the free joint's angular velocity in the body frame."""
        d, x, x_dot = self.data, np.asarray(x, float), np.asarray(x_dot, float)
        c, cdot = x[3:], x_dot[3:]
        R = rotation(c)
        omega = 2.0 * (cdot + np.cross(c, cdot)) / (1.0 + c @ c)  # ω = H(c) ċ
        mujoco.mj_resetData(self.model, d)
        d.time = t
        q = self.model.jnt_qposadr[self.free]
        v = self.model.jnt_dofadr[self.free]
        d.qpos[q:q + 3] = x[:3]
        quat = np.concatenate([[1.0], c]) / math.sqrt(1.0 + c @ c)
        d.qpos[q + 3:q + 7] = quat
        d.qvel[v:v + 3] = x_dot[:3]
        d.qvel[v + 3:v + 6] = R.T @ omega
        for i, (qphi, qpsi, ql, vphi, vpsi, vl) in enumerate(self.legs):
            ra = R @ self.a[i]
            leg = x[:3] + ra - self.b[i]
            length = np.linalg.norm(leg)
            u = leg / length
            vel = x_dot[:3] + np.cross(omega, ra)
            ldot = u @ vel
            udot = (vel - ldot * u) / length
            d.qpos[qphi], d.qpos[qpsi], d.qpos[ql] = math.atan2(u[0], u[2]), math.asin(-u[1]), length
            d.qvel[vphi] = (u[2] * udot[0] - u[0] * udot[2]) / (u[0] ** 2 + u[2] ** 2)
            d.qvel[vpsi] = -udot[1] / math.sqrt(1.0 - u[1] ** 2)
            d.qvel[vl] = ldot
        mujoco.mj_forward(self.model, d)

    def forces(self, law=RIGID):
        """The controller's leg forces at the current state, and the loop-closure violation there."""
        f = (ctypes.c_double * 6)()
        v = self.lib.peer_control(self.model._address, self.data._address, self.cfg, self.idx, law, f)
        return np.array(f), v

    def run(self, track=True, law=RIGID):
        """The whole path from the start pose at rest: (wall seconds, max top-joint error, max violation)."""
        self.set_state(self.x0, np.zeros(6))
        out = (ctypes.c_double * 2)()
        n = int(round(self.tf / self.h))
        t0 = time.perf_counter()
        status = self.lib.peer_run(self.model._address, self.data._address, self.cfg, self.idx, law, n, int(track), out)
        wall = time.perf_counter() - t0
        if status:
            sys.exit(f"MuJoCo peer: the control map became singular (h = {self.h}, t = {self.data.time})")
        return wall, out[0], out[1]

    def physics_only(self):
        """Wall seconds of 1 s of plain mj_step at the start's forces: MuJoCo's physics without the
        controller (the platform drifts a little; the cost of a step does not depend on where it is)."""
        self.set_state(self.x0, np.zeros(6))
        self.forces()
        n = int(round(self.tf / self.h))
        t0 = time.perf_counter()
        self.lib.peer_steps(self.model._address, self.data._address, n)
        return time.perf_counter() - t0


# ----------------------------------------------------------------------------- this project's FMU


class Fmu:
    def __init__(self, path):
        self.md = read_model_description(str(path))
        self.unzipdir = extract(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}

    def start(self, start_values=None):
        fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzipdir,
                        modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName="bench")
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        for name, value in (start_values or {}).items():
            fmu.setReal([self.vr[name]], [value])
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        return fmu

    def timed(self, steps):
        fmu = self.start()
        t0 = time.perf_counter()
        for k in range(steps):
            fmu.doStep(k * FMU_STEP, FMU_STEP)
        wall = time.perf_counter() - t0
        fmu.terminate()
        fmu.freeInstance()
        return wall

    def outputs(self, steps, start_values=None):
        """pose, reference and leg forces at t = 0 and after each step, shape (steps + 1, 18)."""
        fmu = self.start(start_values)
        names = [self.vr[n] for n in POSE + REFERENCE + FORCES]
        rows = [fmu.getReal(names)]
        for k in range(steps):
            fmu.doStep(k * FMU_STEP, FMU_STEP)
            rows.append(fmu.getReal(names))
        fmu.terminate()
        fmu.freeInstance()
        return np.array(rows)


def cargo_step():
    """The median wall time of one fmi2DoStep at 1 ms through the Rust binding (no FFI), in seconds, from
    `cargo bench -p srspm-fmus --bench do_step`; None if it cannot run."""
    try:
        out = subprocess.run(["cargo", "bench", "--quiet", "-p", "srspm-fmus", "--bench", "do_step"], cwd=ROOT,
                             check=True, capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        print(f"cargo bench -p srspm-fmus did not run ({e}); its row is left out", file=sys.stderr)
        return None
    for line in out.splitlines():
        if "one fmi2DoStep at h = 1 ms:" in line:
            return float(line.split(":")[1].split()[0]) * 1e-6
    return None


def top_error(geometry, pose, reference):
    return max(np.linalg.norm(geometry.tops(p) - geometry.tops(r), axis=1).max() for p, r in zip(pose, reference))


def path_rate(par, t):
    """ẋ_d(t) of the cubic path (docs/model.md, "Cases")."""
    tf = par["trajectory.duration"]
    tau = t / tf
    sd = 6.0 * tau * (1.0 - tau) / tf if 0.0 <= tau < 1.0 else 0.0
    return sd * (pose_vector(par, "end") - pose_vector(par, "start"))


def relative(f, g):
    return np.abs(f - g).max() / np.abs(g).max()


# ----------------------------------------------------------------------------- main


def force_checks(lib, par, fmu, steps):
    """The peer's forces against the FMU's leg[i].force, max relative, by law: {law: (at rest, along the
    path)}; and the largest |f| at rest and along the path, and the FMU's outputs along it."""
    start = pose_vector(par, "start")
    hold = {f"trajectory.end.{n}": par[f"trajectory.start.{n}"] for n in ("x", "y", "z", "c1", "c2", "c3")}
    rest_fmu = fmu.outputs(0, hold)[0, 12:]
    path = fmu.outputs(steps)
    resting = Peer(lib, par, FMU_STEP, "Euler", end=start)
    moving = Peer(lib, par, FMU_STEP, "Euler")
    out = {}
    for law in (RIGID, SOFT):
        rel = []
        for k, row in enumerate(path):
            t = k * FMU_STEP
            moving.set_state(row[:6], path_rate(par, t), t)
            rel.append(relative(moving.forces(law)[0], row[12:]))
        # The last sample is t_f, where the path's acceleration drops to zero and the forces jump.
        out[law] = (relative(resting.forces(law)[0], rest_fmu), max(rel[:-1]), rel[-1])
    return out, np.abs(rest_fmu).max(), np.abs(path[:, 12:]).max(), path


# The loop-closure settings `--scan` tries, as functions of the step h: MuJoCo's default, the smallest
# time constant `refsafe` allows at several damping ratios, and direct stiffness and damping (−k, −b).
SOLREFS = {
    "(0.02, 1) (default)": lambda h: (0.02, 1.0),
    "(4 h, 1)": lambda h: (4 * h, 1.0),
    "(2 h, 1)": lambda h: (2 * h, 1.0),
    "(2 h, 0.5)": lambda h: (2 * h, 0.5),
    "(2 h, 0.25)": lambda h: (2 * h, 0.25),
    "(2 h, 0.1)": lambda h: (2 * h, 0.1),
    "(-0.25/h², -1/h)": lambda h: (-0.25 / h**2, -1.0 / h),
    "(-1/h², -2/h)": lambda h: (-1.0 / h**2, -2.0 / h),
    "(-1/h², -1/h)": lambda h: (-1.0 / h**2, -1.0 / h),
}


def scan(lib, par):
    """The loop-closure settings tried: max violation and top-joint error along the path."""
    print("| h | integrator | solref | max violation (m) | max top-joint error (m) |\n|---|---|---|---|---|")
    for h in (1e-3, 1e-4):
        for integrator in INTEGRATORS:
            for name, solref in SOLREFS.items():
                peer = Peer(lib, par, h, integrator, solref=solref(h))
                out = (ctypes.c_double * 2)()
                n = int(round(par["trajectory.duration"] / h))
                bad = lib.peer_run(peer.model._address, peer.data._address, peer.cfg, peer.idx, RIGID, n, 1, out)
                err, viol = ("unstable", "unstable") if bad or not out[0] < 1.0 else (f"{out[0]:.2e}", f"{out[1]:.2e}")
                print(f"| {h:g} | {integrator} | {name} | {viol} | {err} |", flush=True)


def parse(argv=None):
    """The arguments; scripts/bench --peer calls this before it builds the FMU, so that a bad one costs
    no build."""
    ap = argparse.ArgumentParser(prog="scripts/bench --peer", description=__doc__.split("\n")[0])
    ap.add_argument("--fmu", default=str(ROOT / "target" / "fmu" / "StewartPlatform.fmu"))
    ap.add_argument("--repeats", type=int, default=5, help="timed repeats per row (3 at 0.01 ms)")
    ap.add_argument("--scan", action="store_true", help="print the loop-closure settings tried, and stop")
    ap.add_argument("--no-cargo", action="store_true", help="skip the binding's figure (cargo bench -p srspm-fmus)")
    return ap.parse_args(argv)


def main(argv=None):
    args = parse(argv)
    if mujoco is None:
        sys.exit("mujoco is not installed: scripts/setup-venv peer (or scripts/bench --peer)")
    args.fmu = str(Path(args.fmu).resolve())
    par, stale = parameters(args.fmu)
    lib = build_library()
    os.chdir(ROOT / "target" / "peer")  # where MuJoCo writes MUJOCO_LOG.TXT if a scanned setting diverges
    if args.scan:
        scan(lib, par)
        return
    fmu = Fmu(args.fmu)
    steps = int(round(par["trajectory.duration"] / FMU_STEP))
    agree, rest_max, path_max, path = force_checks(lib, par, fmu, steps)
    if max(agree[RIGID]) > FORCE_TOLERANCE:
        sys.exit(f"the peer's leg forces differ from the FMU's leg[i].force by {max(agree[RIGID]):.1e} relative "
                 f"(at rest, along the path, at t_f: {agree[RIGID]}), more than {FORCE_TOLERANCE:g}: not the same law")
    fmu_error = top_error(Geometry(), path[:, :6], path[:, 6:12])
    tf = par["trajectory.duration"]
    binding = None if args.no_cargo else cargo_step()
    # The FMU is timed before and after the peer's rows, so that both see the same shared machine.
    fmu_walls = [fmu.timed(steps) for _ in range(args.repeats)]
    rows = []
    for h in STEPS:
        for integrator in INTEGRATORS:
            peer = Peer(lib, par, h, integrator)
            n = int(round(tf / h))
            reps = args.repeats if h >= 1e-4 else min(args.repeats, 3)
            runs = [peer.run() for _ in range(reps)]
            wall = statistics.median(r[0] for r in runs)
            phys = statistics.median(peer.physics_only() for _ in range(reps))
            rows.append(("MuJoCo, C controller", integrator, h, wall / n, wall / tf, f"{phys / n * 1e6:.2f}",
                         runs[0][1], f"{runs[0][2]:.1e}"))
    fmu_walls += [fmu.timed(steps) for _ in range(args.repeats)]
    fmu_wall = statistics.median(fmu_walls)
    ours = [("this project: StewartPlatform.fmu through fmpy", "Dormand-Prince 5(4)", FMU_STEP, fmu_wall / steps,
             fmu_wall / tf, "-", fmu_error, "0 (reduced coordinates)")]
    if binding:
        ours.append(("this project: the binding, no FFI (`cargo bench -p srspm-fmus`)", "Dormand-Prince 5(4)",
                     FMU_STEP, binding, binding / FMU_STEP, "-", fmu_error, "0"))

    print(f"MuJoCo {mujoco.__version__} against StewartPlatform.fmu, the half-way path (1 s), "
          f"{date.today()}, {platform.machine()}, medians of {args.repeats} (3 at 0.01 ms; the FMU 2 × {args.repeats})")
    print(f"leg forces against the FMU's leg[i].force (max |Δf| / max |f|; |f| up to {rest_max:.1f} N at rest, "
          f"{path_max:.1f} N along the path, {len(path)} samples):")
    for law, what in ((RIGID, "the peer's controller (rigid law)"),
                      (SOFT, "the forces MuJoCo's soft loops need for the same platform acceleration")):
        print(f"  {what}: at rest {agree[law][0]:.1e}, along the path {agree[law][1]:.1e} "
              f"(at t_f, where the forces jump: {agree[law][2]:.1e})")
    if stale:
        print("mass data: the FMU's start values, which differ from docs/model.md, \"Mass data\", in: " + "; ".join(stale))
    print(f"loop closure: solref = (2 h, 0.5) (RK4: (2 h, 0.25)), solimp = {SOLIMP}, "
          "Newton, 100 iterations, tolerance 1e-15\n")
    print("| engine | integrator | step | µs per step | ms per simulated s | physics alone, µs per step "
          "| max top-joint error (m) | max loop-closure violation (m) | cost ÷ FMU (fmpy) | cost ÷ binding "
          "| error ÷ FMU's |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    ratio = lambda x: f"{x:.2g}" if x < 10 else f"{x:.0f}" if x < 1e4 else f"{x:.1e}"  # noqa: E731
    for name, integrator, h, per_step, per_s, phys, err, viol in ours + rows:
        by_binding = ratio(per_s / ours[1][4]) if binding else "-"
        print(f"| {name} | {integrator} | {h * 1e3:g} ms | {per_step * 1e6:.2f} | {per_s * 1e3:.1f} | {phys} "
              f"| {err:.1e} | {viol} | {ratio(per_s / ours[0][4])} | {by_binding} | {ratio(err / fmu_error)} |")

if __name__ == "__main__":
    main()
