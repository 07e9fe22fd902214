"""The external target, the payload and the external wrench (docs/model.md, "External target" and
"Payload and wrench"; README, "Target, payload and wrench"). Expectations come from numpy alone:
the target's sine in closed form, and the leg forces from a Newton–Euler sum over the bodies
(srspm.reference.newton_euler_leg_forces: d'Alembert's principle body by body, every body's motion
from the inverse kinematics by finite differences), which shares nothing with the model's equations."""

import math

import numpy as np
import pytest
from conftest import CONTROLLER_FMU, FORCES, LEG_FORCES, PLANT_FMU, POSE, POSE_RATE, REFERENCE, START_POSE, STEP
from conftest import Geometry, cubic_pose, existing
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2Discard, fmi2Error, fmi2OK
from srspm.reference import HALFWAY_END_POSE, KP, KV, newton_euler_leg_forces, rodrigues, rotation, turn

POSE_ACC = [n.replace("pose", "pose_acc") for n in POSE]
TARGET = [n.replace("pose", "target") for n in POSE]
TARGET_RATE = [n.replace("pose", "target_rate") for n in POSE]
TARGET_ACC = [n.replace("pose", "target_acc") for n in POSE]
WRENCH_NAMES = [f"payload.{k}.{a}" for k in ("force", "moment") for a in "xyz"]

PAYLOAD = {
    "payload.mass": 35.0,
    "payload.com.x": 0.12,
    "payload.com.y": -0.07,
    "payload.com.z": 0.30,
    "payload.Ixx": 1.6,
    "payload.Iyy": 1.9,
    "payload.Izz": 1.1,
    "payload.Ixy": 0.08,
    "payload.Ixz": -0.05,
    "payload.Iyz": 0.06,
}
WRENCH = dict(zip(WRENCH_NAMES, (80.0, -50.0, -200.0, 15.0, -10.0, 6.0)))

# The sine target: heave 4 cm and roll 0.05 rad at 1.5 Hz, from rest at the paper's start pose.
HEAVE, ROLL, FREQ = 0.04, 0.05, 1.5


def params_of(variables, extra=()):
    """The FMU's parameters by name (defaults from its model description, then `extra`)."""
    out = {n: float(v.start) for n, v in variables.items() if v.causality == "parameter" and v.type == "Real"}
    out.setdefault("payload.mass", 0.0)
    out.update(extra)
    return out


def sine_target(t):
    """x_d(t): z0 + A (1 − cos 2πft)/2, and the start orientation rolled by Θ (1 − cos 2πft)/2 about
    the base x axis; returned as pose (Rodrigues), with ẋ_d and ẍ_d by central differences of it."""
    def pose(t):
        s = 0.5 * (1.0 - math.cos(2.0 * math.pi * FREQ * t))
        x = np.array(START_POSE, dtype=float)
        x[2] += HEAVE * s
        x[3:] = rodrigues(turn(np.array([ROLL * s, 0.0, 0.0])) @ rotation(START_POSE[3:]))
        return x

    h = 1e-4
    p = [pose(t + k * h) for k in (-2, -1, 0, 1, 2)]
    rate = (p[0] - 8 * p[1] + 8 * p[3] - p[4]) / (12 * h)
    acc = (-p[0] + 16 * p[1] - 30 * p[2] + 16 * p[3] - p[4]) / (12 * h * h)
    return p[2], rate, acc


def top_joint_error(geometry, pose, target):
    return np.abs(geometry.tops(pose) - geometry.tops(target)).max()


def test_a_heave_and_roll_sine_given_through_fmpys_input_tracks_to_1e_4_m(fmu_path, geometry):
    times = np.arange(0.0, 2.0 + STEP / 2, STEP)
    columns = [sine_target(t) for t in times]
    signal = np.zeros(len(times), dtype=[("time", float)] + [(n, float) for n in TARGET + TARGET_RATE + TARGET_ACC])
    signal["time"] = times
    for k, names in enumerate((TARGET, TARGET_RATE, TARGET_ACC)):
        for i, n in enumerate(names):
            signal[n] = [c[k][i] for c in columns]
    r = simulate_fmu(
        fmu_path,
        stop_time=2.0,
        output_interval=STEP,
        start_values={"trajectory.source": 2},
        input=signal,
        output=POSE + REFERENCE + ["error.position", "error.orientation"],
    )
    pose = np.column_stack([r[n] for n in POSE])
    reference = np.column_stack([r[n] for n in REFERENCE])
    truth = np.array([sine_target(t)[0] for t in r["time"]])
    worst = max(top_joint_error(geometry, p, x) for p, x in zip(pose, truth))
    assert worst <= 1e-4, f"top joints {worst:.3e} m from the sine target"
    # Inside its tolerance: the target's acceleration lags by h/2 over a step, held by the PD at
    # jerk·h/(2 kp), jerk = A (2πf)³ / 2 for the heave: the error is of that order, not more.
    lag = HEAVE * (2 * math.pi * FREQ) ** 3 / 2 * STEP / (2 * KP)
    assert np.max(np.abs(pose[:, 2] - truth[:, 2])) < 3 * lag
    # reference.* is the target in use: the step's polynomial at its end, the sine but for h³ jerk/6.
    assert np.abs(reference - truth).max() < 1e-7
    assert r["error.position"].max() <= 1e-4


def test_the_controller_fmu_follows_the_target_inputs_with_acceleration_feed_forward(controller_fmu, component):
    """Eq 21 with the target's acceleration fed forward, through the Newton–Euler forces (payload
    and measured wrench in the controller's model)."""
    c = component(controller_fmu, {"trajectory.source": 2, **PAYLOAD})
    params = params_of(controller_fmu.vars, PAYLOAD)
    geometry = Geometry()
    rng = np.random.default_rng(4)
    for t in (0.0, 0.013, 0.021):
        x_d, xd_d, xdd_d = sine_target(0.3 + t)
        x = x_d + rng.uniform(-2e-3, 2e-3, 6)
        x_dot = xd_d + rng.uniform(-1e-2, 1e-2, 6)
        wrench = rng.uniform(-100.0, 100.0, 6)
        c.set(dict(zip(TARGET + TARGET_RATE + TARGET_ACC, np.concatenate([x_d, xd_d, xdd_d]))))
        c.set(dict(zip(POSE + POSE_RATE, np.concatenate([x, x_dot]))))
        c.set(dict(zip(WRENCH_NAMES, wrench)))
        got = c.get(LEG_FORCES)
        x_ddot = xdd_d + KV * (xd_d - x_dot) + KP * (x_d - x)  # eq 21 in the pose coordinates
        expected = newton_euler_leg_forces(geometry, params, x, x_dot, x_ddot, wrench)
        rel = np.abs(got - expected).max() / np.abs(expected).max()
        assert rel <= 1e-6, (t, got, expected, rel)
        assert c.step(0.01) == fmi2OK


@pytest.mark.parametrize(
    "loads",
    [PAYLOAD, WRENCH, {**PAYLOAD, **WRENCH}, {**PAYLOAD, **WRENCH, "control.payload_known": False}],
    ids=["payload", "wrench", "both", "both-unknown"],
)
def test_leg_forces_match_a_newton_euler_sum_over_the_bodies(new_slave, variables, loads):
    """At every 50th step of the half-way path, the forces the loop applies give the pose the
    acceleration pose_acc.*: the Newton–Euler forces of (pose, pose_rate, pose_acc) are the same."""
    sp = new_slave()
    params = {k: v for k, v in loads.items() if not k.startswith("payload.force") and not k.startswith("payload.moment")}
    assert sp.initialize(params) in (0, 1), sp.log_text()
    sp.set({k: v for k, v in loads.items() if k in WRENCH_NAMES})
    wrench = np.array([loads.get(n, 0.0) for n in WRENCH_NAMES])
    model = params_of(variables, {k: v for k, v in loads.items() if k in PAYLOAD})
    geometry = Geometry()
    worst = 0.0
    for k in range(1, 1001):
        assert sp.step() == fmi2OK, sp.log_text()
        if k % 50:
            continue
        x, x_dot, x_ddot, f = (sp.get(n) for n in (POSE, POSE_RATE, POSE_ACC, FORCES))
        expected = newton_euler_leg_forces(geometry, model, x, x_dot, x_ddot, wrench)
        worst = max(worst, np.abs(f - expected).max() / np.abs(expected).max())
    assert worst <= 1e-6, worst


def test_the_plant_moves_under_the_payload_and_wrench_as_newton_euler_says(plant_fmu, component):
    plant = component(plant_fmu, PAYLOAD)
    params = params_of(plant_fmu.vars, PAYLOAD)
    geometry = Geometry()
    rng = np.random.default_rng(9)
    worst = 0.0
    for _ in range(5):
        forces = rng.uniform(200.0, 900.0, 6)
        wrench = rng.uniform(-150.0, 150.0, 6)
        plant.set(dict(zip(LEG_FORCES, forces)))
        plant.set(dict(zip(WRENCH_NAMES, wrench)))
        assert plant.step(0.02) == fmi2OK, plant.log_text()
        x, x_dot, x_ddot = (plant.get(n) for n in (POSE, POSE_RATE, POSE_ACC))
        back = newton_euler_leg_forces(geometry, params, x, x_dot, x_ddot, wrench)
        worst = max(worst, np.abs(back - forces).max() / np.abs(forces).max())
    assert worst <= 1e-6, worst


def test_the_paper_formulation_carries_the_payload_and_wrench(simulate):
    """The paper's 18 coordinates give the leg forces of the reduced form (checked against Newton–Euler
    above) along the whole path."""
    names = FORCES + POSE
    runs = [simulate({**PAYLOAD, **WRENCH, "model.formulation": f}, stop_time=1.0, output=names) for f in (1, 2)]
    f1, f2 = (np.column_stack([r[n] for n in FORCES]) for r in runs)
    assert np.abs(f2 - f1).max() / np.abs(f1).max() <= 1e-6
    bare = simulate({}, stop_time=1.0, output=FORCES)
    # The loads matter: hundreds of newtons on the legs.
    assert np.abs(f1 - np.column_stack([bare[n] for n in FORCES])).max() > 100.0


def test_an_unknown_payload_or_wrench_is_held_by_the_pd_alone(simulate):
    """Without them in its model the controller tracks to e ≈ load / (m kp), not 1e-9."""
    known = simulate({**PAYLOAD}, stop_time=1.0, output=["error.position"])["error.position"].max()
    for flag in ("control.payload_known", "control.wrench_feedforward"):
        loads = {**PAYLOAD, **WRENCH} if flag.endswith("feedforward") else PAYLOAD
        r = simulate({**loads, flag: False}, stop_time=1.0, output=["error.position"])
        assert r["error.position"].max() > 1e-4 > 1e3 * known, (flag, r["error.position"].max(), known)


# ----------------------------------------------------------------------------- bad values

BAD_PAYLOAD = [
    ("payload.mass", -1.0),
    ("payload.mass", 1e7),
    ("payload.com.x", 2e3),
    ("payload.com.y", -2e3),
    ("payload.com.z", 1e300),
    ("payload.Ixx", -0.5),
    ("payload.Iyy", 0.0),
    ("payload.Izz", 5.0),  # more than Ixx + Iyy
    ("payload.Ixy", 1.8),  # beyond sqrt(Ixx Iyy)
    ("payload.Ixz", -1.4),
    ("payload.Iyz", 1.5),
]


@pytest.mark.parametrize("name", [PLANT_FMU, CONTROLLER_FMU, "StewartPlatform.fmu"])
def test_bad_payload_parameters_are_refused_by_name(name, tmp_path):
    from srspm.fmu import Packaged

    fmu = Packaged(existing(name), str(tmp_path))

    def refused(start, named):
        # fmi2SetReal refuses what the row's range excludes; the rest, fmi2ExitInitializationMode.
        s = fmu.slave()
        try:
            try:
                status = s.initialize(start)
            except FMICallException as e:
                status = e.status
            assert status == fmi2Error, (start, status)
            assert named in s.log_text(), (named, s.log_text())
        finally:
            s.close()

    for param, value in BAD_PAYLOAD:
        refused({**PAYLOAD, param: value}, param)
    # A mass without inertia, and an inertia without mass.
    refused({"payload.mass": 5.0}, "payload.Ixx")
    refused({"payload.Izz": 0.3}, "payload.Izz")


@pytest.mark.parametrize("name", [PLANT_FMU, CONTROLLER_FMU, "StewartPlatform.fmu"])
def test_non_finite_and_out_of_range_inputs_are_refused_naming_the_input_and_the_time(name, tmp_path):
    from srspm.fmu import Packaged

    fmu = Packaged(existing(name), str(tmp_path))
    names = WRENCH_NAMES + ([] if name == PLANT_FMU else TARGET + TARGET_RATE + TARGET_ACC)
    s = fmu.slave()
    try:
        assert s.initialize({"trajectory.source": 2} if name != PLANT_FMU else {}) in (0, 1), s.log_text()
        for n in names:
            for bad in (float("nan"), float("inf"), -1e300):
                before = len(s.messages)
                with pytest.raises(FMICallException):
                    s.set({n: bad})
                said = " ".join(m for _, _, m in s.messages[before:])
                assert n in said and "at t = 0" in said, (n, bad, said)
        assert s.step() == fmi2OK, s.log_text()
    finally:
        s.close()
    if name == PLANT_FMU:
        return
    for bad_source in (0, 3):
        s = fmu.slave()
        try:
            with pytest.raises(FMICallException):
                s.set({"trajectory.source": bad_source})
            assert "trajectory.source" in s.log_text()
        finally:
            s.close()


def test_an_unreachable_target_discards_the_step_naming_the_inputs_and_the_time(new_slave):
    sp = new_slave()
    assert sp.initialize({"trajectory.source": 2}) in (0, 1), sp.log_text()
    assert sp.step() == fmi2OK
    sp.set({"target.z": START_POSE[2] + 3.0})  # every leg past its stroke
    assert sp.step() == fmi2Discard
    text = sp.messages[-1][2]
    assert "target.z = 4.704" in text and "t = 0.001" in text and "stroke" in text, text
    # A rate that takes it out of reach within the step is refused before it, at the step's end.
    sp = new_slave("rate")
    assert sp.initialize({"trajectory.source": 2}) in (0, 1), sp.log_text()
    assert sp.step() == fmi2OK
    sp.set({"target_rate.z": 900.0})
    assert sp.step() == fmi2Discard
    text = sp.messages[-1][2]
    assert "target_rate.z = 900" in text and "t = 0.002" in text, text
    # The loop kept its last good state.
    assert abs(sp.get(["pose.z"])[0] - START_POSE[2]) < 1e-9


def test_an_unreachable_initial_target_is_refused_at_initialization(new_slave):
    sp = new_slave()
    status = sp.initialize({"trajectory.source": 2, "target.c1": 1e5})
    assert status == fmi2Error
    assert "target" in sp.log_text()


def test_model_exchange_takes_the_target_into_the_derivatives_directly():
    """ẍ = ẍ_d + kv (ẋ_d − ẋ) + kp (x_d − x) at the state (actuated, the plant's own model)."""
    from ctypes import c_double

    from fmpy import extract
    from fmpy.fmi2 import FMU2Model

    path = str(existing("StewartPlatform.fmu"))
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Model(guid=md.guid, unzipDirectory=extract(path), modelIdentifier=md.modelExchange.modelIdentifier, instanceName="me")
    fmu.instantiate()
    try:
        fmu.setupExperiment(startTime=0.0)
        fmu.setInteger([vr["trajectory.source"]], [2])
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        fmu.enterContinuousTimeMode()
        x_d, xd_d, xdd_d = sine_target(0.2)
        # The inputs as an importer sets them at t = 0.2 (set at 0, the polynomial would have moved
        # on to 0.2: docs/model.md, "How a set target evolves").
        fmu.setTime(0.2)
        fmu.setReal([vr[n] for n in TARGET + TARGET_RATE + TARGET_ACC], list(np.concatenate([x_d, xd_d, xdd_d])))
        states, dx = (c_double * 12)(), (c_double * 12)()
        fmu.getContinuousStates(states, 12)
        fmu.getDerivatives(dx, 12)
        x, x_dot = np.array(states)[:6], np.array(states)[6:]
        expected = xdd_d + KV * (xd_d - x_dot) + KP * (x_d - x)
        np.testing.assert_allclose(np.array(dx)[6:], expected, rtol=1e-9, atol=1e-9 * np.abs(expected).max())
        # A target set later enters at once, without a step.
        fmu.setReal([vr["target.z"]], [x_d[2] + 1e-3])
        fmu.getDerivatives(dx, 12)
        assert abs(dx[8] - (expected[2] + KP * 1e-3)) < 1e-9 * abs(expected[2] + KP * 1e-3)
        # The directional derivatives by the inputs: kp, kv and 1 along target, target_rate, target_acc.
        der = vr["pose_acc.z"]
        for name, gain in (("target.z", KP), ("target_rate.z", KV), ("target_acc.z", 1.0), ("target.x", 0.0)):
            (d,) = fmu.getDirectionalDerivative([der], [vr[name]], [1.0])
            assert abs(d - gain) <= 1e-6 * max(gain, 1.0), (name, d, gain)
    finally:
        fmu.terminate()
        fmu.freeInstance()
