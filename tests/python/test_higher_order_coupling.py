"""Higher-order coupling: the plant and the controller exchange time derivatives as well as values.

The zero-order-hold master of test_coupling.py holds each force over the step, so the platform feels
the controller's answer to t_k until t_(k+1): a first-order coupling error (3.6e-7 m at 1 ms on the
half-way path). Both FMUs declare ``canInterpolateInputs="true"`` and a ``maxOutputDerivativeOrder``
(the plant 2, the controller 1), so at each communication point t_k a master can pass derivatives on:

1. the plant's pose and pose rate to the controller (fmi2SetReal); its forces F(t_k) to the plant;
2. the plant's derivatives of pose and pose rate, read *after* the forces are set (fmi2Get-
   RealOutputDerivatives, order 1: pose_rate.* and pose_acc.*; the acceleration depends directly on
   the forces), to the controller (fmi2SetRealInputDerivatives);
3. the controller's dF/dt (fmi2GetRealOutputDerivatives, order 1: the law's derivative along its
   inputs' derivatives and the path's time) to the plant, which integrates under
   F(t) = F(t_k) + dF/dt (t - t_k) over the step.

Read in another order (the derivatives before the forces), step 2 hands the controller the plant's
acceleration under the previous step's forces, and at t = 0 under none (free fall): the coupling is
then ten times worse than the hold (measured 3.7e-6 m at 1 ms).

The forces are wrong by O(h^2) over a step instead of O(h): the tracking error, measured against the
path computed in numpy, falls second order in h, and at 1 ms it is several hundred times below the
hold's. First derivatives suffice; the FMUs also accept second ones (u'' of the inputs).
"""

import os
import subprocess
import sys

import numpy as np
import pytest
from fmpy.fmi2 import fmi2Error, fmi2OK

from conftest import LEG_FORCES, POSE, POSE_RATE, REPO, START_POSE, fmu_dir, status_of
from test_coupling import MEASURED, PATHS, PLANT_OUT, ROOM, Run, couple, position_error, step_both

FIRST = [1] * len(MEASURED)  # order 1 of every measured input
POSE_ACC = [n.replace("pose", "pose_acc") for n in POSE]


def interpolating(component, plant_fmu, controller_fmu, h, stop_time=1.0, controller=None):
    """The master of test_coupling.couple, passing first derivatives along with the values."""
    p = component(plant_fmu, ROOM, "plant")
    c = component(controller_fmu, {**ROOM, **(controller or {})}, "controller")
    p_out, p_measured, p_in = plant_fmu.vr(PLANT_OUT), plant_fmu.vr(MEASURED), plant_fmu.vr(LEG_FORCES)
    c_in, c_forces = controller_fmu.vr(MEASURED), controller_fmu.vr(LEG_FORCES)
    n = int(round(stop_time / h))
    times, plant_rows = [], []
    for k in range(n + 1):
        y = p.fmu.getReal(p_out)
        c.fmu.setReal(c_in, y[:12])
        p.fmu.setReal(p_in, c.fmu.getReal(c_forces))
        dy = p.fmu.getRealOutputDerivatives(p_measured, FIRST)  # (pose_rate, pose_acc) under F(t_k)
        c.fmu.setRealInputDerivatives(c_in, FIRST, dy)
        p.fmu.setRealInputDerivatives(p_in, [1] * 6, c.fmu.getRealOutputDerivatives(c_forces, [1] * 6))
        times.append(k * h)
        plant_rows.append(y)
        if k == n:
            break
        step_both(p, c, k, h)
    return Run(times, plant_rows, np.zeros((len(times), 13)))


def max_errors(component, plant_fmu, controller_fmu, path, h):
    """Max |p - p_ref| over the path of the hold master and of the interpolating one, at step h."""
    values, end = PATHS[path]
    hold = couple(component, plant_fmu, controller_fmu, h, controller=values)
    interp = interpolating(component, plant_fmu, controller_fmu, h, controller=values)
    return position_error(hold, end).max(), position_error(interp, end).max()


# ---------------------------------------------------------------- 1. what the FMUs declare


@pytest.mark.parametrize("fixture, order", [("plant_fmu", "2"), ("controller_fmu", "1")])
def test_both_fmus_declare_the_capabilities(request, fixture, order):
    cs = request.getfixturevalue(fixture).md.coSimulation
    assert cs.canInterpolateInputs is True
    assert str(cs.maxOutputDerivativeOrder) == order


# ---------------------------------------------------------------- 2. the derivatives are the rates


def test_the_plants_output_derivatives_are_its_own_rates(component, plant_fmu):
    """Order 1 of pose.* is pose_rate.*, order 1 of pose_rate.* and order 2 of pose.* are pose_acc.*
    (read through fmi2GetReal), and pose_acc.* is the central difference of pose_rate.* over two
    steps of 10 us either side (under held forces: O(dt^2), about 1e-9 relative)."""
    p = component(plant_fmu, ROOM)
    p.fmu.setReal(plant_fmu.vr(LEG_FORCES), [500.0, 80.0, 170.0, -100.0, 800.0, -900.0])
    dt = 1e-5
    assert p.step(0.1) == 0  # moving, off the start
    rate_before = p.get(POSE_RATE)
    assert p.step(dt) == 0
    d1 = p.fmu.getRealOutputDerivatives(plant_fmu.vr(POSE + POSE_RATE), FIRST)
    d2 = p.fmu.getRealOutputDerivatives(plant_fmu.vr(POSE), [2] * 6)
    rate, acc = p.get(POSE_RATE), p.get(POSE_ACC)
    assert d1[:6] == list(rate) and d1[6:] == list(acc) and d2 == list(acc)
    assert p.step(dt) == 0
    central = (p.get(POSE_RATE) - rate_before) / (2 * dt)
    np.testing.assert_allclose(acc, central, rtol=1e-6, atol=1e-6 * np.abs(acc).max())
    assert np.abs(acc).max() > 1.0  # the forces do move it


def test_the_controllers_force_rate_is_the_derivative_along_its_inputs(component, controller_fmu):
    """Inputs set with derivatives follow them over a step, so the forces after steps of dt and 2 dt are
    F along the path (t, pose + t d_pose, pose_rate + t d_pose_rate): their one-sided second-order
    difference (4 F(dt) - F(2 dt) - 3 F(0)) / (2 dt) must equal fmi2GetRealOutputDerivatives."""
    c = component(controller_fmu)
    c_in, c_forces = controller_fmu.vr(MEASURED), controller_fmu.vr(LEG_FORCES)
    x = np.concatenate([START_POSE, np.zeros(6)]) + np.array([0.001, -0.002, 0.003, 0.004, -0.003, 0.002] + [0.0] * 6)
    dx = [0.01, 0.02, -0.01, 0.05, 0.03, -0.02, 0.3, -0.2, 0.5, 0.4, 0.1, -0.3]
    assert c.step(0.2) == 0  # on the path's way
    forces, dt = [], 1e-4
    for k in range(3):
        if k == 0:
            c.fmu.setReal(c_in, list(x))
            c.fmu.setRealInputDerivatives(c_in, FIRST, dx)
            rate = np.array(c.fmu.getRealOutputDerivatives(c_forces, [1] * 6))
        else:
            assert c.step(dt) == 0
        forces.append(np.array(c.fmu.getReal(c_forces)))
    # The inputs moved along their derivatives: pose.x after 2 dt.
    assert c.get(["pose.x"])[0] == pytest.approx(x[0] + 2 * dt * dx[0], rel=1e-14)
    difference = (4 * forces[1] - forces[2] - 3 * forces[0]) / (2 * dt)
    np.testing.assert_allclose(rate, difference, rtol=1e-6, atol=1e-6 * np.abs(rate).max())
    assert np.abs(rate).max() > 1e3


def test_fmi2SetReal_resets_an_inputs_derivatives(component, controller_fmu):
    """A value set again without derivatives is held over the next step (the standard leaves it open;
    the FMUs treat a lone value as the zero-order hold a master without derivatives expects)."""
    c = component(controller_fmu)
    vr = controller_fmu.vr(["pose.x"])
    c.fmu.setRealInputDerivatives(vr, [1], [0.5])
    c.fmu.setReal(vr, [0.25])
    assert c.step(0.1) == 0
    assert c.get(["pose.x"])[0] == 0.25


@pytest.mark.parametrize("fixture, inputs", [("plant_fmu", LEG_FORCES), ("controller_fmu", MEASURED)])
def test_the_derivatives_are_part_of_the_fmu_state(request, component, fixture, inputs):
    """fmi2GetFMUstate, and a serialized state restored in a fresh instance, carry the inputs'
    derivatives: the step after the restore repeats the first bit for bit, and differs from a step
    without them."""
    packaged = request.getfixturevalue(fixture)
    a = component(packaged, ROOM if fixture == "plant_fmu" else None)
    vr = packaged.vr(inputs)
    outputs = [v.name for v in packaged.md.modelVariables if v.causality == "output"]
    a.fmu.setRealInputDerivatives(vr, [1] * len(vr), [50.0 if "force" in n else 0.01 for n in inputs])
    a.fmu.setRealInputDerivatives(vr, [2] * len(vr), [-20.0 if "force" in n else 0.1 for n in inputs])
    state = a.fmu.getFMUstate()
    blob = a.fmu.serializeFMUstate(state)
    assert a.step(0.01) == fmi2OK
    first = a.get(outputs)
    a.fmu.setFMUstate(state)
    a.time = 0.0
    assert a.step(0.01) == fmi2OK
    np.testing.assert_array_equal(a.get(outputs), first)
    b = component(packaged, ROOM if fixture == "plant_fmu" else None)
    b.fmu.setFMUstate(b.fmu.deSerializeFMUstate(blob))
    assert b.step(0.01) == fmi2OK
    np.testing.assert_array_equal(b.get(outputs), first)
    held = component(packaged, ROOM if fixture == "plant_fmu" else None)
    assert held.step(0.01) == fmi2OK
    assert np.abs(held.get(outputs) - first).max() > 1e-6
    a.fmu.freeFMUstate(state)


# ---------------------------------------------------------------- 3. the coupled pair

# Max tracking error over the 1 s path (m), hold / interpolating master, measured:
#   half-way     h = 4 ms 1.378e-06 / 1.155e-08   2 ms 7.106e-07 / 2.746e-09   1 ms 3.606e-07 / 6.715e-10
#   translating  h = 4 ms 2.657e-06 / 1.202e-08   2 ms 1.370e-06 / 2.853e-09   1 ms 6.956e-07 / 6.968e-10
# 537 and 998 times better at 1 ms; fitted over the three steps, the order is 0.97 (hold) and 2.05
# (interpolating) on both paths.
STEPS = (4e-3, 2e-3, 1e-3)


@pytest.mark.parametrize("path", PATHS, ids=list(PATHS))
def test_the_interpolating_master_tracks_30_times_better_at_1_ms(component, plant_fmu, controller_fmu, path):
    hold, interpolated = max_errors(component, plant_fmu, controller_fmu, path, 1e-3)
    assert hold > 3e-7  # the hold's first-order error, as in test_coupling.py
    assert hold / interpolated >= 30, (hold, interpolated)


@pytest.mark.parametrize("path", PATHS, ids=list(PATHS))
def test_the_interpolating_masters_error_falls_second_order_in_h(component, plant_fmu, controller_fmu, path):
    """The slope of log(error) against log(h), fitted over 4, 2, 1 ms: 2 for the interpolating master
    (the forces' O(h^2) over a step), 1 for the hold."""
    errors = np.array([max_errors(component, plant_fmu, controller_fmu, path, h) for h in STEPS])
    hold_order, interpolated_order = (np.polyfit(np.log(STEPS), np.log(errors[:, j]), 1)[0] for j in (0, 1))
    assert abs(hold_order - 1.0) < 0.1, errors
    assert abs(interpolated_order - 2.0) < 0.15, errors


# ---------------------------------------------------------------- 4. refused arguments


BAD = [
    # (function, variable, order, value, what the message says)
    ("set", "force[1]", 0, 1.0, 'variable "force[1]" (value reference {vr}): order 0 is not in 1 ..= 2'),
    ("set", "force[1]", 3, 1.0, "order 3 is not in 1 ..= 2"),
    ("set", "force[1]", 1, float("nan"), "derivative of order 1 = NaN is not finite"),
    ("set", "force[1]", 1, float("-inf"), "derivative of order 1 = -inf is not finite"),
    ("set", "pose.x", 1, 1.0, 'variable "pose.x" (value reference {vr}) has causality output, not input'),
    ("set", "platform.mass", 1, 1.0, "has causality parameter, not input"),
    # The wrench is held over a step, so it takes no derivatives rather than ignoring them.
    ("set", "payload.force.z", 1, 1.0, "no derivative of order 1: the wrench (payload.force.*, payload.moment.*) is held"),
    ("get", "pose.x", 3, None, "order 3 is not in 1 ..= 2"),
    ("get", "force[1]", 1, None, "has causality input, not output"),
    ("get", "pose_rate.x", 2, None, "order 2 of pose_rate.x (the jerk) is not provided"),
    ("get", "leg[1].length", 1, None, "leg[1].length has no time derivative here"),
]


@pytest.mark.parametrize("function, name, order, value, message", BAD, ids=[f"{b[0]}-{b[1]}-{b[2]}-{b[3]}" for b in BAD])
def test_bad_derivative_calls_are_refused_with_a_message(component, plant_fmu, function, name, order, value, message):
    p = component(plant_fmu)
    vr = plant_fmu.vr(name)
    if function == "set":
        status = status_of(p.fmu.setRealInputDerivatives, [vr], [order], [value])
    else:
        status = status_of(p.fmu.getRealOutputDerivatives, [vr], [order])
    assert status == fmi2Error
    assert message.format(vr=vr) in p.log_text(fmi2Error)
    # Nothing was applied: the plant steps as under the held forces.
    assert p.step(1e-3) == fmi2OK


def test_the_controllers_target_takes_derivatives_up_to_its_acceleration_only(component, controller_fmu):
    """target.x's first and second derivatives set target_rate.x and target_acc.x; target_acc.x itself
    takes none (the target's polynomial ends there), and the wrench is held: both refused by name."""
    c = component(controller_fmu, {"trajectory.source": 2})
    ok = status_of(c.fmu.setRealInputDerivatives, [controller_fmu.vr("target.x")] * 2, [1, 2], [0.1, 0.2])
    assert ok == fmi2OK, c.log_text()
    assert (c.get(["target_rate.x", "target_acc.x"]) == [0.1, 0.2]).all()
    for name in ("target_acc.x", "payload.moment.y"):
        assert status_of(c.fmu.setRealInputDerivatives, [controller_fmu.vr(name)], [1], [1.0]) == fmi2Error
        assert f'"{name}"' in c.log_text(fmi2Error) and "no derivative of order 1" in c.log_text(fmi2Error)


# ---------------------------------------------------------------- 5. the README example


def test_scripts_couple_py_prints_the_interpolating_masters_error(component, plant_fmu, controller_fmu):
    """Its second line is this module's master at 1 ms on the half-way path (the controller's own
    error.position, |p - p_ref| of the pose it was given, is the error computed here to ~1e-13 m)."""
    run = subprocess.run(
        [sys.executable, str(REPO / "examples" / "couple.py"), str(fmu_dir())], capture_output=True, text=True,
        timeout=60, env={**os.environ, "PYTHONPATH": ""},
    )
    assert run.returncode == 0, run.stdout + run.stderr
    hold, interpolated = run.stdout.strip().splitlines()
    assert hold.endswith("holding the forces") and interpolated.endswith("interpolating the forces"), run.stdout
    printed = float(interpolated.split()[3])  # "max tracking error 6.7146e-10 m interpolating the forces"
    expected = position_error(interpolating(component, plant_fmu, controller_fmu, 1e-3), PATHS["half-way"][1]).max()
    assert printed == pytest.approx(expected, rel=1e-3)
    assert float(hold.split()[3]) / printed >= 30
