"""Flight Simulator game core (seed 001 §4.5.2)."""
import numpy as np
import pytest

from exo_control.errors import GameConfigError
from exo_control.game.flight import (PHASE_DONE, RESULT_HIT, RESULT_TIMEOUT, FlightGame, FlightParams,
                                     heading_error_deg, vertical_error)


def test_errors_sign_and_units():
    assert heading_error_deg([0, 0, 0], 0.0, [10, 10, 5]) == pytest.approx(45.0)   # CCW positive
    assert heading_error_deg([0, 0, 0], np.pi / 2, [10, 0, 0]) == pytest.approx(-90.0)
    assert heading_error_deg([0, 0, 0], 0.0, [-10, 0, 0]) == pytest.approx(180.0)
    assert vertical_error([0, 0, 3], [5, 5, 10]) == pytest.approx(7.0)


def test_constant_speed_and_coordinated_turn():
    g = FlightGame(FlightParams(trial_timeout_s=1000, hit_radius=0.1, spawn_distance_min=5000,
                                spawn_distance_max=5001))
    g.start()
    p0 = g.aircraft.position.copy()
    g.step(0.0, 0.0, 1.0)
    assert np.linalg.norm(g.aircraft.position - p0) == pytest.approx(10.0)
    h0 = g.aircraft.heading
    g.step(np.radians(30.0), 0.0, 0.1)  # roll 30 deg -> heading rate g tan(30)/v
    assert g.aircraft.heading - h0 == pytest.approx(9.81 * np.tan(np.radians(30)) / 10 * 0.1)


def test_targets_seeded_and_segmented():
    p = FlightParams(n_targets=3, trial_timeout_s=2.0)
    a, b = FlightGame(p), FlightGame(p)
    a.start(), b.start()
    assert np.allclose(a.target, b.target)
    d = np.linalg.norm(a.target[:2] - a.aircraft.position[:2])
    assert p.spawn_distance_min <= d <= p.spawn_distance_max
    assert abs(heading_error_deg(a.aircraft.position, a.aircraft.heading, a.target)) <= p.spawn_bearing_deg + 1e-9
    ends = [a.step(0.0, 0.0, 0.1) for _ in range(100)]
    assert sum(ends) == 3 and a.phase == PHASE_DONE and a.results == [RESULT_TIMEOUT] * 3
    assert FlightGame(FlightParams(seed=1))._spawn() is not None


def test_steering_reaches_targets():
    """A proportional pilot on e_J1, e_J2 hits all twenty targets."""
    g = FlightGame(FlightParams(seed=4))
    g.start()
    for _ in range(20000):
        e1, e2 = g.errors()
        g.step(np.radians(np.clip(e1, -40, 40)), np.clip(0.03 * e2, -0.8, 0.28), 0.02)
        if g.done:
            break
    assert g.done and g.results == [RESULT_HIT] * 20


def test_bad_params_named():
    with pytest.raises(GameConfigError, match="hit_radius"):
        FlightParams(hit_radius=0.0)
    with pytest.raises(GameConfigError, match="dt"):
        FlightGame().step(0.0, 0.0, -1.0)
