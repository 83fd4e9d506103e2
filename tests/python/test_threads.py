"""Runs in threads (the GIL released) give what the same runs one after the other give."""

from concurrent.futures import ThreadPoolExecutor

import numpy as np

import vibwalk
from conftest import DEFAULT, SCENARIOS

CASES = [
    (DEFAULT, {"duration": 0.4, "platform.amplitude": 0.01}),
    (SCENARIOS / "standing_reflex.xml", {"duration": 0.3}),
    (DEFAULT, {"duration": 0.4, "platform.frequency": 1}),
]


def one(case):
    scenario, overrides = case
    return vibwalk.run(scenario, overrides=overrides)


def test_threads_equal_one_after_the_other():
    serial = [one(c) for c in CASES]
    with ThreadPoolExecutor(max_workers=2) as pool:
        threaded = list(pool.map(one, CASES))
    for a, b in zip(serial, threaded):
        assert a.exit_code == b.exit_code
        assert list(a.channels) == list(b.channels)
        for name in a.channels:
            assert np.array_equal(a.channels[name], b.channels[name]), name


def test_simulations_step_in_threads():
    def stepped(overrides):
        sim = vibwalk.Simulation(DEFAULT, overrides=overrides)
        while not sim.done:
            sim.step(50)
        return sim.history()

    sets = [{"duration": 0.3}, {"duration": 0.3, "platform.amplitude": 0.02}]
    serial = [stepped(s) for s in sets]
    with ThreadPoolExecutor(max_workers=2) as pool:
        threaded = list(pool.map(stepped, sets))
    for a, b in zip(serial, threaded):
        for name in a:
            assert np.array_equal(a[name], b[name]), name
