"""Started off the path (initial.offset.*), every pose coordinate's error obeys ë + kv ė + kp e = 0 with
kv = 2√kp: it decays critically damped, e(t) = (e0 + ω e0 t) e^(−ωt), ω = √kp, e0 = −offset (reduced
formulation, feedback linearisation in the six pose coordinates)."""

import numpy as np
import pytest

from conftest import POSE, REFERENCE, columns

OFFSET = {
    "initial.offset.x": 0.01,
    "initial.offset.y": -0.02,
    "initial.offset.z": 0.015,
    "initial.offset.c1": 0.02,
    "initial.offset.c2": -0.01,
    "initial.offset.c3": 0.015,
}


def critically_damped(e0, omega, t):
    return (e0 + omega * e0 * t) * np.exp(-omega * t)


@pytest.mark.parametrize("kp", [2000.0, 500.0])
def test_pose_error_decays_critically_damped(simulate, kp):
    omega = np.sqrt(kp)
    r = simulate({**OFFSET, "control.kp": kp, "control.kv": 2 * omega})
    t = r["time"]
    e = columns(r, REFERENCE) - columns(r, POSE)
    e0 = -np.array(list(OFFSET.values()))
    np.testing.assert_allclose(e[0], e0, rtol=0, atol=1e-15)
    expected = critically_damped(e0[None, :], omega, t[:, None])
    deviation = np.abs(e - expected).max(axis=0) / np.abs(e0)
    assert deviation.max() <= 1e-6, deviation
    # Critically damped: no overshoot, the error keeps its sign while it is above the integration noise.
    visible = np.abs(expected) > 1e-6 * np.abs(e0)
    assert (np.sign(e) == np.sign(e0))[visible].all()


def test_offset_is_recovered_within_the_run(simulate):
    r = simulate(OFFSET)
    e = np.abs(columns(r, REFERENCE) - columns(r, POSE))
    # (1 + ωt) e^(−ωt) at t = 1 s, ω = √2000 ≈ 44.7: about 1e-18; the run ends on the path.
    assert e[-1].max() <= 1e-9
