"""The master's time is the truth (FMI 2.0 §4.2.2): fmi2DoStep integrates to exactly
currentCommunicationPoint + communicationStepSize. A master that adds up its steps (t += h) and
shortens the last one to land exactly on t_f, as the FMI Compliance Checker does, must see the
same outputs at t_f as a master that computes t_k = k·h.

The default path's acceleration jumps at t_f = 1 s (the cubic ends), so an FMU that stops a hair
short of t_f reads the leg forces of before the jump (2196.98 N against 1998.02 N for leg[1]).
Fails until the fmi layer stops snapping the master's time to its own origin + n·h (issue 9)."""

import numpy as np
from conftest import FORCES, OUTPUTS, STEP, status_of
from fmpy.fmi2 import fmi2OK

T_F = 1.0


def run_nh(slave):
    n = round(T_F / STEP)
    for k in range(n):
        assert status_of(slave.fmu.doStep, k * STEP, STEP) == fmi2OK
    return slave.get(OUTPUTS)


def run_adding_up(slave):
    t, steps = 0.0, 0
    while t < T_F:
        h = STEP if t + STEP < T_F else T_F - t  # the last step lands exactly on t_f
        assert status_of(slave.fmu.doStep, t, h) == fmi2OK
        t += h
        steps += 1
    assert t == T_F and steps == round(T_F / STEP)
    return slave.get(OUTPUTS)


def test_adding_up_master_ends_where_the_n_h_master_does(slave):
    by_nh = run_nh(slave())
    by_sum = run_adding_up(slave(name="adding-up"))
    scale = np.maximum(np.abs(by_nh), 1.0)
    worst = np.abs(by_sum - by_nh) / scale
    legs = [OUTPUTS.index(f) for f in FORCES]
    print(f"leg[1].force at t_f: {by_nh[legs[0]]:.2f} N (n·h), {by_sum[legs[0]]:.2f} N (adding up)")
    assert worst.max() <= 1e-9, {OUTPUTS[i]: (by_nh[i], by_sum[i]) for i in np.flatnonzero(worst > 1e-9)}
