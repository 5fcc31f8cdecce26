"""Flight Simulator serious game core (seed 001 §4.5.2.2-§4.5.2.4, Fig. 4.6). No ROS.

Game plane: x east, y north, z up, 1 unit = 1 m of the virtual world (exo_msgs/AircraftState).
Constants the seed leaves open (docs/models/wexos.md, "Decisions") are `FlightParams` fields:

* aircraft: constant speed `speed` = 10 units/s; roll = `roll_gain` * q_J1 (PS) clipped to
  +-`max_roll_deg` = 60 deg; pitch = `pitch_gain` * q_J2 (RUD) clipped to +-`max_pitch_deg`
  = 30 deg (the yaw/FE is not mapped, §4.5.2.2). Coordinated turn: heading rate
  = g tan(roll) / speed (rad/s, counter-clockwise positive for positive roll); climb rate
  = speed sin(pitch); horizontal speed = speed cos(pitch). Altitude clipped to [z_min, z_max].
* targets: `n_targets` = 20, one at a time (§4.5.2.3). Spawn distribution (seeded
  `numpy.random.default_rng(seed)`): relative to the aircraft when the previous target is
  done, bearing offset from the current heading ~ U(-`spawn_bearing_deg`, +) with 60 deg,
  horizontal distance ~ U(`spawn_distance_min`, `spawn_distance_max`) = U(60, 120) units,
  altitude = aircraft altitude + U(-`spawn_dz`, +`spawn_dz`) (20 units), clipped to
  [z_min, z_max] = [0, 60]. The random draws depend only on the seed and the target index.
* hit: 3-D distance aircraft-target <= `hit_radius` = 8 units; a trial not hit within
  `trial_timeout_s` = 90 s ends with RESULT_TIMEOUT and the next target appears.
* errors for the controller (§4.5.2.4, eq. 4.10): e_J1 = signed angle (deg, CCW positive,
  in (-180, 180]) from the aircraft heading to the horizontal projection of aircraft->target;
  e_J2 = z_target - z_aircraft (units).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from exo_control.errors import GameConfigError

GRAVITY = 9.81
PHASE_IDLE, PHASE_REACH, PHASE_DONE = 0, 2, 5          # = exo_msgs/GameStatus
RESULT_NONE, RESULT_HIT, RESULT_TIMEOUT = 0, 1, 3


@dataclass(frozen=True)
class FlightParams:
    speed: float = 10.0
    roll_gain: float = 1.0
    pitch_gain: float = 1.0
    max_roll_deg: float = 60.0
    max_pitch_deg: float = 30.0
    n_targets: int = 20
    spawn_bearing_deg: float = 60.0
    spawn_distance_min: float = 60.0
    spawn_distance_max: float = 120.0
    spawn_dz: float = 20.0
    z_min: float = 0.0
    z_max: float = 60.0
    start_altitude: float = 30.0
    hit_radius: float = 8.0
    trial_timeout_s: float = 90.0
    seed: int = 0

    def __post_init__(self):
        for name in ("speed", "hit_radius", "trial_timeout_s", "spawn_distance_min", "max_roll_deg",
                     "max_pitch_deg"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise GameConfigError(f"flight.{name}: must be > 0, got {v}")
        if self.spawn_distance_max < self.spawn_distance_min:
            raise GameConfigError("flight.spawn_distance_max: must be >= spawn_distance_min")
        if self.n_targets < 1:
            raise GameConfigError(f"flight.n_targets: must be >= 1, got {self.n_targets}")
        if not self.z_min < self.z_max:
            raise GameConfigError("flight.z_min/z_max: need z_min < z_max")
        if self.max_roll_deg >= 90.0:
            raise GameConfigError("flight.max_roll_deg: must be < 90 (tan(roll) diverges)")


@dataclass
class Aircraft:
    position: np.ndarray = field(default_factory=lambda: np.zeros(3))
    heading: float = 0.0   # rad from +x toward +y
    roll: float = 0.0
    pitch: float = 0.0


def heading_error_deg(position, heading: float, target) -> float:
    """e_J1 (deg): CCW angle from the heading to the horizontal aircraft->target vector."""
    d = np.asarray(target, float)[:2] - np.asarray(position, float)[:2]
    if not np.any(d):
        return 0.0
    err = np.arctan2(d[1], d[0]) - heading
    return float(np.degrees(np.arctan2(np.sin(err), np.cos(err))))


def vertical_error(position, target) -> float:
    """e_J2 (units): target altitude - aircraft altitude."""
    return float(np.asarray(target, float)[2] - np.asarray(position, float)[2])


class FlightGame:
    """Aircraft, target sequence and trial segmentation of one session."""

    def __init__(self, params: FlightParams | None = None):
        self.p = params or FlightParams()
        self.aircraft = Aircraft(position=np.array([0.0, 0.0, self.p.start_altitude]))
        self.target_id = 0          # 1-based id of the current target (0 before start)
        self.target = None          # (3,) position
        self.phase = PHASE_IDLE
        self.result = RESULT_NONE
        self.trial_time = 0.0
        self.time = 0.0
        self.results: list[int] = []

    # ---- targets ------------------------------------------------------------------------
    def _spawn(self) -> np.ndarray:
        """Target `self.target_id` from its own seeded stream (same draws for the same seed)."""
        rng = np.random.default_rng([self.p.seed, self.target_id])
        u_b, u_d, u_z = rng.random(3)
        bearing = self.aircraft.heading + np.radians(self.p.spawn_bearing_deg) * (2 * u_b - 1)
        dist = self.p.spawn_distance_min + (self.p.spawn_distance_max - self.p.spawn_distance_min) * u_d
        a = self.aircraft.position
        z = np.clip(a[2] + self.p.spawn_dz * (2 * u_z - 1), self.p.z_min, self.p.z_max)
        return np.array([a[0] + dist * np.cos(bearing), a[1] + dist * np.sin(bearing), z])

    def start(self):
        self.target_id = 1
        self.target = self._spawn()
        self.phase = PHASE_REACH
        self.result = RESULT_NONE
        self.trial_time = 0.0

    @property
    def done(self) -> bool:
        return self.phase == PHASE_DONE

    def errors(self) -> tuple:
        """(e_J1 deg, e_J2 units) to the current target; (0, 0) without one."""
        if self.target is None or self.done:
            return 0.0, 0.0
        a = self.aircraft
        return heading_error_deg(a.position, a.heading, self.target), vertical_error(a.position, self.target)

    # ---- dynamics -----------------------------------------------------------------------
    def step(self, q_j1: float, q_j2: float, dt: float) -> bool:
        """Advance by dt (s) with joints J1, J2 (rad). Returns True when a trial ended now."""
        if not (np.isfinite(q_j1) and np.isfinite(q_j2) and np.isfinite(dt) and dt > 0):
            raise GameConfigError(f"flight.step: need finite joints and dt > 0, got {q_j1}, {q_j2}, {dt}")
        if self.phase == PHASE_IDLE:
            self.start()
        if self.done:
            return False
        p, a = self.p, self.aircraft
        a.roll = float(np.clip(p.roll_gain * q_j1, -np.radians(p.max_roll_deg), np.radians(p.max_roll_deg)))
        a.pitch = float(np.clip(p.pitch_gain * q_j2, -np.radians(p.max_pitch_deg), np.radians(p.max_pitch_deg)))
        a.heading = float(np.arctan2(np.sin(a.heading + GRAVITY * np.tan(a.roll) / p.speed * dt),
                                     np.cos(a.heading + GRAVITY * np.tan(a.roll) / p.speed * dt)))
        h = p.speed * np.cos(a.pitch)
        a.position = a.position + dt * np.array([h * np.cos(a.heading), h * np.sin(a.heading),
                                                 p.speed * np.sin(a.pitch)])
        a.position[2] = np.clip(a.position[2], p.z_min, p.z_max)
        self.time += dt
        self.trial_time += dt
        if np.linalg.norm(a.position - self.target) <= p.hit_radius:
            return self._end_trial(RESULT_HIT)
        if self.trial_time >= p.trial_timeout_s:
            return self._end_trial(RESULT_TIMEOUT)
        return False

    def _end_trial(self, result: int) -> bool:
        self.results.append(result)
        self.result = result
        if self.target_id >= self.p.n_targets:
            self.phase = PHASE_DONE
            return True
        self.target_id += 1
        self.target = self._spawn()
        self.trial_time = 0.0
        return True
