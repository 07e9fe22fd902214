"""StewartPlatformLoop.ssp (SSP 1.0: SystemStructure.ssd + resources/*.fmu) wires the plant and the
controller into the closed loop. It is schema-valid, its connections match the FMUs' variables, and two
SSP masters load it: DNV libcosim (CosimExecution.from_ssp_file) and fmpy.ssp.simulate_ssp. libcosim runs it
exactly as the same pair wired by hand under that master's connection timing, and the loop tracks.
fmpy.ssp.simulate_ssp starts every connection at zero: the controller refuses that pose, and fmpy raises.
SSP 1.0 cannot say that the connections interpolate: that stays in the FMUs' own descriptions."""

import pathlib
import re
import subprocess
import sys
from ctypes import byref
from functools import partialmethod

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
import fmpy.fmi2 as fmi2
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import read_ssd

from conftest import LEG_FORCES, POSE
from srspm.fmu import addLoggerProxy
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


def test_fmpy_ssp_refuses_the_zeroed_start(ssp_path, monkeypatch):
    """fmpy.ssp.simulate_ssp's master starts every connection at 0.0, with no initial exchange and no
    start value it would honour (fmpy/ssp/simulation.py zeroes every connector before instantiating, and a
    parameter set is applied before the connections overwrite the inputs at each step). So the controller's
    first step holds the all-zero pose: all six legs lie in the base plane, which they cannot reach. The
    controller makes the closed loop's checks and refuses it, rather than answer a stand-in force (earlier
    builds answered zero force with fmi2OK, or a 74 kN kick): fmi2DoStep answers fmi2Discard
    with a message naming each input with its value and the time, and fmpy raises. The product's answer to
    an fmpy.ssp run is therefore an exception at the first step; libcosim, which exchanges the initial
    values, runs the SSP (the tests above)."""
    # simulate_ssp instantiates with fmpy's default callbacks and logging off. Logging on through those
    # callbacks printed nothing, or crashed, once other tests' instances had gone (fmpy's C logger proxy),
    # so simulate_ssp's FMUs get a logger of this test, with logging on.
    messages = []
    callbacks = fmi2.fmi2CallbackFunctions()
    callbacks.logger = fmi2.fmi2CallbackLoggerTYPE(lambda env, name, status, cat, msg: messages.append((status, msg)))
    callbacks.allocateMemory = fmi2.fmi2CallbackAllocateMemoryTYPE(fmi2.calloc)
    callbacks.freeMemory = fmi2.fmi2CallbackFreeMemoryTYPE(fmi2.free)
    if addLoggerProxy is not None:
        addLoggerProxy(byref(callbacks))
    instantiate = partialmethod(fmi2.FMU2Slave.instantiate, callbacks=callbacks, loggingOn=True)
    monkeypatch.setattr(fmi2.FMU2Slave, "instantiate", instantiate)
    with pytest.raises(FMICallException, match=r"fmi2DoStep failed with status 2 \(discard\)"):
        simulate_ssp(ssp_path, stop_time=1.0, step_size=1e-3)
    refusal = [msg.decode() for status, msg in messages if status == fmi2.fmi2Discard]
    assert len(refusal) == 1, messages
    for name in MEASURED:
        assert re.search(rf" {re.escape(name)} = 0[, ]", refusal[0]), (name, refusal[0])
    assert "at t = 0.001 s" in refusal[0] and "leg 1 cannot reach it" in refusal[0], refusal[0]


def test_the_zeroed_start_wired_by_hand_is_refused_at_the_getter(plant_fmu, controller_fmu, component):
    """The same zeroed start in the hand-wired master (which reads the forces before stepping): fmi2GetReal
    of the forces answers fmi2Error, naming pose.z = 0 and the time."""
    made = []

    def recording(packaged, start_values=None, name=None):
        made.append(component(packaged, start_values, name))
        return made[-1]

    with pytest.raises(FMICallException, match=r"fmi2GetReal failed with status 3 \(error\)"):
        couple(recording, plant_fmu, controller_fmu, 1e-3, late=True, zeroed=True)
    controller = made[-1]
    text = controller.log_text(min_status=3)
    assert "fmi2GetReal: the outputs are refused: no forces for the inputs pose.x = 0" in text, text
    assert "pose.z = 0, " in text and "at t = 0 s" in text and "leg 1 cannot reach it" in text, text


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


def test_the_ssp_carries_the_interpolation_in_its_fmus_not_in_its_connections(ssp_path, tmp_path):
    """SSP 1.0 has no way to say that a connection interpolates or passes derivatives: neither the SSD
    schema (fmpy's copy) nor a Connection knows of them, and libcosim's fixed-step algorithm passes none.
    What a master needs is in the FMUs the SSP carries: each declares canInterpolateInputs="true" and its
    maxOutputDerivativeOrder, and a master that reads them can run the interpolating master of
    test_higher_order_coupling.py on the SSP's components."""
    import zipfile

    from fmpy import read_model_description
    from fmpy.ssp import ssd as ssd_module

    schema_dir = pathlib.Path(ssd_module.__file__).parent / "schema"
    schemas = " ".join(p.read_text().lower() for p in schema_dir.glob("*.xsd"))
    assert "systemstructuredescription" in schemas
    for word in ("interpolat", "derivative"):
        assert word not in schemas, word
    with zipfile.ZipFile(ssp_path) as z:
        z.extractall(tmp_path)
    for name, order in (("StewartPlatformPlant", "2"), ("StewartPlatformController", "1")):
        cs = read_model_description(str(tmp_path / "resources" / f"{name}.fmu")).coSimulation
        assert cs.canInterpolateInputs is True and str(cs.maxOutputDerivativeOrder) == order, name
