"""vibwalk.Simulation: stepping from Python gives what vibwalk.run gives."""

import numpy as np
import pytest

import vibwalk
from conftest import DEFAULT, ROOT, SCENARIOS


def same(a, b):
    assert list(a) == list(b)
    for name in a:
        assert np.array_equal(a[name], b[name]), name


def test_stepped_to_the_end_equals_run():
    r = vibwalk.run(DEFAULT, duration=0.5)
    sim = vibwalk.Simulation(DEFAULT, duration=0.5)
    assert sim.time == 0 and sim.end == "running" and not sim.done
    done = 0
    while not sim.done:
        done += sim.step(7)  # not a divisor of the record interval
    assert done == sim.total_steps == 500
    assert sim.end == "finished" and sim.time == pytest.approx(0.5)
    assert sim.step(10) == 0  # past the end: nothing
    same(sim.history(), r.channels)


def test_reset_starts_again():
    sim = vibwalk.Simulation(DEFAULT, duration=0.1)
    sim.step(100)
    first = sim.history()
    sim.reset()
    assert sim.time == 0 and sim.steps == 0 and len(sim.history()["time"]) == 1
    sim.step(100)
    same(sim.history(), first)


def test_state_and_channels_in_channel_units():
    sim = vibwalk.Simulation(DEFAULT, duration=0.1)
    sim.step(20)
    state = dict(zip(sim.state_names, sim.state))
    now = sim.channels()
    assert len(sim.state) == len(sim.state_names)
    assert now["time"] == pytest.approx(sim.time)
    for name in ("joint.knee_l.flex.angle", "joint.hip_r.abd.rate", "com.y", "seg.sacrum.vel.z"):
        assert state[name] == now[name], name
    assert sim.units["joint.knee_l.flex.angle"] == "deg"
    # The initial pose's shoulder abduction, 8 deg in default.xml, in degrees.
    sim.reset()
    assert dict(zip(sim.state_names, sim.state))["joint.shoulder_l.abd.angle"] == pytest.approx(8)
    assert set(sim.platform) == {
        "platform.z", "platform.vz", "platform.az", "platform.roll", "platform.roll_rate",
        "platform.roll_acc",
    }


def test_platform_follows_the_scenario():
    sim = vibwalk.Simulation(DEFAULT, duration=0.2, **{"platform.ramp": 0})  # no fade-in
    sim.step(125)  # t = 0.125 s: a quarter period of 2 Hz, sin(2 pi 2 t) = 1
    assert sim.platform["platform.z"] == pytest.approx(0.005, abs=1e-12)
    assert sim.platform["platform.z"] == sim.channels()["platform.z"]


def step_scenario(tmp_path):
    """default.xml with SOL_L's excitation stepping 0.05 -> 0.4 at 0.4995 s."""
    text = (SCENARIOS / "default.xml").read_text()
    text = text.replace('<model file="../deleva_male.xml"/>',
                        f'<model file="{ROOT / "models" / "deleva_male.xml"}"/>')
    step = ('<excitations default="0.05">\n    <excitation muscle="SOL_L" kind="step" '
            'before="0.05" after="0.4" at="0.4995"/>\n  </excitations>')
    text = text.replace('<excitations default="0.05"/>', step)
    path = tmp_path / "step.xml"
    path.write_text(text)
    return path


def test_set_excitations_is_a_schedule_from_the_next_substep(tmp_path):
    expected = vibwalk.run(step_scenario(tmp_path), duration=1).channels
    sim = vibwalk.Simulation(DEFAULT, duration=1)
    sim.step(500)  # t = 0.5 s
    e = np.full(len(sim.muscle_names), 0.05)
    e[sim.muscle_names.index("SOL_L")] = 0.4
    sim.set_excitations(e)
    sim.step(500)
    assert sim.end == "finished"
    same(sim.history(), expected)
    assert sim.excitations[sim.muscle_names.index("SOL_L")] == 0.4


def test_set_excitations_bad_input():
    sim = vibwalk.Simulation(DEFAULT, duration=0.1)
    n = len(sim.muscle_names)
    with pytest.raises(ValueError, match=rf"^set_excitations: expected {n} values \(the model's muscles in order: SOL_L, SOL_R, .*\), got shape \(3,\)$"):
        sim.set_excitations([0.1, 0.2, 0.3])
    bad = [0.1] * n
    bad[2] = float("nan")
    with pytest.raises(ValueError, match=r"^set_excitations: TA_L is not finite \(nan\)$"):
        sim.set_excitations(bad)
    with pytest.raises(ValueError, match="n must be >= 0"):
        sim.step(-1)


def test_set_excitations_refused_under_the_reflexes():
    reflex = SCENARIOS / "standing_reflex.xml"
    sim = vibwalk.Simulation(reflex, duration=0.1)
    with pytest.raises(RuntimeError, match=r"reflex controller sets the excitations; switch it off with overrides=\{'controller': 'none'\}"):
        sim.set_excitations(np.zeros(len(sim.muscle_names)))
    off = vibwalk.Simulation(reflex, duration=0.1, controller="none")
    off.set_excitations(np.zeros(len(off.muscle_names)))
    off.step(10)


def test_a_python_controller_closes_the_loop():
    # Soleus excitation from the ankle angle, every substep: plantarflexion drive grows as
    # the body leans forward. The loop changes the run, and stays finite.
    sim = vibwalk.Simulation(DEFAULT, duration=0.3)
    i = sim.muscle_names.index("SOL_L")
    names = sim.state_names
    ankle = names.index("joint.ankle_l.flex.angle")
    e = np.full(len(sim.muscle_names), 0.05)
    while not sim.done:
        e[i] = min(1.0, max(0.0, 0.05 + 0.2 * abs(sim.state[ankle])))
        sim.set_excitations(e)
        sim.step()
    assert sim.end == "finished"
    plain = vibwalk.run(DEFAULT, duration=0.3).channels
    assert not np.array_equal(sim.history()["SOL_L.force"], plain["SOL_L.force"])


def test_a_fall_ends_the_stepping_as_it_ends_a_run():
    r = vibwalk.run(DEFAULT, controller="none", duration=3)
    sim = vibwalk.Simulation(DEFAULT, controller="none", duration=3)
    while not sim.done:
        sim.step(1000)
    assert sim.end == r.end == "fell" and sim.fell
    assert sim.message == r.summary["message"]
    same(sim.history(), r.channels)
