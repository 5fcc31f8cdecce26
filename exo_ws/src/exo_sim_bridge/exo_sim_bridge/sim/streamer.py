"""Online simulated subject for the ``sim_human`` node, free of ROS.

``SimStreamer.next_sample()`` advances the prescribed motion by one suit period (1 / ``rate``)
and returns a ``SimSample``: the state, the MuJoCo truth, the noisy IMU readings, the world
segment kinematics of the 23 MVN segments, and the ``shoe_rate / rate`` noisy shoe samples of
the period. ``follow_target(point)`` switches from the built-in sequence to external targets, each reached
by a minimum-jerk motion from the current tool-tip reference; an unreachable target raises
``TargetOutOfReach`` and is not taken. The overhead game (``game/target`` + ``game/status``) is
followed with ``on_game_target`` (go to the trial's start point) and ``on_game_phase`` (reach the
target when the game enters REACH, i.e. after the start dwell).
``mvn_frame(sample)`` packs a sample as an ``exo_estimation.ingest.mvn_frame.MvnFrame`` whose
numbers all come from MuJoCo (not from the Pinocchio fake of ``fake_mvn``), for the UDP path.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from exo_estimation.ingest.mvn_frame import MvnFrame
from exo_estimation.ingest.mvn_segments import SEGMENT_NAMES, segment_id
from exo_sim_bridge.sim.exo_loads import links_of, unpack
from exo_sim_bridge.sim.noise import NoiseParams, SensorNoise
from exo_sim_bridge.sim.overhead_motion import MotionFrame, TargetFollower
from exo_sim_bridge.sim.session import SessionConfig, build_session
from exo_sim_bridge.sim.shoe_layout import combine
from exo_sim_bridge.sim.truth import FEET, AppliedLoads, TruthFrame

GRAVITY = np.array([0.0, 0.0, -9.81])
PHASE_REACH = 2  # exo_msgs/GameStatus.PHASE_REACH


@dataclass
class SimSample:
    index: int
    frame: MotionFrame
    truth: TruthFrame
    imu_acc: np.ndarray
    imu_gyro: np.ndarray
    imu_quat_xyzw: np.ndarray
    segments: tuple  # pos, quat_xyzw, lin_vel, ang_vel, lin_acc, ang_acc (world, 23 rows)
    shoe_t: np.ndarray  # (r,) the shoe instants of this period
    shoe_readings: np.ndarray  # (r, 4, 6) noisy, sensor frames

    def foot_wrenches_measured(self, sensors) -> np.ndarray:
        """(2, 6) foot wrenches of the last shoe sample, foot frames (recombined readings)."""
        return combine(sensors, self.shoe_readings[-1], FEET)


class SimStreamer:
    """The simulated subject, one suit sample at a time (``config.n_trials`` built-in trials, then
    holding the target, until ``follow_target`` switches to external targets)."""

    def __init__(self, config: SessionConfig) -> None:
        self.config = config
        (self.subject, self.geometry, self.planner, self.motion, self.truth) = build_session(config)
        self.noise = SensorNoise(config.noise or NoiseParams.zero(), len(self.subject.imu_names),
                                 len(self.subject.shoe_sensors), seed=config.seed)
        self.decim = int(round(config.shoe_rate / config.rate))
        self.seg_bodies = [self.subject.body_id(s) for s in SEGMENT_NAMES]
        self.lh_force = np.asarray(config.left_hand_force, dtype=float)
        self.exo_links = links_of(config.exo) if config.exo is not None else ()
        self._frame = self.motion.current()
        self._index = 0
        self._follower: TargetFollower | None = None

    @property
    def t(self) -> float:
        return self._frame.t

    def follow_target(self, point) -> None:
        """Reach ``point`` (world, m) from now on (external target mode)."""
        if self._follower is None:
            follower = TargetFollower(self.geometry, start=self._frame.tip_ref,
                                      reach_duration=self.config.reach_duration)
            follower.set_target(point, self.t)
            self._follower = follower
            self.motion.planner = follower
        else:
            self._follower.set_target(point, self.t)

    # ----------------------------------------------------------------- the game (seed 003 §III)
    def on_game_target(self, target_id: int, position, start_point) -> None:
        """A new trial of the overhead game: go to its start point (START phase), and remember
        the target for the REACH phase (``on_game_phase``). Raises TargetOutOfReach."""
        self.geometry.check_reachable(position, "target")
        self.follow_target(start_point)
        self._game_trial = (int(target_id), np.asarray(position, dtype=float), False)

    def on_game_phase(self, target_id: int, phase: int) -> None:
        """Game phase update (exo_msgs/GameStatus numbering: 2 = REACH): reach the target once."""
        trial = getattr(self, "_game_trial", None)
        if trial is None or trial[0] != int(target_id) or trial[2] or int(phase) != PHASE_REACH:
            return
        self.follow_target(trial[1])
        self._game_trial = (trial[0], trial[1], True)

    def _truth(self, frame: MotionFrame) -> TruthFrame:
        exo_f = exo_p = exo_m = None
        if self.config.exo is not None:
            exo_f, exo_p, exo_m = unpack(self.config.exo(frame.t, frame.q))
        return self.truth.compute(frame.q, frame.v, frame.a,
                                  AppliedLoads(self.lh_force, self.geometry.left_hand_link_point, exo_f, exo_p, exo_m,
                                               self.exo_links or None))

    def next_sample(self) -> SimSample:
        """The sample at the current time (suit and first shoe instant), then the following
        ``shoe_rate / rate - 1`` shoe instants; the motion ends one suit period later."""
        frame = self._frame
        first = self._truth(frame)
        segments = self.truth.segment_kinematics(self.seg_bodies)  # same MuJoCo state as `first`
        acc, gyro, quat = self.noise.imu(first.imu_acc, first.imu_gyro, first.imu_quat_xyzw)
        shoe_t, shoe = [frame.t], [self.noise.shoes(first.shoe_wrenches)]
        for _ in range(self.decim - 1):
            f = self.motion.step()
            shoe_t.append(f.t)
            shoe.append(self.noise.shoes(self._truth(f).shoe_wrenches))
        sample = SimSample(self._index, frame, first, acc, gyro, quat, segments,
                           np.array(shoe_t), np.array(shoe))
        self._frame = self.motion.step()
        self._index += 1
        return sample


def mvn_frame(sample: SimSample, subject) -> MvnFrame:
    """The MVN frame of a sample (segments, trackers: orientation, free and proper acceleration,
    gyro; centre of mass; the magnetic field is not simulated: zeros)."""
    pos, quat, lv, av, la, aa = sample.segments
    R = np.array([_rot(q) for q in sample.imu_quat_xyzw])
    free = np.einsum("kij,kj->ki", R, sample.imu_acc) + GRAVITY
    return MvnFrame(
        sample_counter=sample.index, time_code_ms=int(round(sample.frame.t * 1000.0)),
        segment_ids=np.arange(1, len(SEGMENT_NAMES) + 1), position=pos, orientation_xyzw=quat,
        velocity=lv, acceleration=la, angular_velocity=av, angular_acceleration=aa,
        tracker_segment_ids=np.array([segment_id(link) for link in subject.imu_links]),
        tracker_orientation_xyzw=sample.imu_quat_xyzw, tracker_free_acceleration=free,
        tracker_acceleration=sample.imu_acc, tracker_angular_velocity=sample.imu_gyro,
        tracker_magnetic_field=np.zeros((len(subject.imu_links), 3)),
        com_position=sample.truth.com[0].copy(), com_velocity=sample.truth.com[1].copy(),
        com_acceleration=sample.truth.com[2].copy(),
        message_types=("02", "21", "22", "23", "24", "25"))


def _rot(q_xyzw: np.ndarray) -> np.ndarray:
    x, y, z, w = q_xyzw
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
