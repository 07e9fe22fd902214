"""The default path (the paper's start to the verified half-way pose in 1 s) and a translating path are
tracked in actuated mode to the integrator's accuracy: computed torque cancels the dynamics exactly."""

import numpy as np

from conftest import LENGTHS, POSE, REFERENCE, START_POSE, columns

TRANSLATING_END = {
    "trajectory.end.x": START_POSE[0] + 0.1,
    "trajectory.end.y": START_POSE[1] - 0.05,
    "trajectory.end.z": START_POSE[2] + 0.08,
}
HALFWAY_END_C = (0.3028, 0.4704, 0.7380)


def test_default_is_the_verified_halfway_path(simulate):
    r = simulate()
    assert r["time"][-1] == 1.0
    np.testing.assert_allclose(columns(r, REFERENCE)[0], START_POSE, rtol=0, atol=1e-12)
    np.testing.assert_allclose(columns(r, REFERENCE)[-1], START_POSE[:3] + HALFWAY_END_C, rtol=0, atol=1e-12)
    assert r["jacobian.condition"].max() < 100


def test_halfway_path_tracks_orientation_and_leg1_top_joint(simulate):
    r = simulate()
    assert np.abs(r["error.orientation"]).max() <= 1e-9
    assert np.abs(r["error.p1_x"]).max() <= 1e-9
    np.testing.assert_allclose(columns(r, POSE), columns(r, REFERENCE), rtol=0, atol=1e-9)


def test_translating_path_tracks_position(simulate):
    r = simulate(TRANSLATING_END)
    assert r["time"][-1] == 1.0
    np.testing.assert_allclose(columns(r, REFERENCE)[-1, :3], [0.452, 0.654, 1.784], rtol=0, atol=1e-12)
    assert np.abs(r["error.position"]).max() <= 1e-9
    assert np.abs(r["error.orientation"]).max() <= 1e-9


def test_actuated_mode_puts_no_effort_on_passive_joints(simulate):
    r = simulate()
    assert np.abs(r["effort.passive"]).max() == 0.0


def test_leg_lengths_match_independent_inverse_kinematics(simulate, geometry):
    r = simulate()
    for k in (0, len(r) // 2, -1):
        pose = columns(r, POSE)[k]
        np.testing.assert_allclose(columns(r, LENGTHS)[k], geometry.lengths(pose), rtol=0, atol=1e-12)
