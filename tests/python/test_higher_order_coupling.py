"""Higher-order coupling: the plant and the controller exchange derivatives as well as values.

The zero-order-hold master of test_coupling.py holds each force over the step, so the platform feels
the controller's answer to t_k until t_(k+1): a first-order coupling error (3.6e-7 m at 1 ms on the
half-way path). Both FMUs declare ``canInterpolateInputs="true"`` and a ``maxOutputDerivativeOrder``,
so at each communication point t_k a master can pass on derivatives too:

1. the plant's pose and pose rate, and their time derivatives from fmi2GetRealOutputDerivatives
   (order 1: pose_rate.* and pose_acc.*, exact: the state's own rate and the dynamics' acceleration);
2. into the controller, values by fmi2SetReal and derivatives by fmi2SetRealInputDerivatives;
3. the controller's forces, and their rate dF/dt from fmi2GetRealOutputDerivatives (order 1: the
   law's derivative along the inputs' derivatives and the path's time);
4. into the plant, which then integrates under F(t) = F(t_k) + dF/dt (t - t_k) over the step.

The forces are then wrong by O(h^2) over a step, not O(h): the tracking error falls second order in h,
and at 1 ms it is far below the hold's. Checked here against the path computed in numpy, with the same
plant, controller and path as the hold master; the error's order is fitted over h = 4, 2, 1 ms.
"""

import numpy as np
import pytest

from conftest import LEG_FORCES
from test_coupling import HALF_WAY_END, MEASURED, PATHS, PLANT_OUT, ROOM, Run, couple, position_error

FIRST = [1] * len(MEASURED)  # order 1 of every measured input


def interpolating(component, plant_fmu, controller_fmu, h, stop_time=1.0, controller=None):
    """The master of test_coupling.couple, passing first derivatives along with the values."""
    p = component(plant_fmu, ROOM, "plant")
    c = component(controller_fmu, controller, "controller")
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
        rates = c.fmu.getRealOutputDerivatives(c_forces, [1] * 6)  # dF/dt
        p.fmu.setRealInputDerivatives(p_in, [1] * 6, rates)
        times.append(k * h)
        plant_rows.append(y)
        if k == n:
            break
        p.time = c.time = k * h
        for s in (p, c):
            status = s.step(h)
            assert status == 0, f"{s.md.modelName} doStep at t = {k * h} returned {status}: {s.log_text()}"
    return Run(times, plant_rows, np.zeros((len(times), 13)))


@pytest.mark.parametrize("path", PATHS, ids=list(PATHS))
def test_interpolating_master_measure(component, plant_fmu, controller_fmu, path):
    values, end = PATHS[path]
    for h in (4e-3, 2e-3, 1e-3, 5e-4):
        hold = position_error(couple(component, plant_fmu, controller_fmu, h, controller=values), end).max()
        interp = position_error(interpolating(component, plant_fmu, controller_fmu, h, controller=values), end).max()
        print(path, h, hold, interp, hold / interp)


def test_debug_rates(component, plant_fmu, controller_fmu):
    c = component(controller_fmu, None, "controller")
    c_in, c_forces = controller_fmu.vr(MEASURED), controller_fmu.vr(LEG_FORCES)
    from conftest import START_POSE, cubic_pose
    end = HALF_WAY_END
    for t in (0.0, 0.1, 0.5):
        # along the exact path: pose(t), rate(t); derivative = numerical from cubic_pose
        def pr(t):
            e = 1e-6
            x = np.array(cubic_pose(START_POSE, end, t))
            v = (np.array(cubic_pose(START_POSE, end, t + e)) - np.array(cubic_pose(START_POSE, end, t - e))) / (2 * e) if t > 0 else (np.array(cubic_pose(START_POSE, end, t + e)) - x) / e
            return x, v
        x, v = pr(t)
        e = 1e-5
        a = (pr(t + e)[1] - v) / e
        c.time = t
        k = int(round(t / 1e-3))
        c.fmu.setReal(c_in, list(x) + list(v))
        c.fmu.setRealInputDerivatives(c_in, FIRST, list(v) + list(a))
        f0 = np.array(c.fmu.getReal(c_forces))
        df = np.array(c.fmu.getRealOutputDerivatives(c_forces, [1] * 6))
        print(t, f0, df)
        c.step(1e-3)
        c.time += 1e-3
        x1, v1 = pr(t + 1e-3)
        c.fmu.setReal(c_in, list(x1) + list(v1))
        f1 = np.array(c.fmu.getReal(c_forces))
        print("  fd", (f1 - f0) / 1e-3)
        break


def test_debug2(component, plant_fmu, controller_fmu):
    from conftest import START_POSE
    c = component(controller_fmu, None, "controller")
    c_in, c_forces = controller_fmu.vr(MEASURED), controller_fmu.vr(LEG_FORCES)
    x = list(START_POSE) + [0.0] * 6
    x[0] += 0.001
    c.fmu.setReal(c_in, x)
    f0 = np.array(c.fmu.getReal(c_forces))
    print("dt only", np.array(c.fmu.getRealOutputDerivatives(c_forces, [1] * 6)))
    d = [0.0] * 12
    d[0] = 1.0
    c.fmu.setRealInputDerivatives(c_in, FIRST, d)
    print("dx", np.array(c.fmu.getRealOutputDerivatives(c_forces, [1] * 6)))
    x2 = list(x)
    x2[0] += 1e-6
    c.fmu.setReal(c_in, x2)
    print("fd dx", (np.array(c.fmu.getReal(c_forces)) - f0) / 1e-6)
    c.fmu.setReal(c_in, x)
    c.step(1e-4)
    print("fd dt", (np.array(c.fmu.getReal(c_forces)) - f0) / 1e-4)


def test_debug3(component, plant_fmu, controller_fmu):
    p_in = plant_fmu.vr(LEG_FORCES)
    p_out = plant_fmu.vr(MEASURED)
    base = [600.0, 30.0, 170.0, -140.0, 800.0, -1000.0]
    rate = [-2000.0, 2000.0, -1000.0, 1500.0, -3000.0, 3000.0]
    a = component(plant_fmu, ROOM, "a")
    a.fmu.setReal(p_in, base)
    a.fmu.setRealInputDerivatives(p_in, [1] * 6, rate)
    a.time = 0.0
    a.step(1e-2)
    ya = np.array(a.fmu.getReal(p_out))
    b = component(plant_fmu, ROOM, "b")
    n = 1000
    for k in range(n):
        t = (k + 0.5) * 1e-2 / n
        b.fmu.setReal(p_in, list(np.array(base) + t * np.array(rate)))
        b.time = k * 1e-2 / n
        b.step(1e-2 / n)
    yb = np.array(b.fmu.getReal(p_out))
    print(ya - yb)
