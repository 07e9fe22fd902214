"""model.formulation = 2 integrates the paper's 18 coordinates with 12 loop closures (PD on q, eq 21,
projection after each step) instead of the six platform coordinates. On the path it is the same
mechanism under the same control, so it gives the same motion and forces as the reduced formulation to
the integrator's accuracy, with a loop-closure residual at rounding level. Off the path the PD acts on q
rather than on the pose, so the offset decay differs from the reduced one, but only to second order."""

import numpy as np
import pytest

from conftest import FORCES, LENGTHS, PAPER_END, POSE, REFERENCE, START_POSE, columns, det_sign_change, forces

REDUCED, PAPER18 = {"model.formulation": 1}, {"model.formulation": 2}
ON_PATH = {
    "halfway-actuated": ({}, 1.0),
    "paper-fast-paper-mode": ({**PAPER_END, "control.mode": 2}, 1.0),
    "paper-slow-paper-mode": ({**PAPER_END, "control.mode": 2, "trajectory.duration": 2.0}, 2.0),
}
OFFSET = np.array([0.01, -0.02, 0.015, 0.02, -0.01, 0.015])
OFFSET_NAMES = [f"initial.offset.{k}" for k in ("x", "y", "z", "c1", "c2", "c3")]


def test_formulation_parameter_is_exposed(variables):
    v = variables["model.formulation"]
    assert v.type == "Enumeration" and v.causality == "parameter" and v.start == "1"
    assert [(i.value, i.name) for i in v.declaredType.items] == [("1", "reduced"), ("2", "paper")]


@pytest.mark.parametrize("case", ON_PATH, ids=list(ON_PATH))
def test_paper_formulation_agrees_with_reduced_on_the_path(simulate, case):
    values, stop = ON_PATH[case]
    reduced = simulate({**values, **REDUCED}, stop_time=stop)
    paper = simulate({**values, **PAPER18}, stop_time=stop)
    assert paper["time"][-1] == pytest.approx(stop, abs=1e-12)
    np.testing.assert_allclose(columns(paper, POSE), columns(reduced, POSE), rtol=0, atol=1e-9)
    scale = np.abs(forces(reduced)).max()
    np.testing.assert_allclose(forces(paper), forces(reduced), rtol=0, atol=1e-6 * scale)
    np.testing.assert_allclose(paper["effort.passive"], reduced["effort.passive"], rtol=1e-6, atol=1e-9)
    assert paper["error.orientation"].max() <= 1e-9


@pytest.mark.parametrize("case", ON_PATH, ids=list(ON_PATH))
def test_paper_formulation_keeps_the_loops_closed(simulate, case):
    values, stop = ON_PATH[case]
    r = simulate({**values, **PAPER18}, stop_time=stop)
    assert np.isfinite(r["constraint.residual"]).all()
    assert r["constraint.residual"].max() <= 1e-10


# The reduced formulation reports constraint.residual = 0: its six pose coordinates describe closed
# configurations only, so it has no loop to leave open (structural; docs/model.md, "Reduced
# formulation"). What can fail in either formulation is the agreement of the pose with the legs:


@pytest.mark.parametrize("formulation", [REDUCED, PAPER18], ids=["reduced", "paper18"])
def test_pose_is_the_forward_kinematics_of_the_leg_lengths(simulate, geometry, formulation):
    """The FMU's pose against the pose numpy finds from its six leg lengths alone (Newton on the
    independent inverse kinematics), along the default path and off it, every 50 ms."""
    offset = dict(zip(OFFSET_NAMES, OFFSET))
    r = simulate({**offset, **formulation})
    for k in range(0, len(r), 50):
        pose, lengths = columns(r, POSE)[k], columns(r, LENGTHS)[k]
        found = geometry.forward(lengths, guess=columns(r, REFERENCE)[k])
        np.testing.assert_allclose(found, pose, rtol=0, atol=1e-9)


def test_paper_formulation_is_a_distinct_integration(simulate):
    """The 18-coordinate run is its own integration: not bit-identical to the reduced one."""
    values = {**PAPER_END, "control.mode": 2}
    reduced = simulate({**values, **REDUCED})
    paper = simulate({**values, **PAPER18})
    assert not np.array_equal(columns(paper, POSE + FORCES), columns(reduced, POSE + FORCES))
    assert paper["constraint.residual"].max() > 0.0


def test_paper_formulation_recovers_an_offset_close_to_the_reduced_decay(simulate):
    def deviation(scale):
        values = dict(zip(OFFSET_NAMES, scale * OFFSET))
        reduced = simulate({**values, **REDUCED})
        paper = simulate({**values, **PAPER18})
        end_error = np.abs(columns(paper, REFERENCE)[-1] - columns(paper, POSE)[-1]).max()
        assert end_error <= 1e-9
        assert paper["constraint.residual"].max() <= 1e-10
        return np.abs(columns(paper, POSE) - columns(reduced, POSE)).max() / np.abs(scale * OFFSET).max()

    full, half = deviation(1.0), deviation(0.5)
    assert full < 0.01
    assert half < 0.6 * full  # second order in the offset: the relative deviation shrinks with it


def test_paper_formulation_also_stops_at_the_singularity_when_actuated(simulate, geometry):
    r = simulate({**PAPER_END, **PAPER18})
    crossing = det_sign_change(geometry, START_POSE, START_POSE[:3] + (0.4, 0.6, 0.9))
    assert crossing - 2e-3 < r["time"][-1] < crossing
