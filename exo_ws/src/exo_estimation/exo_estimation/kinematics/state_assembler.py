"""The suit's two streams paired into human states: the human_state node's logic, without ROS.

Shared by the `human_state` node (live subscriptions) and `exo reestimate`
(``exo_bag.estimation_pipeline.HumanStatePipeline``, a bag): both decode the messages
(``nodes.convert``) and hand the decoded frames to one `HumanStateAssembler`, so the pairing
rule exists once.

Rule (seed 003 §III-A; node docstring): a SegmentKinematics frame is paired with the ImuFrame of
the same MVN sample counter, whose gyros (rotated to world) give the angular velocities of the
instrumented links when `velocity_source` is "gyros" (or the frame has no segment twists) and
`use_gyros`. Whenever the gyros are wanted and IMU frames flow, segment frames wait in arrival
order for their ImuFrame, at most `max_wait` of them; beyond, the oldest goes without gyros.
The base velocity and accelerations come from the Pelvis twist and the segment accelerations
(`HumanStateTracker`).

IK quality: a state the tracker flags (IK not converged, a segment residual or direction error
above its threshold: state_tracker.py) is counted (`ik_flagged`, `last_flagged`) and **not**
returned, so neither the node nor the re-estimation uses it; the per-segment residuals of the
last `RESIDUAL_WINDOW` frames are summarized by `residual_summary()` for the diagnostics.

Calibration (kinematics/calibration.py): `request_calibration(n)` averages the next `n` segment
frames (the subject holds a T-pose or an N-pose), computes `seg_R_link` from them and gives it to
the tracker; `calibration` then holds it (source "held pose") and `calibration_changed` is set
once for the caller to publish it.

Decimation (`decimation` N, default 1): only the suit frames whose MVN sample counter is a
multiple of N become states (by the counter, not by arrival, so that the live node and
`exo reestimate` keep the same frames, whatever was lost on the way). The states, and so the
torques, come at `rate_hz / N`; the tracker's acceleration filter runs at that rate. Decided
2026-12-17: on a 2-core machine the chain of one frame (ingestion, human_state, the estimator)
costs about 3-4 ms, so a 240 Hz suit cannot be estimated frame by frame, and the graph fell
behind and lost suit frames (docs/graph.md). IIT's human-dynamics-estimation runs its
estimator on a period of its own, not at the suit's rate, too. With `decimation: 4` a 240 Hz
suit is ingested and recorded at 240 Hz and estimated at 60 Hz.
"""
from __future__ import annotations

import time
from collections import Counter, OrderedDict

import numpy as np

from dataclasses import dataclass

from exo_runtime.parameters import ParamsBase, param
from exo_runtime.ring_buffer import RingBuffer

from exo_estimation.errors import ExoEstimationError
from exo_estimation.ingest.imu_from_mvn import world_angular_velocities
from exo_estimation.ingest.mvn_segments import SEGMENT_NAMES
from exo_estimation.kinematics.calibration import PoseCalibrator, SegmentCalibration, average_frames
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # imported where used: the tracker's modules load scipy.signal (2-4 s), which
    # `exo reestimate`'s main process, reading only `HumanStateParams`, does not need
    from exo_estimation.kinematics.state_tracker import HumanStateData, HumanStateTracker

VELOCITY_SOURCES = ("segments", "gyros")
KEPT_IMU_FRAMES = 50  # ImuFrames kept for pairing (the newest)
RESIDUAL_WINDOW = 240  # frames summarized by residual_summary()


@dataclass(frozen=True)
class HumanStateParams(ParamsBase):
    """The human_state node's parameters (one schema: the node, `exo reestimate`, the tests)."""

    urdf_path: str = param("exoSubject01", "human model: a path, a package:// URI or a subject name")
    models_dir: str = param("", "folder where third-party model names (humanSubjectNN) resolve; "
                                "empty: EXO_HUMAN_MODELS, else the optional data")
    use_gyros: bool = param(True, "use the IMU gyros (rotated to world) for the instrumented links' rates")
    velocity_source: str = param("gyros", "angular velocities from the gyros or the segments' twists",
                                 choices=VELOCITY_SOURCES)
    acceleration_source: str = param("segments", "accelerations exact from the segment kinematics, or the "
                                     "causal filter", choices=("segments", "filter"))
    max_wait_frames: int = param(10, "segment frames held while waiting for their ImuFrame", low=0, high=10000)
    rate_hz: float = param(240.0, "suit sample rate (sets the filter delay)", unit="Hz", low=1.0, high=10000.0)
    decimation: int = param(1, "a state for every Nth suit frame only (MVN sample counter a multiple of N): "
                            "states and torques at rate_hz / N", low=1, high=1000)
    accel_window: int = param(5, "samples of the causal acceleration filter (delay (N-1)/2 periods)",
                              low=3, high=101)
    ik_tolerance: float = param(1e-7, "IK convergence tolerance", unit="rad", low=1e-15, high=1.0)
    ik_max_iterations: int = param(30, "IK iterations at most per articulation and frame", low=1, high=10000)
    ik_residual_threshold_deg: float = param(45.0, "a frame with a segment's weighted IK residual above this is "
                                             "flagged and not published", unit="deg", low=1e-3, high=180.0)
    ik_direction_threshold_deg: float = param(30.0, "a frame with a fitted segment pointing further than this from its "
                                              "measured child segment is flagged (a wrong calibration)", unit="deg",
                                              low=1e-3, high=180.0)
    segment_calibration_rpy: tuple[float, ...] = param((), "seg_R_link per MVN segment in ID order, 23 x 3 "
                                                       "roll-pitch-yaw values; empty: identity", unit="rad")
    calibration_frames: int = param(120, "frames averaged by the ~/calibrate service (held T- or N-pose)",
                                    low=1, high=100000)
    calibration_topic: str = param("human_state/calibration", "output: std_msgs/String, the calibration in use "
                                   "(JSON, transient local)")
    segments_topic: str = param("xsens/segments", "input: exo_msgs/SegmentKinematics")
    imu_topic: str = param("xsens/imu_frame", "input: exo_msgs/ImuFrame (gyros)")
    state_topic: str = param("human_state", "output: exo_msgs/HumanState")
    joint_states_topic: str = param("joint_states", "output: sensor_msgs/JointState")
    executor: str = param("events", "rclpy executor of the node's own process (exo_runtime.node_runner."
                          "default_executor; in a one_process deployment, compose's EXO_EXECUTOR)",
                          choices=("events", "single"))
    diagnostic_period_s: float = param(1.0, "period of /diagnostics (0: none)", unit="s", low=0.0, high=3600.0)
    queue_depth: int = param(1000, "reliable QoS history (~4 s at 240 Hz)", low=1, high=100000)


class HumanStateAssembler:
    """Feed decoded frames with `add_imu` / `add_segments`; each returns the states it completed
    as ``(segment frame dict, HumanStateData)`` in order. Counters for the diagnostics."""

    def __init__(self, model, tracker: HumanStateTracker, use_gyros: bool = True,
                 velocity_source: str = "gyros", max_wait: int = 10, decimation: int = 1):
        if velocity_source not in VELOCITY_SOURCES:
            raise ExoEstimationError(f"velocity_source: expected 'segments' or 'gyros', got '{velocity_source}'")
        if int(decimation) != decimation or decimation < 1:
            raise ExoEstimationError(f"decimation: expected an integer >= 1, got {decimation}")
        self.model, self.tracker = model, tracker
        self.decimation = int(decimation)
        self.decimated = 0  # segment frames left out by the decimation
        self.use_gyros, self.velocity_source, self.max_wait = bool(use_gyros), velocity_source, int(max_wait)
        self._imu: OrderedDict[int, dict] = OrderedDict()
        self._waiting: OrderedDict[int, dict] = OrderedDict()
        self._imu_seen = False
        self.frames = self.errors = self.with_gyros = 0
        self.acc_frames = {"segments": 0, "filter": 0}
        self.ik_time = RingBuffer(2000)  # s, the last frames' state computation times (exo_runtime.ring_buffer)
        self.last_error = ""
        self.ik_flagged = 0
        self.last_flagged = ""
        self.flag_reasons: Counter = Counter()
        self._res_sum = self._res_max = None
        self._res_n = 0
        self._residuals: RingBuffer | None = None  # (RESIDUAL_WINDOW, fitted segments), made at the first frame
        self._iterations = RingBuffer(RESIDUAL_WINDOW)
        self.calibration: SegmentCalibration | None = None
        self.calibration_changed = False
        self._calib_frames: list | None = None
        self._calib_needed = 0

    @classmethod
    def from_params(cls, p: "HumanStateParams", model=None) -> "HumanStateAssembler":
        """Built from the human_state node's parameters (`HumanStateParams`: the node declares
        them, `exo reestimate` and `exo import-mvnx` read them from a ROS 2 parameter file).
        Raises ExoEstimationError naming a bad parameter."""
        import pinocchio as pin

        from exo_estimation.kinematics.state_tracker import HumanStateTracker
        from exo_estimation.model.human_model import HumanModel

        calib = list(p.segment_calibration_rpy)
        if len(calib) not in (0, 1, 3 * len(SEGMENT_NAMES)):
            raise ExoEstimationError(f"segment_calibration_rpy: {len(calib)} values, expected {3 * len(SEGMENT_NAMES)} or none")
        cal = SegmentCalibration.from_rpy(calib) if len(calib) > 1 else None
        model = model if model is not None else HumanModel.from_urdf(p.urdf_path, p.models_dir or None)
        # the tracker sees every `decimation`-th frame: its filter's rate is the states' rate
        args = (SEGMENT_NAMES, p.rate_hz / p.decimation, p.accel_window, cal.segment_R_link if cal else None, p.ik_tolerance,
                p.ik_max_iterations, p.acceleration_source, p.ik_residual_threshold_deg, p.ik_direction_threshold_deg)
        tracker = HumanStateTracker(model, *args)  # MeasurementError (an ExoEstimationError) names it
        asm = cls(model, tracker, p.use_gyros, p.velocity_source, p.max_wait_frames, p.decimation)
        asm.urdf = p.urdf_path
        asm.calibration = cal
        asm._tracker_args = args
        return asm

    def warm_up(self, frames: int = 3) -> float:
        """Run a throwaway tracker of the same model and settings on a few frames of the model's
        own motion (ideal suit, `ingest.fake_mvn`), so that the first real frame does not pay the
        first-call costs; this assembler's state is untouched. Returns the seconds it took."""
        from exo_estimation.ingest.fake_mvn import builtin_motion, frame_from_model
        from exo_estimation.kinematics.state_tracker import HumanStateTracker

        t0 = time.perf_counter()
        args = getattr(self, "_tracker_args", None)
        if args is None:  # built without from_params: nothing to copy the settings from
            return 0.0
        tr = twin = HumanStateTracker(self.model, *args)
        rate = args[1]
        for t, q, v, a in builtin_motion(self.model, rate, frames / rate):
            f = frame_from_model(self.model, q, v, a)
            rows = [list(f.segment_names).index(s) for s in tr.segments]
            base = rows[tr.segments.index(self.model.base_link)]
            twin.update(t, f.position[rows], f.orientation_xyzw[rows], f.velocity[base],
                        {s: f.angular_velocity[r] for s, r in zip(tr.segments, rows)},
                        f.acceleration[base], f.angular_acceleration[rows])
        return time.perf_counter() - t0

    # ---------------------------------------------------------------- calibration
    def request_calibration(self, n_frames: int) -> None:
        """Calibrate on the next `n_frames` segment frames (module docstring)."""
        if int(n_frames) < 1:
            raise ExoEstimationError(f"calibration_frames: must be >= 1, got {n_frames}")
        self._calib_frames, self._calib_needed = [], int(n_frames)

    @property
    def calibrating(self) -> bool:
        return self._calib_frames is not None

    def _collect_calibration(self, position: np.ndarray, orientation: np.ndarray) -> None:
        self._calib_frames.append((position, orientation))
        if len(self._calib_frames) < self._calib_needed:
            return
        frames, self._calib_frames = self._calib_frames, None
        try:
            p, q = average_frames([f[0] for f in frames], [f[1] for f in frames])
            cal = PoseCalibrator(self.model).calibrate(p, q, f"held pose ({len(frames)} frames)")
        except ExoEstimationError as exc:
            self.errors += 1
            self.last_error = f"calibration failed: {exc}"
            return
        self.tracker.set_calibration(cal.segment_R_link)
        self.calibration, self.calibration_changed = cal, True

    # ---------------------------------------------------------------- IK quality
    def residual_summary(self, window: bool = True) -> dict[str, tuple[float, float]]:
        """{segment: (mean, max) weighted IK residual in deg} over the last `RESIDUAL_WINDOW`
        frames (`window`) or every frame so far; flagged frames included."""
        if window:
            if not self._residuals:
                return {}
            R = self._residuals.view()
            m, x = np.degrees(R.mean(axis=0)), np.degrees(R.max(axis=0))
            return {s: (float(m[k]), float(x[k])) for k, s in enumerate(self.tracker.fitted)}
        if not self._res_n:
            return {}
        m, x = np.degrees(self._res_sum / self._res_n), np.degrees(self._res_max)
        return {s: (float(m[k]), float(x[k])) for k, s in enumerate(self.tracker.fitted)}

    @property
    def iterations_mean(self) -> float:
        return float(self._iterations.view().mean()) if self._iterations else 0.0

    # ---------------------------------------------------------------- input
    def decode_error(self, topic: str, exc: Exception) -> None:
        """Count an undecodable message (the caller's decoder raised `exc`)."""
        self.errors += 1
        self.last_error = f"{topic}: undecodable message: {exc}"

    def keeps(self, sample_counter: int) -> bool:
        """Whether the frame of this MVN sample counter becomes a state (the decimation)."""
        return sample_counter % self.decimation == 0

    def add_imu(self, frame) -> list[tuple[dict, HumanStateData]]:
        """An ImuFrameData (ingest.imu_from_mvn): its gyros, kept for the segment frame of the
        same sample counter (ignored without `use_gyros`, or when the decimation leaves the frame out)."""
        out: list = []
        if not self.use_gyros or not self.keeps(frame.sample_counter):
            return out
        self._imu[frame.sample_counter] = world_angular_velocities(frame)
        self._imu_seen = True
        while len(self._imu) > KEPT_IMU_FRAMES:
            self._imu.popitem(last=False)
        self._drain(out)
        return out

    def add_segments(self, seg: dict) -> list[tuple[dict, HumanStateData]]:
        """A decoded SegmentKinematics (``convert.segment_kinematics_from_cdr``)."""
        out: list = []
        if not self.keeps(seg["sample_counter"]):
            self.decimated += 1
            return out
        self._waiting[seg["sample_counter"]] = seg
        self._drain(out)
        return out

    @property
    def pending(self) -> int:
        """Segment frames still waiting for their ImuFrame."""
        return len(self._waiting)

    def flush(self) -> list[tuple[dict, HumanStateData]]:
        """The end of the input: the waiting segment frames, in order, with the gyros they have."""
        out: list = []
        while self._waiting:
            _, seg = self._waiting.popitem(last=False)
            st = self._process(seg)
            if st is not None:
                out.append((seg, st))
        return out

    # ---------------------------------------------------------------- pairing
    def _drain(self, out: list) -> None:
        """The waiting segment frames in arrival order; the oldest waits for its ImuFrame (other
        topic, may be behind) unless more than `max_wait` are queued."""
        while self._waiting:
            counter, seg = next(iter(self._waiting.items()))
            if (self._wants_gyros(seg) and self._imu_seen and counter not in self._imu
                    and len(self._waiting) <= self.max_wait):
                return
            del self._waiting[counter]
            st = self._process(seg)
            if st is not None:
                out.append((seg, st))

    def _wants_gyros(self, seg: dict) -> bool:
        return self.use_gyros and (self.velocity_source == "gyros" or seg["angular_velocity"] is None)

    def _process(self, seg: dict) -> HumanStateData | None:
        try:
            index = {n: k for k, n in enumerate(seg["names"])}
            missing = [s for s in SEGMENT_NAMES if s not in index]
            if missing:
                raise ExoEstimationError(f"segment_names: missing {missing[:3]}")
            rows = [index[s] for s in SEGMENT_NAMES]
            omegas = {}
            if seg["angular_velocity"] is not None:
                omegas = {s: seg["angular_velocity"][index[s]] for s in SEGMENT_NAMES}
            gyros = self._imu.pop(seg["sample_counter"], None)
            if gyros and self._wants_gyros(seg):
                omegas.update(gyros)
                self.with_gyros += 1
            base = index[self.model.base_link]
            vbase = seg["velocity"][base] if seg["velocity"] is not None else None
            abase = alphas = None
            if seg["acceleration"] is not None and seg["angular_acceleration"] is not None:
                abase, alphas = seg["acceleration"][base], seg["angular_acceleration"][rows]
            if self._calib_frames is not None:
                self._collect_calibration(seg["position"][rows], seg["orientation_xyzw"][rows])
            t0 = time.perf_counter()
            st = self.tracker.update(seg["t"], seg["position"][rows], seg["orientation_xyzw"][rows], vbase,
                                     omegas if omegas and self.model.base_link in omegas else None, abase, alphas)
            self.ik_time.append(time.perf_counter() - t0)
        except ExoEstimationError as exc:
            self.errors += 1
            self.last_error = str(exc)
            return None
        if st.ik_segment_residual_rad is not None:
            r = st.ik_segment_residual_rad
            if self._residuals is None or self._residuals.width != len(r):
                self._residuals = RingBuffer(RESIDUAL_WINDOW, len(r))
            self._residuals.append(r)
            self._res_sum = r.copy() if self._res_sum is None else self._res_sum + r
            self._res_max = r.copy() if self._res_max is None else np.maximum(self._res_max, r)
            self._res_n += 1
        self._iterations.append(st.ik_iterations)
        if st.ik_flagged:
            self.ik_flagged += 1
            self.flag_reasons[st.ik_flag_kind] += 1
            self.last_flagged = f"t={seg['t']:.3f} s, sample {seg['sample_counter']}: {st.ik_flag_reason}"
            return None
        self.acc_frames[st.acceleration_source] += 1
        self.frames += 1
        return st
