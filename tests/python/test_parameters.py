"""Parameters reach the model: a heavier platform raises the static leg forces exactly as statics
predicts (checked against a Jacobian computed in numpy from the geometry of docs/model.md, "Geometry");
two instances with different parameters live side by side in one process; invalid parameters are
refused with a message naming the parameter: by fmi2SetReal outside the declared range, at
fmi2ExitInitializationMode where they do not fit the others."""

import numpy as np
import pytest
from fmpy.fmi2 import fmi2Error
from fmpy.fmi1 import FMICallException

from conftest import START_POSE, forces

RESTING = {
    "trajectory.end.x": START_POSE[0],
    "trajectory.end.y": START_POSE[1],
    "trajectory.end.z": START_POSE[2],
    "trajectory.end.c1": START_POSE[3],
    "trajectory.end.c2": START_POSE[4],
    "trajectory.end.c3": START_POSE[5],
}
PLATFORM_MASS = 24.5846
G = 9.81


def test_resting_platform_holds_still_with_constant_forces(simulate):
    r = simulate(RESTING)
    f = forces(r)
    np.testing.assert_allclose(f, np.broadcast_to(f[0], f.shape), rtol=1e-12, atol=0)
    assert r["error.position"].max() == 0.0 and r["error.orientation"].max() == 0.0


def test_massless_legs_carry_exactly_the_platform_weight(simulate, geometry):
    # Leg masses must be > 0; 1e-9 kg legs add at most ~1e-7 N.
    f = forces(simulate({**RESTING, "leg.lower.mass": 1e-9, "leg.upper.mass": 1e-9}, stop_time=0.01))
    expected = np.linalg.solve(geometry.jacobian(START_POSE).T, [0.0, 0.0, PLATFORM_MASS * G, 0.0, 0.0, 0.0])
    np.testing.assert_allclose(f[0], expected, rtol=0, atol=1e-6)


def test_heavier_platform_raises_static_forces_as_statics_predicts(simulate, geometry):
    dm = 10.0
    base = forces(simulate(RESTING, stop_time=0.1))
    heavy = forces(simulate({**RESTING, "platform.mass": PLATFORM_MASS + dm}, stop_time=0.1))
    J = geometry.jacobian(START_POSE)
    expected = np.linalg.solve(J.T, [0.0, 0.0, dm * G, 0.0, 0.0, 0.0])
    for k in (0, -1):
        np.testing.assert_allclose(heavy[k] - base[k], expected, rtol=1e-10, atol=1e-9)


def test_zero_gravity_needs_no_leg_forces_at_rest(simulate):
    zero_g = forces(simulate({**RESTING, "gravity": 0.0}, stop_time=0.01))
    np.testing.assert_allclose(zero_g, 0.0, rtol=0, atol=1e-9)


@pytest.mark.parametrize(
    "name, value",
    [("platform.mass", -1.0), ("trajectory.duration", 0.0), ("control.kp", -5.0), ("geometry.r_b", 0.0)],
)
def test_bad_parameter_is_refused_by_fmi2SetReal_naming_it_and_the_declared_bound(new_slave, variables, name, value):
    sp = new_slave()
    with pytest.raises(FMICallException) as refused:
        sp.initialize({name: value})
    assert refused.value.status == fmi2Error
    errors = sp.log_text(min_status=fmi2Error)
    assert "fmi2SetReal" in errors and name in errors, errors
    assert f"below min = {variables[name].min}" in errors, errors


def test_a_parameter_refused_for_another_is_refused_at_exit_initialization_naming_it(new_slave):
    # Each moment is in its range; Izz is more than Ixx + Iyy, which no rigid body has.
    sp = new_slave()
    assert sp.initialize({"platform.Izz": 10.0}) == fmi2Error
    errors = sp.log_text(min_status=fmi2Error)
    assert "fmi2ExitInitializationMode" in errors and "platform.Izz" in errors, errors


OFFSET = {"initial.offset.z": 0.02, "initial.offset.c1": 0.01}
A = {**OFFSET, "control.kp": 500.0, "control.kv": 2 * np.sqrt(500.0)}
B = {**OFFSET, "platform.mass": PLATFORM_MASS + 10.0}


def test_two_instances_with_different_parameters_run_side_by_side(slave):
    alone_a = slave(A, name="a_alone").run_to(0.5)
    alone_b = slave(B, name="b_alone").run_to(0.5)
    a, b = slave(A, name="a"), slave(B, name="b")
    rows_a, rows_b = [], []
    for _ in range(500):
        assert a.step() == 0 and b.step() == 0
        rows_a.append(a.get())
        rows_b.append(b.get())
    np.testing.assert_array_equal(np.array(rows_a), alone_a)
    np.testing.assert_array_equal(np.array(rows_b), alone_b)
    # And the two differ: the parameters did reach each instance.
    assert np.abs(alone_a - alone_b).max() > 1.0
