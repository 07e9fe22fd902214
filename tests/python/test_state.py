"""FMU state: fmi2Get/SetFMUstate and fmi2Serialize/DeSerializeFMUstate resume a run bit-identically,
and fmi2Reset followed by a new initialization reproduces the first run exactly."""

import numpy as np

from conftest import OUTPUTS

# Off the path and on the paper's end pose in paper mode: a run that exercises the whole state.
VALUES = {
    "initial.offset.x": 0.01,
    "initial.offset.c2": -0.02,
    "trajectory.end.c1": 0.4,
    "trajectory.end.c2": 0.6,
    "trajectory.end.c3": 0.9,
    "control.mode": 2,
}


def test_get_and_set_state_resume_bit_identically(slave):
    sp = slave(VALUES)
    sp.run_to(0.3)
    t_saved = sp.time
    state = sp.fmu.getFMUstate()
    first = sp.run_to(0.6)
    sp.fmu.setFMUstate(state)
    sp.time = t_saved
    again = sp.run_to(0.6)
    sp.fmu.freeFMUstate(state)
    assert first.shape == (300, len(OUTPUTS))
    np.testing.assert_array_equal(again, first)


def test_restored_state_shows_the_saved_outputs(slave):
    sp = slave(VALUES)
    sp.run_to(0.3)
    at_save = sp.get()
    state = sp.fmu.getFMUstate()
    sp.run_to(0.4)
    assert not np.array_equal(sp.get(), at_save)
    sp.fmu.setFMUstate(state)
    np.testing.assert_array_equal(sp.get(), at_save)
    sp.fmu.freeFMUstate(state)


def test_serialized_state_resumes_bit_identically(slave):
    sp = slave(VALUES)
    sp.run_to(0.3)
    t_saved = sp.time
    state = sp.fmu.getFMUstate()
    data = sp.fmu.serializeFMUstate(state)
    sp.fmu.freeFMUstate(state)
    first = sp.run_to(0.6)
    restored = sp.fmu.deSerializeFMUstate(data)
    sp.fmu.setFMUstate(restored)
    sp.time = t_saved
    again = sp.run_to(0.6)
    sp.fmu.freeFMUstate(restored)
    assert isinstance(data, bytes) and len(data) > 0
    np.testing.assert_array_equal(again, first)


def test_serialized_state_moves_to_another_instance(slave):
    a = slave(VALUES, name="a")
    a.run_to(0.3)
    t_saved = a.time
    state = a.fmu.getFMUstate()
    data = a.fmu.serializeFMUstate(state)
    a.fmu.freeFMUstate(state)
    first = a.run_to(0.6)

    b = slave(name="b")  # default parameters: the state carries VALUES with it
    restored = b.fmu.deSerializeFMUstate(data)
    b.fmu.setFMUstate(restored)
    b.fmu.freeFMUstate(restored)
    b.time = t_saved
    np.testing.assert_array_equal(b.run_to(0.6), first)


def test_reset_and_reinitialize_reproduce_the_first_run(new_slave):
    sp = new_slave()
    sp.initialize(VALUES)
    first = sp.run_to(0.5)
    sp.fmu.reset()
    sp.initialize(VALUES)
    np.testing.assert_array_equal(sp.run_to(0.5), first)


def test_reset_restores_the_default_parameters(new_slave):
    fresh = new_slave("fresh")
    fresh.initialize()
    default_run = fresh.run_to(0.2)

    sp = new_slave()
    sp.initialize(VALUES)
    sp.run_to(0.1)
    sp.fmu.reset()
    sp.initialize()
    np.testing.assert_array_equal(sp.run_to(0.2), default_run)
