"""The paper's path (start → c = (0.4, 0.6, 0.9)) in its fast (1 s) and slow (2 s) forms.

In the paper's mode (control.mode = 2: eq 17 as printed, or in an FMU built before it the minimum-norm F;
docs/model.md, "Control modes") the run completes with bounded leg forces and a non-zero effort on the
passive U-joints. In the actuated mode the path crosses a platform singularity
(det J changes sign at t ≈ 0.766 s in the fast case): the FMU warns at initialization, the leg forces and
cond J grow steeply, and the step that crosses it ends in fmi2Discard with fmi2Terminated = true.
A force limit lets the actuated run complete with saturated forces.
"""

import re

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi2 import fmi2Discard, fmi2LastSuccessfulTime, fmi2OK, fmi2Terminated, fmi2Warning

from conftest import ACTUATED_MODE, FORCES, OUTPUTS, PAPER_END, PAPER_MODE, START_POSE, det_sign_change, forces

PAPER_END_POSE = START_POSE[:3] + (0.4, 0.6, 0.9)
# Peak |leg force| the paper-mode runs must stay below (they measure about 200 N).
PAPER_MODE_FORCE_BOUND = 5000.0


@pytest.mark.parametrize("duration", [1.0, 2.0], ids=["fast", "slow"])
def test_paper_mode_completes_with_bounded_forces_and_passive_effort(simulate, duration):
    r = simulate({**PAPER_END, **PAPER_MODE, "trajectory.duration": duration}, stop_time=duration)
    assert r["time"][-1] == pytest.approx(duration, abs=1e-12)
    peak = np.abs(forces(r)).max()
    assert np.isfinite(forces(r)).all()
    assert peak < PAPER_MODE_FORCE_BOUND, peak
    assert (r["effort.passive"] > 0).all()
    # Tracking is as exact as in actuated mode: the paper's F gives the same platform wrench.
    assert r["error.orientation"].max() <= 1e-9
    # The path still passes close to the singularity: cond J peaks far above its start value.
    assert r["jacobian.condition"].max() > 1000 * r["jacobian.condition"][0]


def test_independent_det_j_crosses_zero_at_86_percent_of_the_path(geometry):
    t_fast = det_sign_change(geometry, START_POSE, PAPER_END_POSE, 1.0)
    t_slow = det_sign_change(geometry, START_POSE, PAPER_END_POSE, 2.0)
    assert t_fast == pytest.approx(0.7662, abs=1e-3)
    assert t_slow == pytest.approx(2 * t_fast, rel=1e-9)
    halfway = START_POSE[:3] + (0.3028, 0.4704, 0.7380)
    assert det_sign_change(geometry, START_POSE, halfway, 1.0) is None


def run_until_discard(sp, t_end=1.0):
    """Steps 1 ms at a time; returns (status, outputs after every good step, condition numbers)."""
    rows = [sp.get()]
    status = fmi2OK
    while sp.time < t_end - 1e-9:
        status = sp.step()
        if status != fmi2OK:
            break
        rows.append(sp.get())
    return status, np.array(rows)


def test_actuated_paper_case_warns_at_initialization_with_crossing_time(new_slave, geometry):
    sp = new_slave()
    status = sp.initialize({**PAPER_END, **ACTUATED_MODE})
    # The warning is a message (category logStatusWarning); the initialization itself succeeded,
    # and a strict importer (fmusim) stops on an fmi2Warning status.
    assert status == fmi2OK
    assert any(c == "logStatusWarning" for s, c, _ in sp.messages if s == fmi2Warning), sp.messages
    warnings = [m for s, _, m in sp.messages if s == fmi2Warning]
    assert warnings, sp.messages
    text = " ".join(warnings)
    assert "singularity" in text and "det J" in text
    crossing = float(re.search(r"det J changes sign at t = ([0-9.]+) s", text).group(1))
    assert crossing == pytest.approx(det_sign_change(geometry, START_POSE, PAPER_END_POSE), abs=1e-5)


def test_the_plainest_fmpy_call_prints_why_the_run_ended(fmu_path, capsys):
    """simulate_fmu without debug logging: the discard still reaches fmpy's default logger, which
    prints it; the rows so far are returned."""
    result = simulate_fmu(fmu_path, start_values=PAPER_END)
    out = capsys.readouterr().out
    assert "[DISCARD]" in out and "singularity" in out and "control.force_limit" in out, out
    crossing = float(re.search(r"singularity at t = ([0-9.]+) s", out).group(1))
    assert result["time"][-1] == pytest.approx(crossing, abs=2e-3)
    assert result["time"][-1] < 0.8


def test_halfway_path_initializes_without_warning(new_slave):
    sp = new_slave()
    assert sp.initialize() == fmi2OK
    assert [m for s, _, m in sp.messages if s >= fmi2Warning] == []


@pytest.mark.parametrize("duration", [1.0, 2.0], ids=["fast", "slow"])
def test_actuated_paper_case_stops_with_discard_at_the_singularity(new_slave, geometry, simulate, duration):
    sp = new_slave()
    sp.initialize({**PAPER_END, **ACTUATED_MODE, "trajectory.duration": duration})
    status, rows = run_until_discard(sp, t_end=duration)
    crossing = det_sign_change(geometry, START_POSE, PAPER_END_POSE, duration)

    assert status == fmi2Discard
    assert sp.fmu.getBooleanStatus(fmi2Terminated) is True
    last_good = sp.fmu.getRealStatus(fmi2LastSuccessfulTime)  # raises unless fmi2OK
    assert last_good == pytest.approx(sp.time, abs=1e-12)
    assert crossing - 2e-3 < last_good < crossing
    assert "singularity" in sp.messages[-1][2]

    cond = rows[:, OUTPUTS.index("jacobian.condition")]
    f = np.abs(rows[:, [OUTPUTS.index(n) for n in FORCES]]).max(axis=1)
    halfway_peak = np.abs(forces(simulate())).max()
    assert cond[-1] > 1000 * cond[0]
    assert f.max() > 100 * halfway_peak
    # Steeply: the last 10 ms alone multiply the peak force by more than 5.
    assert f[-1] > 5 * f[-11]


def test_simulate_fmu_ends_at_the_last_successful_time(simulate, geometry):
    r = simulate({**PAPER_END, **ACTUATED_MODE})
    crossing = det_sign_change(geometry, START_POSE, PAPER_END_POSE)
    assert crossing - 2e-3 < r["time"][-1] < crossing


# Saturated near the singularity, the loop strays past the default stroke (2.40 m): the legs get room.
ROOM = {"leg.stroke.max": 2.6}


def test_force_limit_lets_the_actuated_paper_case_complete(simulate):
    r = simulate({**PAPER_END, **ACTUATED_MODE, "control.force_limit": 5000.0, **ROOM})
    assert r["time"][-1] == 1.0
    f = forces(r)
    assert np.abs(f).max() <= 5000.0
    assert np.isclose(np.abs(f).max(), 5000.0)  # the limit is reached
    assert (r["effort.passive"] == 0).all()
    # Saturated forces cannot follow the path through the singularity: tracking is lost (≈ 0.2 rad).
    assert r["error.orientation"].max() > 0.05


def test_force_limit_saturation_is_logged_once_as_a_warning(slave):
    s = slave({**PAPER_END, **ACTUATED_MODE, "control.force_limit": 5000.0, **ROOM})
    s.run_to(1.0, ["leg[1].force"])
    warnings = [m for status, _, m in s.messages if status == fmi2Warning and "saturates" in m]
    assert len(warnings) == 1
    assert "control.force_limit = 5000 N saturates the leg forces at t = " in warnings[0]
