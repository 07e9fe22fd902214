"""examples/simulate.py and examples/sweep.py run, and what they print is what the FMU gives when driven
step by step through srspm.fmu's Slave (not fmpy's simulate_fmu, not the sweep engine).
examples/couple.py is checked by test_coupling.py and test_higher_order_coupling.py."""

import re
import subprocess
import sys

import numpy as np
import pytest
from conftest import FORCES, REPO, fmu_file

from srspm.fmu import Packaged
from srspm.reference import KP, PAPER_END_C

DISCARD = 2


def run_example(name, *args):
    r = subprocess.run([sys.executable, str(REPO / "examples" / name), *map(str, args)], capture_output=True,
                       text=True, timeout=300, cwd=REPO)
    assert r.returncode == 0, r.stdout + r.stderr
    return r.stdout


@pytest.fixture(scope="module")
def packaged():
    fmu = Packaged(fmu_file())
    yield fmu
    fmu.close()


def stepped(packaged, start_values, names):
    """Steps of 1 ms to 1 s or the first refused step: (times, outputs, last status, messages)."""
    slave = packaged.slave()
    try:
        slave.initialize(start_values, stop_time=1.0)
        times, rows, status = slave.run_until_stopped(1.0, names=names)
        return times, rows, status, [(s, text) for s, _, text in slave.messages]
    finally:
        slave.close()


def test_simulate_prints_the_fmus_error_force_and_stop(packaged):
    out = run_example("simulate.py", fmu_file())
    errors = re.search(r"tracking error (\S+) m at t = 0, (\S+) m at t = 0.1 s, (\S+) m at t = 1 s", out).groups()
    force = float(re.search(r"peak leg force (\S+) N", out).group(1))
    stop = re.search(r"stopped at t = (\S+) s: (.*)", out)

    _, rows, status, _ = stepped(packaged, {"initial.offset.x": 1e-3}, ["error.position", *FORCES])
    assert status == 0  # the default case reaches 1 s
    assert [float(e) for e in errors] == pytest.approx(rows[[0, 100, -1], 0], rel=1e-3, abs=1e-15)  # 4 digits
    w = KP**0.5  # eq 23, kv = 2 sqrt(kp): the offset decays critically damped, as (1 + w t) e^(-w t)
    assert float(errors[1]) == pytest.approx(1e-3 * (1 + 0.1 * w) * np.exp(-0.1 * w), rel=1e-3)
    assert force == pytest.approx(np.abs(rows[:, 1:]).max(), abs=0.06)

    paper = dict(zip(["trajectory.end.c1", "trajectory.end.c2", "trajectory.end.c3"], PAPER_END_C), **{"control.mode": 1})
    times, _, status, messages = stepped(packaged, paper, ["error.position"])
    assert status == DISCARD and times[-1] < 0.99
    assert float(stop.group(1)) == pytest.approx(times[-1], abs=1e-3)
    reason = [text for s, text in messages if s >= DISCARD][-1]
    assert "singularity" in reason
    if stop.group(2) == "(no message)":
        # before issue 23 (defect 11) a discard reached the logger only with debug logging on
        pytest.xfail("this FMU sends its Discard message only with logging on")
    # the same message, but for the step's start time, which each master sums in its own rounding
    head, _, tail = stop.group(2).partition(" discarded: ")
    own_head, _, own_tail = reason.partition(" discarded: ")
    assert tail == own_tail
    t, own_t = (float(re.search(r"t = (\S+)$", h).group(1)) for h in (head, own_head))
    assert t == pytest.approx(own_t, abs=1e-12)


def test_sweep_prints_each_runs_status_as_stepping_gives_it(packaged):
    out = run_example("sweep.py", fmu_file())
    lines = out.strip().splitlines()
    assert len(lines) == 6
    pattern = r"c1 = (\S+), c2 = (\S+): (\w+) +at t = (\S+) s, max cond J (\S+), peak leg force (\S+) N(?: \((.*)\))?"
    statuses = set()
    for line in lines:
        c1, c2, status, t_last, cond, force, why = re.fullmatch(pattern, line).groups()
        start = {"control.mode": 1, "trajectory.end.c1": float(c1), "trajectory.end.c2": float(c2),
                 "trajectory.end.c3": 0.9}
        times, rows, last, messages = stepped(packaged, start, ["jacobian.condition", *FORCES])
        assert status == ("OK" if last == 0 else "Discard"), line
        assert (why is None) == (last == 0), line
        if why is not None:  # the FMU's first warning: what the planned path meets
            assert [text for s, text in messages if s >= 1][0].startswith(why + " at t = "), line
            assert "discarded" in [text for s, text in messages if s >= DISCARD][-1], line
        assert float(t_last) == pytest.approx(times[-1], abs=1e-3), line
        assert float(cond) == pytest.approx(rows[:, 0].max(), rel=5e-3), line  # printed to 3 digits
        assert float(force) == pytest.approx(np.abs(rows[:, 1:]).max(), abs=0.06), line
        statuses.add(status)
    assert statuses == {"OK", "Discard"}  # the grid has paths that reach the end and paths that cross det J = 0
