"""The FMU runs in a second, independent importer, DNV's libcosim (libcosimpy), with the same results as
in fmpy: same start values, same 1 ms steps, the same numbers bit for bit (checked to 1e-12 relative)."""

import numpy as np
import pytest

from conftest import FORCES, POSE, columns

libcosim = pytest.importorskip("libcosimpy")
from libcosimpy.CosimEnums import CosimVariableType  # noqa: E402
from libcosimpy.CosimExecution import CosimExecution  # noqa: E402
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level  # noqa: E402
from libcosimpy.CosimObserver import CosimObserver  # noqa: E402
from libcosimpy.CosimSlave import CosimLocalSlave  # noqa: E402

NAMES = POSE + FORCES + ["jacobian.condition", "effort.passive"]
NS = 1_000_000  # 1 ms in nanoseconds
CASES = {
    "default": {},
    # libcosim ignores FMI 2.0 Enumeration variables (control.mode ...; see the last test): the
    # half-way path with an offset, a heavier platform and a softer gain instead of the paper's in mode 2
    "offset-mass-gain": {"initial.offset.z": 0.01, "platform.mass": 30.0, "control.kp": 500.0},
}


def run_libcosim(fmu_path, variables, start_values, steps):
    """Runs `steps` steps of 1 ms; returns the time series of NAMES after each step, shape (steps, n)."""
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_step_size(step_size=NS)
    index = execution.add_local_slave(CosimLocalSlave(fmu_path=fmu_path, instance_name="sp"))
    for name, value in start_values.items():
        v = variables[name]
        if v.type in ("Integer", "Enumeration"):
            assert execution.integer_initial_value(index, v.valueReference, int(value))
        else:
            assert execution.real_initial_value(index, v.valueReference, float(value))
    last = CosimObserver.create_last_value()
    series = CosimObserver.create_time_series()
    execution.add_observer(observer=last)
    execution.add_observer(observer=series)
    vrs = [variables[n].valueReference for n in NAMES]
    for vr in vrs:
        series.start_time_series(index, value_reference=vr, variable_type=CosimVariableType.REAL)
    assert execution.simulate_until(target_time=steps * NS)
    assert execution.status().current_time == steps * NS
    final = np.array(last.last_real_values(index, vrs))
    return final, series, index, vrs


@pytest.mark.parametrize("case", CASES, ids=list(CASES))
def test_libcosim_final_state_agrees_with_fmpy(fmu_path, variables, simulate, case):
    values = CASES[case]
    final, *_ = run_libcosim(fmu_path, variables, values, 1000)
    r = simulate(values, output=NAMES)
    expected = columns(r, NAMES)[-1]
    np.testing.assert_allclose(final, expected, rtol=1e-12, atol=1e-12)
    # Not trivially equal to the start: the run moved the platform.
    assert not np.allclose(final[:6], columns(r, NAMES)[0][:6])


def test_libcosim_time_series_agrees_with_fmpy_at_every_step(fmu_path, variables, simulate):
    values = CASES["offset-mass-gain"]
    _, series, index, vrs = run_libcosim(fmu_path, variables, values, 500)
    r = simulate(values, stop_time=0.5, output=NAMES)
    expected = columns(r, NAMES)[1:]  # fmpy also records t = 0
    for k, vr in enumerate(vrs):
        times, steps, samples = series.time_series_real_samples(index, vr, from_step=1, sample_count=500)
        assert list(steps) == list(range(1, 501))
        np.testing.assert_allclose(np.array(times) * 1e-9, r["time"][1:], rtol=0, atol=1e-12)
        np.testing.assert_allclose(samples, expected[:, k], rtol=1e-12, atol=1e-12, err_msg=NAMES[k])


def test_libcosim_ignores_the_enumerations(fmu_path):
    """libcosim leaves out FMI 2.0 Enumeration variables (it logs "FMI 2.0 Enumeration variable type not
    supported"): under it, control.mode, model.formulation and trajectory.source keep their defaults.
    Should a libcosim release support them, this test says so."""
    log_output_level(CosimLogLevel.ERROR)
    execution = CosimExecution.from_step_size(step_size=NS)
    index = execution.add_local_slave(CosimLocalSlave(fmu_path=fmu_path, instance_name="sp"))
    names = {v.name.decode() for v in execution.slave_variables(index)}
    assert "control.kp" in names
    assert not names & {"control.mode", "model.formulation", "trajectory.source"}
