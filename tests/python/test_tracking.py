"""The default path (the paper's start to the verified half-way pose in 1 s) and a translating path are
tracked in actuated mode to the integrator's accuracy: computed torque cancels the dynamics exactly.

In actuated mode the FMU puts generalized force on the six prismatic joints only, so its effort.passive
is the norm of twelve zeros: structural, and not tested here (docs/model.md, "Control modes"). What can
be wrong is the effort of the other modes; it is checked at rest against a numpy computation."""

import numpy as np
import pytest

from conftest import FORCES, LENGTHS, POSE, REFERENCE, START_POSE, columns

TRANSLATING_END = {
    "trajectory.end.x": START_POSE[0] + 0.1,
    "trajectory.end.y": START_POSE[1] - 0.05,
    "trajectory.end.z": START_POSE[2] + 0.08,
    # Leg 3 reaches the default stroke's 2.40 m at 0.89 s on this path: the legs get room.
    "leg.stroke.max": 2.6,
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


RESTING = dict(zip([f"trajectory.end.{k}" for k in ("x", "y", "z", "c1", "c2", "c3")], START_POSE))
# Leg masses must be > 0; 1e-9 kg legs change the forces by about 1e-7 N.
MASSLESS_LEGS = {"leg.lower.mass": 1e-9, "leg.upper.mass": 1e-9}
PLATFORM_WEIGHT = 24.5846 * 9.81
FORMULATIONS = pytest.mark.parametrize("formulation", [1, 2], ids=["reduced", "paper18"])


def forces_at_rest(new_slave, mode, formulation):
    """(leg forces, effort.passive) at t = 0 of a platform held at the start pose."""
    sp = new_slave()
    values = {**RESTING, **MASSLESS_LEGS, "control.mode": mode, "model.formulation": formulation}
    if sp.initialize(values) > 1:
        refusal = sp.log_text(min_status=3)
        assert "control.mode" in refusal, refusal  # a refused combination must say why
        pytest.skip(refusal)
    out = sp.get(FORCES + ["effort.passive"])
    return out[:6], out[6]


@FORMULATIONS
def test_min_norm_forces_at_rest_are_the_pseudo_inverse_of_the_joint_map(new_slave, geometry, modes, formulation):
    """At rest with massless legs the platform needs the wrench w = (0, 0, m_p g, 0, 0, 0) about p; the
    minimum-norm F over all 18 coordinates with Q_tᵀ F = w is pinv(Q_tᵀ) w, with Q_t = ∂q/∂(p, θ)
    taken here by central differences of the numpy joint coordinates."""
    legs, passive = forces_at_rest(new_slave, modes["min_norm"], formulation)
    f = np.linalg.pinv(geometry.twist_joint_map(START_POSE).T) @ np.array([0.0, 0.0, PLATFORM_WEIGHT, 0.0, 0.0, 0.0])
    np.testing.assert_allclose(legs, f[:6], rtol=0, atol=1e-6)
    assert passive == pytest.approx(np.linalg.norm(f[6:]), abs=1e-6)
    assert passive > 1.0  # the minimum-norm F does load the passive joints


@FORMULATIONS
def test_eq17_forces_at_rest_are_the_gravity_term(new_slave, geometry, modes, formulation):
    """Eq 17 at rest (q̇ = 0, q̈ = 0) leaves F = G. With massless legs V = m_p g p_z, p the centroid of the
    top joints (eq 3), so G_j = m_p g ∂p_z/∂q_j whatever the pose's extension off the constraints."""
    if modes["eq17"] is None:
        pytest.skip("this FMU has no eq 17 as printed (control.mode max = 2)")
    legs, passive = forces_at_rest(new_slave, modes["eq17"], formulation)
    v = geometry.legs(START_POSE)
    l = np.linalg.norm(v, axis=1)
    phi, psi = np.arctan2(v[:, 0], v[:, 2]), np.arcsin(-v[:, 1] / l)
    # top z = l cos φ cos ψ: ∂/∂l, ∂/∂φ, ∂/∂ψ, each over 6 for the centroid
    g = PLATFORM_WEIGHT / 6.0 * np.concatenate(
        [np.cos(phi) * np.cos(psi), -l * np.sin(phi) * np.cos(psi), -l * np.cos(phi) * np.sin(psi)]
    )
    np.testing.assert_allclose(legs, g[:6], rtol=0, atol=1e-6)
    assert passive == pytest.approx(np.linalg.norm(g[6:]), abs=1e-6)


def test_leg_lengths_match_independent_inverse_kinematics(simulate, geometry):
    r = simulate()
    for k in (0, len(r) // 2, -1):
        pose = columns(r, POSE)[k]
        np.testing.assert_allclose(columns(r, LENGTHS)[k], geometry.lengths(pose), rtol=0, atol=1e-12)
