"""StewartPlatform.fmu and StewartPlatformPlant.fmu as FMI 2.0 Model Exchange, driven by fmpy's own
integrators and checked against the Co-Simulation runs of the same binary (its Dormand–Prince at
tolerance 1e-10), against Euler's first order, against the singularity the numpy model finds on the
paper's path, and against the controller's static forces; and their exact directional derivatives
against central differences of fmi2GetDerivatives."""

import ctypes
import shutil

import numpy as np
import pytest
from conftest import (
    FORCES,
    LEG_FORCES,
    PAPER_END,
    POSE,
    POSE_RATE,
    START_POSE,
    STEP,
    Geometry,
    det_sign_change,
    existing,
)
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Model

PLATFORM = "StewartPlatform.fmu"
PLANT = "StewartPlatformPlant.fmu"
COMPARED = POSE + FORCES


def run(name, fmi_type, start_values=None, stop_time=1.0, **kwargs):
    return simulate_fmu(
        str(existing(name)),
        fmi_type=fmi_type,
        stop_time=stop_time,
        output_interval=STEP,
        start_values=dict(start_values or {}),
        output=COMPARED if name == PLATFORM else POSE + POSE_RATE,
        **kwargs,
    )


def before_events(result):
    """One row per output time: fmpy records a time event twice, before and after the event
    update; the first is what a co-simulation step ending there shows (the sample not yet taken)."""
    _, first = np.unique(result["time"], return_index=True)
    return result[np.sort(first)]


def worst_relative(cs, me, names):
    """max |me − cs| / |cs| over every name and output time before t_f (where the path's
    acceleration jumps); the times must agree. Where a leg force crosses zero (leg 2 does on the
    half-way path, near t = 0.1 s) its error is taken relative to 1 % of the largest leg force
    instead: a relative error of a value passing through zero means nothing."""
    cs, me = before_events(cs), before_events(me)
    n = len(cs) - 1
    assert len(me) >= n and np.array_equal(me["time"][:n], cs["time"][:n])
    peak = max(np.max(np.abs(cs[k][:n])) for k in FORCES)

    def relative(k):
        a, b = cs[k][:n], me[k][:n]
        floor = 1e-2 * peak if k in FORCES else 0.0
        return np.max(np.abs(b - a) / np.maximum(np.abs(a), floor))

    return max(relative(k) for k in names)


@pytest.mark.parametrize("sampling", [{}, {"control.sample_period": 1e-3}], ids=["continuous", "sampled-1ms"])
def test_cvode_agrees_with_co_simulation(sampling):
    cs = run(PLATFORM, "CoSimulation", sampling)
    me = run(PLATFORM, "ModelExchange", sampling, solver="CVode", relative_tolerance=1e-10)
    assert worst_relative(cs, me, COMPARED) < 1e-5


def test_euler_error_is_first_order_in_the_step():
    stop = 0.1
    cs = run(PLATFORM, "CoSimulation", stop_time=stop)

    def error(h):
        # fmpy's Euler takes one step per output interval: sample every h, compare every 1 ms.
        me = simulate_fmu(str(existing(PLATFORM)), fmi_type="ModelExchange", stop_time=stop,
                          solver="Euler", step_size=h, output_interval=h, output=FORCES)
        me = before_events(me)[:: int(round(STEP / h))]
        n = len(cs) - 1
        assert np.allclose(me["time"][:n], cs["time"][:n], atol=1e-12)
        return max(np.max(np.abs(me[k][:n] - cs[k][:n])) / np.max(np.abs(cs[k][:n])) for k in FORCES)

    coarse, fine = error(1e-5), error(5e-6)
    assert 1e-9 < fine < coarse < 1e-2
    assert 1.6 < coarse / fine < 2.5, (coarse, fine)


def test_the_paper_path_terminates_at_the_singularity():
    """The actuated law without a force limit: the state event of det J ends the run with
    terminateSimulation where the numpy model's det J changes sign (docs/model.md, "Findings")."""
    messages = []

    def logger(component, instance, status, category, message):
        messages.append(message.decode())

    result = run(
        PLATFORM,
        "ModelExchange",
        {**PAPER_END, "control.mode": 1},
        solver="CVode",
        relative_tolerance=1e-10,
        debug_logging=True,
        logger=logger,
    )
    end = result["time"][-1]
    crossing = det_sign_change(Geometry(), START_POSE, START_POSE[:3] + tuple(PAPER_END.values()))
    assert abs(end - 0.7662) < 1e-3
    assert abs(end - crossing) < 1e-3
    assert any("terminating at t = 0.766" in m and "cond J" in m for m in messages), messages


def test_formulation_2_is_refused_with_the_reason():
    messages = []

    def logger(component, instance, status, category, message):
        messages.append(message.decode())

    with pytest.raises(Exception):
        run(PLATFORM, "ModelExchange", {"model.formulation": 2}, logger=logger)
    text = "\n".join(messages)
    assert "cannot project" in text and "model.formulation = 1" in text, text


def test_the_plant_holds_still_under_the_controllers_static_forces(component, controller_fmu):
    """The controller on a path that stays at the start pose gives the static forces; the plant
    in Model Exchange, given them, does not move."""
    at_rest = {f"trajectory.end.{k}": v for k, v in zip(["x", "y", "z", "c1", "c2", "c3"], START_POSE)}
    controller = component(controller_fmu, at_rest)
    controller.fmu.setReal(controller_fmu.vr(POSE + POSE_RATE), list(START_POSE) + [0.0] * 6)
    forces = controller.get(LEG_FORCES)
    assert np.all(np.abs(forces) > 1.0)  # gravity is held
    result = run(PLANT, "ModelExchange", dict(zip(LEG_FORCES, forces)), stop_time=0.2, solver="CVode",
                 relative_tolerance=1e-10)
    drift = max(np.max(np.abs(result[k] - x0)) for k, x0 in zip(POSE, START_POSE))
    assert drift < 1e-9
    # and with 1 % more force on leg 1 it does move: the test can fail
    pushed = dict(zip(LEG_FORCES, forces * np.array([1.01, 1, 1, 1, 1, 1])))
    moved = run(PLANT, "ModelExchange", pushed, stop_time=0.2, solver="CVode", relative_tolerance=1e-10)
    assert max(np.max(np.abs(moved[k] - x0)) for k, x0 in zip(POSE, START_POSE)) > 1e-6


@pytest.mark.parametrize("name", [PLATFORM, PLANT])
def test_the_states_and_derivatives_are_declared(name):
    md = read_model_description(str(existing(name)))
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.numberOfEventIndicators == 3  # det J, the stroke margin, the velocity margin
    by_index = md.modelVariables
    derivatives = [d.variable for d in md.derivatives]
    assert [d.name for d in derivatives] == POSE_RATE + [n.replace("pose_rate", "pose_acc") for n in POSE_RATE]
    assert [d.derivative.name for d in derivatives] == POSE + POSE_RATE
    assert all(v.variability == "continuous" and v.type == "Real" for v in by_index if v.derivative)


PLANT_FORCES = [900.0, 40.0, 170.0, -140.0, 800.0, -970.0]


def richardson(f, h):
    """f'(0) by central differences at h, h/2, h/4 extrapolated twice (error O(h^6))."""
    d1, d2, d4 = ((f(s) - f(-s)) / (2 * s) for s in (h, h / 2, h / 4))
    r1, r2 = (4 * d2 - d1) / 3, (4 * d4 - d2) / 3
    return (16 * r2 - r1) / 15


@pytest.mark.parametrize("name", [PLATFORM, PLANT])
def test_directional_derivatives_are_exact(name):
    """fmi2GetDirectionalDerivative of every derivative along every state (and the plant's leg
    forces) at a state off the path and moving: within 1e-6 of a fourth-order central difference
    (relative to the column's largest entry), and within 1e-9 of a Richardson-extrapolated one
    (the difference's own error: about 1e-11 is measured, and printed)."""
    path = str(existing(name))
    md = read_model_description(path)
    unzipdir = extract(path)
    fmu = FMU2Model(guid=md.guid, unzipDirectory=unzipdir,
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName="directional")
    vr = {v.name: v.valueReference for v in md.modelVariables}
    forces = dict(zip(LEG_FORCES, PLANT_FORCES)) if name == PLANT else {}
    try:
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        for k, v in forces.items():
            fmu.setReal([vr[k]], [v])
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        fmu.enterContinuousTimeMode()
        pointer = ctypes.POINTER(ctypes.c_double)
        x = np.zeros(12)
        fmu.getContinuousStates(x.ctypes.data_as(pointer), 12)
        offset = np.array([0.004, -0.003, 0.005, 0.01, -0.02, 0.015, 0.05, -0.04, 0.03, 0.2, -0.1, 0.15])
        y = x + offset

        def derivatives(z):
            dx = np.zeros(12)
            fmu.setContinuousStates(np.ascontiguousarray(z).ctypes.data_as(pointer), 12)
            fmu.getDerivatives(dx.ctypes.data_as(pointer), 12)
            return dx

        unknowns = [d.variable.valueReference for d in md.derivatives]
        states = [d.variable.derivative.name for d in md.derivatives]
        columns = [(k, 1e-4, lambda s, j=j: derivatives(y + s * np.eye(12)[j])) for j, k in enumerate(states)]

        def pushed(k, s):
            fmu.setReal([vr[k]], [forces[k] + s])
            return derivatives(y)

        columns += [(k, 10.0, lambda s, k=k: pushed(k, s)) for k in forces]
        closeness = 0.0
        for known, h, f in columns:
            derivatives(y)
            exact = np.array(fmu.getDirectionalDerivative(unknowns, [vr[known]], [1.0]))
            fourth = (-f(2 * h) + 8 * f(h) - 8 * f(-h) + f(-2 * h)) / (12 * h)
            high = richardson(f, 10 * h)
            f(0.0)
            scale = np.max(np.abs(fourth))
            assert scale > 0, known
            assert np.max(np.abs(exact - fourth)) <= 1e-6 * scale, (known, exact, fourth)
            closeness = max(closeness, np.max(np.abs(exact - high)) / scale)
        print(f"{name}: exact directional derivatives within {closeness:.1e} of a Richardson-extrapolated "
              "difference (relative to each column's scale)")
        assert closeness < 1e-9
        fmu.terminate()
    finally:
        fmu.freeInstance()
        shutil.rmtree(unzipdir, ignore_errors=True)
