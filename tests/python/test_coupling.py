"""StewartPlatformPlant.fmu driven by StewartPlatformController.fmu, wired by a master outside them.

The master is a plain fixed-step loop on fmpy's FMU2Slave: at each communication point t_k it reads the
plant's pose and pose rate, sets them into the controller, reads the controller's six forces (direct
feedthrough: they answer the pose just set), sets them into the plant, and steps both by h. The plant
holds the forces over the step, so the pair is a sampled controller with a zero-order hold of period h:
exactly StewartPlatform.fmu with ``control.sample_period = h``.

What the two FMUs promise together, checked here:

* the tracking error falls first order in h (the hold), and at h = 0.1 ms equals the sampled loop FMU's;
* DNV libcosim runs the same pair, one step later in what the controller sees (its connection timing);
* a plant 20 % heavier than the controller's model still tracks, with an error bounded by the gravity
  sag the gains allow;
* the plant's two formulations give the same trajectory under the controller;
* both FMUs pass fmpy's validator and fmutool's checker;
* examples/couple.py, the README's example, runs and prints the max tracking error (its second master,
  which interpolates, is checked in test_higher_order_coupling.py).
"""

import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest
from fmpy.validation import validate_fmu

from conftest import (
    CONTROLLER_FMU,
    LEG_FORCES,
    LENGTHS,
    PLANT_FMU,
    POSE,
    POSE_RATE,
    REFERENCE,
    REPO,
    START_POSE,
    cubic_pose,
    fmu_dir,
    fmu_file,
)

MEASURED = POSE + POSE_RATE  # the plant's outputs the controller reads
PLANT_OUT = MEASURED + LENGTHS + ["constraint.residual"]
NOMINAL_MASS = 24.5846  # platform.mass, docs/model.md, "Mass data" (both FMUs' default)
HALF_WAY_END = (0.3520, 0.7040, 1.7040, 0.3028, 0.4704, 0.7380)  # the controller's default end pose
# A path that also translates, so that the reference position moves and error.position is a real tracking
# error (on the default half-way path only the orientation is planned to change).
TRANSLATING = {"trajectory.end.x": 0.452, "trajectory.end.y": 0.654, "trajectory.end.z": 1.804}
# Its legs reach 2.44 m, past the default stroke (2.40 m, docs/model.md, "Stroke limits"): the plants
# of these tests get the room (an extended actuator), and the controllers the same legs in their model
# (a measured pose with a leg outside the controller's stroke is refused).
ROOM = {"leg.stroke.max": 2.6}
TRANSLATING_END = (0.452, 0.654, 1.804) + HALF_WAY_END[3:]
PATHS = {"half-way": ({}, HALF_WAY_END), "translating": (TRANSLATING, TRANSLATING_END)}


class Run:
    """One coupled run, sampled at the communication points t_0 = 0 ... t_n (rows)."""

    def __init__(self, time, plant, controller):
        self.time = np.asarray(time)
        self.plant = np.asarray(plant)  # PLANT_OUT
        self.controller = np.asarray(controller)  # LEG_FORCES + REFERENCE + error.position

    @property
    def pose(self):
        return self.plant[:, :6]

    @property
    def lengths(self):
        return self.plant[:, 12:18]

    @property
    def residual(self):
        return self.plant[:, 18]

    @property
    def reference(self):
        return self.controller[:, 6:12]

    @property
    def error_position(self):
        """The controller's error.position output at each t_k."""
        return self.controller[:, 12]


def couple(
    component, plant_fmu, controller_fmu, h, stop_time=1.0, plant=None, controller=None,
    late=False, zeroed=False,
):
    """The fixed-step master: read the plant, feed the controller, feed its forces back, step both.

    ``late=True`` is libcosim's timing instead (see ``test_libcosim_runs_the_pair_one_pose_late``): the
    controller at t_k is given the plant's outputs of t_{k-1}; at t_0, those of t_0 (libcosim's initial
    exchange).
    ``zeroed=True`` (with late) is fmpy.ssp's start (see test_ssp.py): every connection starts at 0.0 and
    nothing is exchanged before the first step, so the plant's first step has zero forces and the
    controller is given zeros in place of the plant's outputs of t_0.
    """
    p = component(plant_fmu, {**ROOM, **(plant or {})}, "plant")
    c = component(controller_fmu, {**ROOM, **(controller or {})}, "controller")
    p_out = plant_fmu.vr(PLANT_OUT)
    p_in = plant_fmu.vr(LEG_FORCES)
    c_in = controller_fmu.vr(MEASURED)
    c_forces = controller_fmu.vr(LEG_FORCES)
    c_out = controller_fmu.vr(LEG_FORCES + REFERENCE + ["error.position"])
    n = int(round(stop_time / h))
    times, plant_rows, controller_rows = [], [], []
    zeros = [0.0] * len(PLANT_OUT)
    previous = zeros if zeroed else None
    for k in range(n + 1):
        y = p.fmu.getReal(p_out)
        if previous is None:  # at t_0: y(t_0), as libcosim's initial exchange gives it
            previous = y
        c.fmu.setReal(c_in, (previous if late else y)[:12])
        forces = c.fmu.getReal(c_forces)
        p.fmu.setReal(p_in, zeros[:6] if (zeroed and k == 0) else forces)
        times.append(k * h)
        plant_rows.append(y)
        controller_rows.append(c.fmu.getReal(c_out))
        if k == n:
            break
        step_both(p, c, k, h)
        previous = zeros if (zeroed and k == 0) else y
    return Run(times, plant_rows, controller_rows)


def step_both(p, c, k, h):
    """Both slaves from t_k = k h to t_(k+1), each step fmi2OK."""
    p.time = c.time = k * h  # the exact communication point, no accumulated rounding
    for s in (p, c):
        status = s.step(h)
        assert status == 0, f"{s.md.modelName} doStep at t = {k * h} returned {status}: {s.log_text()}"


def position_error(run, end, start=START_POSE):
    """|p(t_k) - p_ref(t_k)| from the plant's pose and the cubic path computed here (not by the FMUs)."""
    ref = np.array([cubic_pose(start, end, t)[:3] for t in run.time])
    return np.linalg.norm(run.pose[:, :3] - ref, axis=1)


def sampled_loop(slave, h, values, stop_time=1.0):
    """StewartPlatform.fmu with control.sample_period = h, stepped by h: error.position and pose at each t_k."""
    s = slave({"control.sample_period": h, **ROOM, **values})
    names = ["error.position"] + POSE
    rows = [s.get(names)]
    for k in range(int(round(stop_time / h))):
        s.time = k * h
        assert s.step(h) == 0, s.log_text()
        rows.append(s.get(names))
    return np.array(rows)


# ---------------------------------------------------------------- 1. the step size


STEPS = (1e-2, 1e-3, 1e-4)
# Max tracking error over the 1 s path (m) measured at the three steps, for the record:
#   half-way     3.1247e-06  3.6062e-07  3.6543e-08   per decade 0.938, 0.994
#   translating  6.0132e-06  6.9563e-07  7.0506e-08   per decade 0.937, 0.994
# First order, as a zero-order hold of period h predicts; the coarse decade is off by a few per cent.
ORDER_TOLERANCE = 0.1


@pytest.mark.parametrize("path", PATHS, ids=list(PATHS))
def test_tracking_error_falls_first_order_in_the_step(component, plant_fmu, controller_fmu, path):
    values, end = PATHS[path]
    errors = []
    for h in STEPS:
        run = couple(component, plant_fmu, controller_fmu, h, controller=values)
        e = position_error(run, end)
        # The controller's own error.position is the same |p - p_ref| of the pose it was given.
        np.testing.assert_allclose(run.error_position, e, rtol=0, atol=1e-13)
        errors.append(e.max())
    orders = np.log10(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(np.abs(orders - 1.0) < ORDER_TOLERANCE), (errors, orders)
    # Small against the path itself (0.1 in c; 0.15 m in p on the translating path).
    assert errors[-1] < 1e-6, errors


@pytest.mark.parametrize("h", [1e-3, 1e-4], ids=["1ms", "0.1ms"])
def test_the_pair_is_the_sampled_loop_fmu(component, plant_fmu, controller_fmu, slave, h):
    """Plant + controller at step h = StewartPlatform.fmu with control.sample_period = h (the issue asks
    for the max error within 2x at 0.1 ms; it is the same to rounding, pose included, at every t_k)."""
    run = couple(component, plant_fmu, controller_fmu, h, controller=TRANSLATING)
    loop = sampled_loop(slave, h, TRANSLATING)
    ratio = run.error_position.max() / loop[:, 0].max()
    assert 0.5 <= ratio <= 2.0
    np.testing.assert_allclose(run.error_position, loop[:, 0], rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(run.pose, loop[:, 1:], rtol=0, atol=1e-14)


def test_the_path_is_reached(component, plant_fmu, controller_fmu):
    """At t_f the pair is on the end pose, and the controller's reference is the planned path."""
    run = couple(component, plant_fmu, controller_fmu, 1e-3, controller=TRANSLATING)
    np.testing.assert_allclose(run.pose[-1], TRANSLATING_END, rtol=0, atol=1e-5)
    expected = np.array([cubic_pose(START_POSE, TRANSLATING_END, t) for t in run.time])
    np.testing.assert_allclose(run.reference, expected, rtol=0, atol=1e-12)


# ---------------------------------------------------------------- 2. libcosim


def libcosim_pair(plant_fmu, controller_fmu, h, stop_time=1.0, plant=None, controller=None):
    """The same pair in DNV libcosim (fixed-step algorithm, connections made here); pose at each t_k."""
    pytest.importorskip("libcosimpy")
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    ns = int(round(h * 1e9))
    steps = int(round(stop_time / h))
    execution = CosimExecution.from_step_size(step_size=ns)
    ip = execution.add_local_slave(CosimLocalSlave(fmu_path=plant_fmu.path, instance_name="plant"))
    ic = execution.add_local_slave(CosimLocalSlave(fmu_path=controller_fmu.path, instance_name="controller"))
    for index, packaged, values in ((ip, plant_fmu, {**ROOM, **(plant or {})}), (ic, controller_fmu, {**ROOM, **(controller or {})})):
        for name, value in (values or {}).items():
            v = packaged.vars[name]
            if v.type in ("Integer", "Enumeration"):
                assert execution.integer_initial_value(index, v.valueReference, int(value))
            else:
                assert execution.real_initial_value(index, v.valueReference, float(value))
    # connect_real_variables(output_slave_index, output_variable_reference, input_slave_index, input_variable_reference)
    for name in MEASURED:
        execution.connect_real_variables(ip, plant_fmu.vr(name), ic, controller_fmu.vr(name))
    for name in LEG_FORCES:
        execution.connect_real_variables(ic, controller_fmu.vr(name), ip, plant_fmu.vr(name))
    return run_execution(execution, ip, plant_fmu.vr(POSE), steps, ns)


def run_execution(execution, index, vrs, steps, ns):
    """simulate_until steps*ns, observing vrs of slave `index`; returns (times s, values (steps+1, n))."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimObserver import CosimObserver

    series = CosimObserver.create_time_series()
    execution.add_observer(observer=series)
    for vr in vrs:
        series.start_time_series(index, value_reference=vr, variable_type=CosimVariableType.REAL)
    assert execution.simulate_until(target_time=steps * ns)
    assert execution.status().current_time == steps * ns
    columns = []
    for vr in vrs:
        # Step 0 is the value after initialization. (libcosimpy 0.0.6 answers from_step=0 with one sample
        # fewer than asked and stops short of the last step, so t_0 and t_1..t_n are read apart.)
        t0, s0, v0 = series.time_series_real_samples(index, vr, from_step=0, sample_count=2)
        t, step_numbers, samples = series.time_series_real_samples(index, vr, from_step=1, sample_count=steps)
        assert list(s0) == [0] and list(step_numbers) == list(range(1, steps + 1))
        times = np.array(list(t0) + list(t)) * 1e-9
        columns.append(list(v0) + list(samples))
    return times, np.column_stack(columns)


# A start moving (and off the path's start) so that the first steps differ between timings: at rest on
# the path's start the forces only hold the platform still (the path starts with zero acceleration).
MOVING_START = {"initial.rate.x": 0.01, "initial.rate.c1": 0.05, "initial.z": 1.714}


@pytest.mark.parametrize("h", [1e-2, 1e-3], ids=["10ms", "1ms"])
@pytest.mark.parametrize("path", PATHS, ids=list(PATHS))
def test_libcosim_runs_the_pair_one_pose_late(component, plant_fmu, controller_fmu, path, h):
    """libcosim's connection timing, found by matching: its fixed-step algorithm steps every slave, then
    copies outputs to inputs, which reach a slave at its next doStep. The forces the controller gives after
    its step to t_k were computed from the pose it was given before that step, y(t_{k-1}), with its clock
    already at t_k; they drive the plant over [t_k, t_{k+1}]. So for k >= 1 the plant is driven by
    f(t_k, y(t_{k-1})): the pose reaches the controller one step late, the reference is on time.
    The first step is driven by f(t_0, y(t_0)), as in the synchronous master: in Initialization Mode
    libcosim reads every slave and copies the connections once per slave (two rounds here), then once
    more after fmi2ExitInitializationMode; there the plant's outputs are those of the start values set
    (MOVING_START), and the controller's forces answer the pose set, y(t_0). couple(late=True)
    reproduces this to rounding; the synchronous master does not (2.5e-4 apart: see the next test)."""
    values, _ = PATHS[path]
    times, pose = libcosim_pair(plant_fmu, controller_fmu, h, plant=MOVING_START, controller=values)
    late = couple(component, plant_fmu, controller_fmu, h, plant=MOVING_START, controller=values, late=True)
    on_time = couple(component, plant_fmu, controller_fmu, h, plant=MOVING_START, controller=values)
    np.testing.assert_allclose(times, late.time, rtol=0, atol=1e-12)
    np.testing.assert_allclose(pose, late.pose, rtol=0, atol=1e-12)
    assert np.abs(pose - on_time.pose).max() > 1e-4


def test_libcosim_timing_puts_the_platform_one_step_ahead(plant_fmu, controller_fmu):
    """Fed the pose of t_{k-1} against the reference of t_k, the controller drives the platform to where
    the reference will be one step later: the tracking error is about the path's speed times h, so peaks
    at the cubic's top speed 1.5 |dp| / t_f times h (2.25e-4 m on the translating path at 1 ms; measured
    2.266e-4 m), about 300 times the synchronous master's 7.0e-7 m. A master that feeds a direct-feedthrough
    controller should wire it before stepping (as couple() does), or set its step well below the path's
    time scale."""
    times, pose = libcosim_pair(plant_fmu, controller_fmu, 1e-3, controller=TRANSLATING)
    ref = np.array([cubic_pose(START_POSE, TRANSLATING_END, t)[:3] for t in times])
    error = np.linalg.norm(pose[:, :3] - ref, axis=1)
    top_speed = 1.5 * np.linalg.norm(np.subtract(TRANSLATING_END[:3], START_POSE[:3])) / 1.0
    assert error.max() == pytest.approx(top_speed * 1e-3, rel=0.03)
    # Ahead, not behind: at the top speed (t = 0.5 s) the platform is past the reference along the path.
    k = int(np.argmin(np.abs(times - 0.5)))
    direction = np.subtract(TRANSLATING_END[:3], START_POSE[:3])
    assert np.dot(pose[k, :3] - ref[k], direction) > 0


# ---------------------------------------------------------------- 4. model mismatch

HEAVY = {"platform.mass": 1.2 * NOMINAL_MASS}  # the plant; the controller keeps 24.5846 kg
KP, G = 2000.0, 9.81
# At rest on the end pose the computed-torque law leaves M^ kp e = (G - G^) = dm g e_z (M^ the controller's
# mass matrix in pose coordinates, which is at least the platform's own, diag(m, m, m, ...)); so the
# platform sits low, by at most dm g / (kp m) = 0.2 g / kp = 0.98 mm.
SAG_BOUND = 0.2 * G / KP
# Measured at 1 ms over 3 s (the path 1 s, then held): max error.position 0.3163 mm half-way (0.3280 mm
# translating, during the acceleration); at rest the platform sits 0.3138 mm (0.3087 mm) low. Asserted
# with 2x margin on the max.
MISMATCH_MAX = {"half-way": 3.163e-4, "translating": 3.280e-4}


@pytest.mark.parametrize("path", PATHS, ids=list(PATHS))
def test_a_heavier_plant_still_tracks_within_the_gravity_sag(component, plant_fmu, controller_fmu, path):
    values, end = PATHS[path]
    run = couple(component, plant_fmu, controller_fmu, 1e-3, stop_time=3.0, plant=HEAVY, controller=values)
    matched = couple(component, plant_fmu, controller_fmu, 1e-3, stop_time=3.0, controller=values)
    e = position_error(run, end)
    assert e.max() < 2 * MISMATCH_MAX[path]
    # The mismatch is what the error is made of: far above the matched pair's.
    assert e.max() > 30 * position_error(matched, end).max()
    # Bounded: settled after the path, not drifting; sitting low by less than the bound.
    held = run.time >= 2.0
    assert np.ptp(e[held]) < 1e-6
    sag = run.pose[-1, 2] - end[2]
    assert -SAG_BOUND < sag < -0.25 * SAG_BOUND
    assert e[-1] < SAG_BOUND


# ---------------------------------------------------------------- 5. the two formulations


def test_both_plant_formulations_follow_the_same_trajectory(component, plant_fmu, controller_fmu):
    """model.formulation = 2 (the paper's 18 coordinates, 12 loop closures) vs 1 (the six pose
    coordinates), under the same controller at 1 ms on the translating path: pose and leg lengths agree
    to 1e-9 m at every step (measured: 2.4e-15 m, 4.0e-15 m), and the 18-coordinate run keeps its loops
    closed while being its own integration."""
    reduced = couple(component, plant_fmu, controller_fmu, 1e-3, plant={"model.formulation": 1}, controller=TRANSLATING)
    paper = couple(component, plant_fmu, controller_fmu, 1e-3, plant={"model.formulation": 2}, controller=TRANSLATING)
    np.testing.assert_allclose(paper.pose[:, :3], reduced.pose[:, :3], rtol=0, atol=1e-9)
    np.testing.assert_allclose(paper.lengths, reduced.lengths, rtol=0, atol=1e-9)
    np.testing.assert_allclose(paper.pose[:, 3:], reduced.pose[:, 3:], rtol=0, atol=1e-9)
    assert (reduced.residual == 0.0).all()
    assert 0.0 < paper.residual.max() <= 1e-10
    # The platform moved (0.15 m): agreeing is not trivially both standing still.
    assert np.linalg.norm(paper.pose[-1, :3] - paper.pose[0, :3]) > 0.149


# ---------------------------------------------------------------- both FMUs are valid FMI 2.0


@pytest.mark.parametrize("name", [PLANT_FMU, CONTROLLER_FMU])
def test_fmpy_validate_reports_no_problems(name):
    assert validate_fmu(str(fmu_file(name))) == []


@pytest.mark.parametrize("name", [PLANT_FMU, CONTROLLER_FMU])
def test_fmutool_check_passes(name, tmp_path):
    fmutool = pathlib.Path(sys.executable).with_name("fmutool")
    run = subprocess.run(
        [str(fmutool), "-input", str(fmu_file(name)), "-check"],
        cwd=tmp_path, capture_output=True, text=True, timeout=120,
    )
    output = run.stdout + run.stderr
    assert run.returncode == 0, output
    bad = [line for line in output.splitlines() if line.split("|")[0].strip() in ("ERROR", "WARNING", "CRITICAL")]
    assert bad == [], output
    assert "compliant with FMI-2.0" in output, output
    assert "No semantic error" in output, output


# ---------------------------------------------------------------- 6. the README example


def test_the_readme_example_prints_the_max_tracking_error(component, plant_fmu, controller_fmu):
    script = REPO / "examples" / "couple.py"
    assert len(script.read_text().splitlines()) <= 50  # two masters: the hold, and the interpolating one
    run = subprocess.run(
        [sys.executable, str(script), str(fmu_dir())], capture_output=True, text=True, timeout=60,
        env={**os.environ, "PYTHONPATH": ""},
    )
    assert run.returncode == 0, run.stdout + run.stderr
    first = run.stdout.strip().splitlines()[0]
    assert first.startswith("max tracking error") and first.endswith("holding the forces"), run.stdout
    printed = float(first.split()[3])  # "max tracking error 3.6062e-07 m holding the forces"
    expected = couple(component, plant_fmu, controller_fmu, 1e-3).error_position.max()
    assert printed == pytest.approx(expected, rel=1e-4)
    assert printed == pytest.approx(3.6062e-7, rel=1e-4)  # = StewartPlatform.fmu, control.sample_period 1 ms
