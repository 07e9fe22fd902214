"""StewartPlatformLoop.ssp (SSP 1.0: SystemStructure.ssd + resources/*.fmu) wires the plant and the
controller into the closed loop. It is schema-valid, its connections match the FMUs' variables, and two
SSP masters run it: DNV libcosim (CosimExecution.from_ssp_file) and fmpy.ssp.simulate_ssp. Each runs it
exactly as the same pair wired by hand under that master's connection timing, and the loop tracks."""

import subprocess
import sys

import numpy as np
import pytest
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import read_ssd

from conftest import LEG_FORCES, POSE, START_POSE
from test_coupling import HALF_WAY_END, MEASURED, couple, libcosim_pair, position_error, run_execution

NS = 1_000_000  # 1 ms


def test_the_ssd_is_valid_and_wires_the_closed_loop(ssp_path, plant_fmu, controller_fmu):
    ssd = read_ssd(ssp_path, validate=True)  # against fmpy's copy of the SSP 1.0 schema
    system = ssd.system
    components = {e.name: e for e in system.elements}
    assert sorted(components) == ["controller", "plant"]
    assert components["plant"].source == "resources/StewartPlatformPlant.fmu"
    assert components["controller"].source == "resources/StewartPlatformController.fmu"
    packaged = {"plant": plant_fmu, "controller": controller_fmu}
    # Every connector is a variable of its FMU with the same causality.
    for name, element in components.items():
        for connector in element.connectors:
            assert packaged[name].vars[connector.name].causality == connector.kind, (name, connector.name)
    wires = {(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in system.connections}
    expected = {("plant", n, "controller", n) for n in MEASURED} | {("controller", n, "plant", n) for n in LEG_FORCES}
    assert wires == expected


def libcosim_ssp(ssp_path, plant_fmu, steps):
    pytest.importorskip("libcosimpy")
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_ssp_file(ssp_path, step_size=NS)
    assert sorted(info.name.decode() for info in execution.slave_infos()) == ["controller", "plant"]
    plant = execution.slave_index_from_instance_name("plant")
    return run_execution(execution, plant, plant_fmu.vr(POSE), steps, NS)


def test_libcosim_runs_the_ssp_as_the_pair_wired_by_hand(ssp_path, plant_fmu, controller_fmu, component):
    times, pose = libcosim_ssp(ssp_path, plant_fmu, 1000)
    by_hand_times, by_hand = libcosim_pair(plant_fmu, controller_fmu, 1e-3)
    np.testing.assert_array_equal(times, by_hand_times)
    np.testing.assert_allclose(pose, by_hand, rtol=0, atol=1e-14)
    # libcosim's timing (the pose reaches the controller one step late), emulated in fmpy.
    late = couple(component, plant_fmu, controller_fmu, 1e-3, late=True)
    np.testing.assert_allclose(pose, late.pose, rtol=0, atol=1e-12)
    # It tracks: on the end pose at t_f, within 1.1e-6 m all the way (measured 1.093e-6 m: one step late
    # costs three times the synchronous master's 3.60e-7 m).
    np.testing.assert_allclose(pose[-1], HALF_WAY_END, rtol=0, atol=1e-5)
    assert position_error(late, HALF_WAY_END).max() < 2 * 1.093e-6


def test_fmpy_ssp_runs_the_ssp_from_zeroed_connections(ssp_path, plant_fmu, controller_fmu, component):
    """fmpy.ssp.simulate_ssp's master: each step, every component takes its inputs from the connections,
    steps, gives its outputs; then the connections are copied. So the controller sees the pose one step
    late, as in libcosim, but every connection starts at 0.0 (no initial exchange): the plant's first
    step has zero forces and its second the controller's answer to a zero pose and rate (a kick of up to
    74 kN for 1 ms). Its rows are labelled with the start of the step they end. The loop recovers and
    tracks: the run is the hand-wired pair under that timing, to rounding."""
    result = simulate_ssp(ssp_path, stop_time=1.0, step_size=1e-3)
    assert len(result) == 1000
    np.testing.assert_allclose(result["time"], np.arange(1000) * 1e-3, rtol=0, atol=1e-12)
    pose = np.column_stack([result[f"plant.{n}"] for n in POSE])
    emulated = couple(component, plant_fmu, controller_fmu, 1e-3, late=True, zeroed=True)
    np.testing.assert_allclose(pose, emulated.pose[1:], rtol=0, atol=1e-12)
    kick = np.column_stack([result[f"controller.{n}"] for n in LEG_FORCES])[0]
    assert np.abs(kick).max() > 1e4
    # Tracks despite the kick: it throws the platform 6.35 mm off (measured), which the critically damped
    # loop (sqrt(kp) = 44.7 /s) takes out; on the end pose at t_f.
    error = position_error(emulated, HALF_WAY_END)
    assert 1e-3 < error.max() < 1e-2
    assert error[emulated.time > 0.5].max() < 1e-5
    np.testing.assert_allclose(pose[-1], HALF_WAY_END, rtol=0, atol=1e-5)
    assert np.abs(pose[0] - START_POSE).max() < 1e-5  # one free-falling millisecond: 5 um


LIBCOSIM_OWN_STEP = """
import sys
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
log_output_level(CosimLogLevel.ERROR)
execution = CosimExecution.from_ssp_file(sys.argv[1])
assert execution.simulate_until(target_time=10_000_000)
print(execution.status().current_time)
"""


def test_libcosim_takes_the_step_size_from_the_ssp(ssp_path):
    """The SSD's OSP annotation gives libcosim its base step (1 ms), so from_ssp_file needs no step size."""
    pytest.importorskip("libcosimpy")
    run = subprocess.run(
        [sys.executable, "-c", LIBCOSIM_OWN_STEP, ssp_path], capture_output=True, text=True, timeout=60
    )
    assert run.returncode == 0, f"exit {run.returncode}: {run.stderr[-2000:]}"
    assert run.stdout.split()[-1] == "10000000"
