"""Stroke limits and the motion-reference-point outputs (docs/model.md, "Stroke limits"; README,
"Stroke limits and motion cues"). Expectations come from numpy alone: the legs of the planned path
by inverse kinematics with a bisected crossing, and the cues by finite differences of the path's
kinematics (R(c) from the Rodrigues formula of docs/model.md, "Rotation")."""

import re

import numpy as np
import pytest
from conftest import START_POSE, Geometry, cubic_pose, existing
from fmpy import simulate_fmu
from fmpy.fmi2 import fmi2Discard, fmi2Error, fmi2Terminated, fmi2Warning
from srspm.reference import HALFWAY_END_POSE, rotation

STROKE_MAX = 2.28  # inside the half-way path's range (its longest leg reaches 2.3082 m)
MRP = (0.1, -0.2, 0.3)
TIME = re.compile(r"leg (\d) left its stroke at t = ([0-9.]+) s")


def path_legs(t):
    return Geometry().lengths(cubic_pose(START_POSE, HALFWAY_END_POSE, t))


def crossing(limit=STROKE_MAX):
    """The first leg (1-based) of the half-way path to reach `limit`, and when (bisection to 1e-14 s)."""
    ts = np.linspace(0.0, 1.0, 1001)
    k = next(i for i, t in enumerate(ts) if path_legs(t).max() > limit)
    lo, hi = ts[k - 1], ts[k]
    while hi - lo > 1e-14:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if path_legs(mid).max() <= limit else (lo, mid)
    return int(np.argmax(path_legs(hi))) + 1, hi


def stroke_messages(messages):
    return [(int(m.group(1)), float(m.group(2))) for m in map(TIME.search, messages) if m]


def test_a_leg_leaving_its_stroke_discards_at_the_path_crossing(new_slave):
    leg, t_ref = crossing()
    sp = new_slave()
    assert sp.initialize({"leg.stroke.max": STROKE_MAX}) == fmi2Warning
    warned = stroke_messages(m for s, _, m in sp.messages if s == fmi2Warning)
    assert warned and warned[0][0] == leg and abs(warned[0][1] - t_ref) < 1e-9, (warned, leg, t_ref)
    times, rows, status = sp.run_until_stopped(1.0, names=["stroke.margin", f"leg[{leg}].length"])
    assert status == fmi2Discard
    assert sp.fmu.getBooleanStatus(fmi2Terminated) is True
    (got_leg, got_t), = stroke_messages([sp.messages[-1][2]])
    assert got_leg == leg
    assert abs(got_t - t_ref) < 1e-9, f"crossing at {got_t!r}, numpy {t_ref!r}: {got_t - t_ref:.2e} s"
    assert times[-1] <= t_ref < times[-1] + 1e-3
    # The margin is the distance to the limit while inside: leg `leg` is the closest to it.
    np.testing.assert_allclose(rows[-1, 0], STROKE_MAX - rows[-1, 1], rtol=0, atol=1e-12)
    assert np.all(rows[:, 0] > 0)


def test_the_velocity_limit_discards_where_the_path_reaches_it(new_slave):
    vmax = 0.1

    def fastest(t, h=1e-6):
        return np.abs((path_legs(t + h) - path_legs(t - h)) / (2 * h)).max()

    lo, hi = 0.0, 0.5
    while hi - lo > 1e-12:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if fastest(mid) <= vmax else (lo, mid)
    sp = new_slave()
    sp.initialize({"leg.velocity.max": vmax})
    _, _, status = sp.run_until_stopped(1.0, names=["stroke.margin"])
    assert status == fmi2Discard
    message = sp.messages[-1][2]
    assert "velocity limit" in message, message
    t = float(TIME.search(message).group(2))
    # Located linearly in |l̇| inside an integrator step.
    assert abs(t - hi) < 1e-5, (t, hi)


def test_model_exchange_terminates_at_the_crossing():
    leg, t_ref = crossing()
    messages = []

    def logger(component, instance, status, category, message):
        messages.append(message.decode())

    result = simulate_fmu(
        str(existing("StewartPlatform.fmu")),
        fmi_type="ModelExchange",
        stop_time=1.0,
        output_interval=1e-3,
        start_values={"leg.stroke.max": STROKE_MAX},
        output=["stroke.margin"],
        solver="CVode",
        relative_tolerance=1e-10,
        debug_logging=True,
        logger=logger,
    )
    assert abs(result["time"][-1] - t_ref) < 1e-6, (result["time"][-1], t_ref)
    terminating = [m for m in messages if "terminating" in m]
    assert terminating and f"leg {leg} left its stroke" in terminating[0], terminating


def test_the_plant_discards_when_a_leg_leaves_its_stroke(component, plant_fmu):
    """Unforced, the plant falls; with the stroke's lower limit just below its shortest leg it stops
    when that leg reaches it, between the last good step and the next."""
    shortest = Geometry().lengths(START_POSE).min()
    plant = component(plant_fmu, {"leg.stroke.min": shortest - 0.01})
    times, rows, status = plant.run_until_stopped(0.5, names=["stroke.margin", "leg[1].length"])
    assert status == fmi2Discard
    assert plant.fmu.getBooleanStatus(fmi2Terminated) is True
    (leg, t), = stroke_messages([plant.messages[-1][2]])
    assert leg == 1 and times[-1] <= t <= times[-1] + 1e-3
    assert 0 < rows[-1, 0] < 0.01


def cue_outputs():
    return (
        [f"mrp.specific_force.{a}" for a in "xyz"]
        + [f"platform.omega.{a}" for a in "xyz"]
        + [f"platform.alpha.{a}" for a in "xyz"]
    )


def finite_difference_cues(pose_at, t, h, mrp, g=9.81):
    """(specific force, ω, α) in the platform frame from central differences of p + R r and R."""
    def point(s):
        x = pose_at(s)
        return np.asarray(x[:3]) + rotation(x[3:]) @ np.asarray(mrp)

    def omega(s):
        R = rotation(pose_at(s)[3:])
        w = R.T @ (rotation(pose_at(s + h)[3:]) - rotation(pose_at(s - h)[3:])) / (2 * h)  # Rᵀ Ṙ = [ω]×
        return np.array([w[2, 1], w[0, 2], w[1, 0]])

    a = (point(t + h) - 2 * point(t) + point(t - h)) / h**2
    R = rotation(pose_at(t)[3:])
    specific = R.T @ (a - np.array([0.0, 0.0, -g]))
    alpha = (omega(t + h) - omega(t - h)) / (2 * h)
    return np.concatenate([specific, omega(t), alpha])


def test_cues_match_finite_differences_of_the_path(slave):
    mrp = dict(zip(["mrp.x", "mrp.y", "mrp.z"], MRP))
    sp = slave(mrp)
    rows = sp.run_to(0.7, names=cue_outputs())
    for t in (0.2, 0.45, 0.7):
        got = rows[int(round(t / 1e-3)) - 1]
        expected = finite_difference_cues(lambda s: cubic_pose(START_POSE, HALFWAY_END_POSE, s), t, 1e-4, MRP)
        scale = np.abs(expected).reshape(3, 3).max(axis=1).repeat(3)
        worst = np.max(np.abs(got - expected) / scale)
        assert worst < 1e-6, (t, worst, got, expected)


def test_the_plants_cues_match_finite_differences_of_its_motion(component, plant_fmu):
    """Under constant leg forces and an initial spin the plant's own pose, stepped finely, is
    differenced; the cues at the middle step agree to the differences' accuracy."""
    names = ["pose.x", "pose.y", "pose.z", "pose.c1", "pose.c2", "pose.c3"]
    start = {"initial.rate.c1": 0.3, "initial.rate.c2": -0.2, "initial.rate.z": 0.05, "tolerance": 1e-12}
    start = {k: v for k, v in start.items() if k in plant_fmu.vars}
    forces = {f"force[{i}]": 1000.0 + 50.0 * i for i in range(1, 7)}
    plant = component(plant_fmu, {**start, **forces, **dict(zip(["mrp.x", "mrp.y", "mrp.z"], MRP))})
    h = 1e-3
    poses, cues = [], []
    for _ in range(5):  # poses[k] at t = (k + 1) h; the centre is t = 3 h
        assert plant.step(h) in (0, 1)
        poses.append(plant.get(names))
        cues.append(plant.get(cue_outputs()))
    expected = finite_difference_cues(lambda s: poses[int(round(s / h)) - 1], 3 * h, h, MRP)
    scale = np.abs(expected).reshape(3, 3).max(axis=1).repeat(3)
    # Central differences at h = 1 ms: O(h²) ≈ 1e-6 of the scale; α from ω at ±h, h² in it too.
    worst = np.max(np.abs(cues[2] - expected) / scale)
    assert worst < 2e-4, (worst, cues[2], expected)


BAD = [
    ("leg.stroke.min", 0.0), ("leg.stroke.min", -1.0), ("leg.stroke.min", 2e3),
    ("leg.stroke.max", 1.5), ("leg.stroke.max", 2e3),
    ("leg.velocity.max", -0.5), ("leg.velocity.max", 1e4),
    ("mrp.x", 2e3), ("mrp.y", -2e3), ("mrp.z", 1e300),
]
NON_FINITE = [(n, v) for n in ["leg.stroke.min", "leg.stroke.max", "leg.velocity.max", "mrp.x", "mrp.y", "mrp.z"]
              for v in (float("nan"), float("inf"), -float("inf"))]
FMUS = ["StewartPlatform.fmu", "StewartPlatformPlant.fmu", "StewartPlatformController.fmu"]


@pytest.mark.parametrize("fmu", FMUS)
@pytest.mark.parametrize("name, value", BAD + NON_FINITE)
def test_bad_values_are_refused_naming_the_parameter(fmu, name, value, tmp_path):
    from srspm.fmu import Packaged, status_of

    packaged = Packaged(existing(fmu), str(tmp_path))
    if name not in packaged.vars:
        assert name.startswith("mrp.") and fmu == "StewartPlatformController.fmu"
        return
    s = packaged.slave()
    try:
        s.fmu.setupExperiment(startTime=0.0)
        set_status = status_of(s.fmu.setReal, [packaged.vr(name)], [value])
        if set_status < fmi2Error:
            s.fmu.enterInitializationMode()
            assert status_of(s.fmu.exitInitializationMode) == fmi2Error
        assert name in s.log_text(min_status=fmi2Error), s.log_text()
    finally:
        s.close()


@pytest.mark.parametrize("fmu", FMUS)
def test_a_lower_limit_above_the_upper_is_refused_naming_both(fmu, tmp_path):
    from srspm.fmu import Packaged

    packaged = Packaged(existing(fmu), str(tmp_path))
    s = packaged.slave()
    try:
        assert s.initialize({"leg.stroke.min": 2.5}) == fmi2Error
        errors = s.log_text(min_status=fmi2Error)
        assert "leg.stroke.max" in errors and "lower limit (2.5)" in errors, errors
    finally:
        s.close()
