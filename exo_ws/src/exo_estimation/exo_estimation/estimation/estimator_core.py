"""The torque_estimator's logic without ROS: parameters, synchronization, estimation, counters.

One object, two drivers: the live node (`nodes/torque_estimator.py`: subscriptions call
`add_state` / `add_group`, a timer and each arrival call `ready`) and the offline re-estimation
(`exo_bag.estimation_pipeline`: a bag's messages in storage order, `ready(..., complete=True)`,
`ready(..., end=True)` at the end). Messages are any objects with the exo_msgs attributes (rclpy
messages live, rosbags messages from a bag): `exo_estimation.convert` reads both.

Synchronization (seed 003 §II-D): a human state at stamp t is estimated with, per sensor group
(IMUs, shoes, exoskeleton in session WE: whichever model runs, `exo_topic` carrying PAEXO's
exo_msgs/PaexoForces or any model's exo_msgs/LinkWrenches, on as many links as it loads), the message whose stamp is nearest t within
`sync_tolerance_s`; a group with no such message once its newer messages have passed t, or after
`stale_timeout_s` of waiting, is missing from that frame (flagged degraded; a stale message is
never reused). A group never received yet is waited for `startup_timeout_s`. The rule is
`estimation.frame_sync`.
"""
from __future__ import annotations

import time
from collections import deque
from dataclasses import dataclass

import numpy as np
from exo_runtime.parameters import ParamsBase, param
from exo_runtime.ring_buffer import RingBuffer

from exo_estimation import convert
from exo_estimation.errors import ExoEstimationError, MeasurementError
from exo_estimation.estimation.estimator import Estimator, TorqueEstimate
from exo_estimation.estimation.frame_sync import WAIT, StampBuffer, group_choice
from exo_estimation.estimation.params import EstimatorParams, payloads_from_flat
from exo_estimation.model.resolve import DEFAULT_SUBJECT

NODE_NAME = "torque_estimator"
EXO_TYPES = ("auto", "PaexoForces", "LinkWrenches")


@dataclass(frozen=True)
class TorqueEstimatorParams(ParamsBase):
    """The torque_estimator's own parameters (the covariances are `EstimatorParams`)."""

    urdf_path: str = param(DEFAULT_SUBJECT, "human model: a path, a package:// URI or a subject name")
    models_dir: str = param("", "folder where third-party model names (humanSubjectNN) resolve; "
                                "empty: EXO_HUMAN_MODELS, else the optional data")
    mode: str = param("sot", "sot: Task 1 + Task 2 (unknown hand wrenches estimated); task2: Task 2 alone",
                      choices=("sot", "task2"))
    session: str = param("WE", "NE: IMUs + shoes; WE: plus the exoskeleton wrenches (seed 003 eq. 11-12)",
                         choices=("NE", "WE"))
    sync_tolerance_s: float = param(0.005, "largest stamp difference between a human state and a sensor message",
                                    unit="s", low=0.0, high=1.0)
    stale_timeout_s: float = param(0.5, "wall time a state waits for a group that has delivered before",
                                   unit="s", low=0.0, high=60.0)
    startup_timeout_s: float = param(5.0, "wall time a state waits for a group never received yet",
                                     unit="s", low=0.0, high=600.0)
    max_pending: int = param(2000, "human states held while waiting for their sensor groups", low=1, high=10 ** 6)
    compute_variance: bool = param(True, "compute the posterior torque variances")
    payload_links: tuple[str, ...] = param(("RightHand",), "links holding a known payload (the tool)", kind="str[]")
    payload_masses: tuple[float, ...] = param((0.66,), "payload masses, one per payload link (0: none)",
                                              unit="kg", low=0.0, high=1000.0)
    payload_points: tuple[float, ...] = param((0.0, 0.0, 0.0), "payload centres of mass, 3 per payload link, "
                                              "link frame", unit="m", low=-10.0, high=10.0)
    state_topic: str = param("human_state", "input: exo_msgs/HumanState")
    imu_topic: str = param("xsens/imu_frame", "input: exo_msgs/ImuFrame")
    shoes_topic: str = param("shoes/wrenches", "input: exo_msgs/LinkWrenches of the feet")
    exo_topic: str = param("paexo/forces", "input (session WE): the exoskeleton's support wrenches "
                           "(paexo_injection: paexo/forces; exo_injection: exo/wrenches)")
    exo_type: str = param("auto", "message type of exo_topic: PaexoForces (its wrenches), LinkWrenches, or "
                          "auto: PaexoForces when exo_topic ends in paexo/forces, else LinkWrenches",
                          choices=EXO_TYPES)
    foot_contacts_topic: str = param("", "input with ground_contacts estimated: sensor_msgs/JointState of "
                                     "foot contact flags (position 1 = contact; names <Foot>_Heel/_Toe, as "
                                     "exo import-mvnx writes MVN's footContacts); empty: detect from the feet")
    torques_topic: str = param("joint_torques", "output: exo_msgs/JointTorques")
    torque_states_topic: str = param("joint_torques/joint_states", "output: sensor_msgs/JointState (effort)")
    wrenches_topic: str = param("estimator/wrenches", "output: exo_msgs/LinkWrenches (estimated external wrenches)")
    effort_topic: str = param("effort", "output: exo_msgs/EffortSummary")
    diagnostic_period_s: float = param(1.0, "period of /diagnostics (0: none)", unit="s", low=0.0, high=3600.0)
    queue_depth: int = param(100, "reliable QoS history of the subscriptions and publishers", low=1, high=100000)

    def check(self) -> None:
        payloads_from_flat(self.payload_links, self.payload_masses, self.payload_points)  # lengths

    @property
    def exo_message_type(self) -> str:
        """"PaexoForces" or "LinkWrenches": `exo_type`, or for "auto" the type `exo_topic`'s
        publisher uses (paexo_injection: `paexo/forces`; exo_injection: `exo/wrenches`)."""
        if self.exo_type != "auto":
            return self.exo_type
        return "PaexoForces" if self.exo_topic.strip("/").endswith("paexo/forces") else "LinkWrenches"

    @property
    def paexo_topic(self) -> str:
        """The former name of `exo_topic` (read by the bag re-estimation)."""
        return self.exo_topic

    def estimator_params(self, base: EstimatorParams) -> EstimatorParams:
        """`base` with this node's payloads."""
        return base.replace(payloads=payloads_from_flat(self.payload_links, self.payload_masses, self.payload_points))


@dataclass
class ReadyFrame:
    """A human state whose sensor groups are decided: the chosen messages and the missing groups."""

    t: float
    state: object
    chosen: dict
    missing: list


class TorqueEstimatorCore:
    """Synchronize, estimate, count. `now` arguments are wall-clock seconds (time.monotonic)."""

    def __init__(self, params: TorqueEstimatorParams, est_params: EstimatorParams | None = None, model=None):
        from exo_estimation.model.human_model import HumanModel

        self.params = params
        self.model = model if model is not None else HumanModel.from_urdf(params.urdf_path, params.models_dir or None)
        self.est_params = params.estimator_params(est_params or EstimatorParams())
        self.est = Estimator(self.model, self.est_params, mode=params.mode, session=params.session)
        self.mode, self.session, self.want_var = params.mode, params.session, params.compute_variance
        self.tol, self.stale, self.startup = params.sync_tolerance_s, params.stale_timeout_s, params.startup_timeout_s
        self.groups = {"imu": StampBuffer()}
        if self.est_params.ground_contacts == "measured":  # suit only: the feet are estimated
            self.groups["shoes"] = StampBuffer()
        elif params.foot_contacts_topic:
            self.groups["contacts"] = StampBuffer()
        if self.session == "WE":
            self.groups["exo"] = StampBuffer()
        self.pending: deque = deque()  # (t, state message, arrival)
        self.max_pending = params.max_pending
        self.frames = self.dropped = self.degraded = self.overflow = 0
        self.missing_counts: dict[str, int] = {}
        self.solve_times = RingBuffer(2000)  # s (exo_runtime.ring_buffer: no conversion per summary)
        self.last_error = ""

    # ---------------------------------------------------------------- input
    def add_state(self, msg, now: float = 0.0, t: float | None = None) -> None:
        """A human state (`t`: its stamp in s, when `msg` is not a message with a header)."""
        if len(self.pending) >= self.max_pending:
            self.pending.popleft()
            self.overflow += 1
            self.dropped += 1
        self.pending.append((convert.stamp_from_msg(msg.header.stamp) if t is None else t, msg, now))

    def add_group(self, name: str, msg, t: float | None = None) -> None:
        """A sensor group's message (`t`: its stamp in s, when `msg` is not a message with a header)."""
        buf = self.groups.get(name)
        if buf is not None:
            buf.push(convert.stamp_from_msg(msg.header.stamp) if t is None else t, msg)

    # ---------------------------------------------------------------- synchronization
    def ready(self, now: float = 0.0, *, complete: bool = False, end: bool = False) -> list[ReadyFrame]:
        """The pending states whose groups are decided, in stamp order (`complete`: wait until the
        nearest message is known; `end`: no more messages will come)."""
        out = []
        while self.pending:
            t, state, arrived = self.pending[0]
            waited = now - arrived
            chosen, missing = {}, []
            for name, buf in self.groups.items():
                timeout = self.stale if buf.received else self.startup
                i = group_choice(buf, t, self.tol, complete=complete, give_up=end or (not complete and waited >= timeout))
                if i is WAIT:
                    return out
                if i is None:
                    missing.append(name)
                else:
                    chosen[name] = buf.items[i]
            self.pending.popleft()
            out.append(ReadyFrame(t, state, chosen, missing))
            for buf in self.groups.values():
                buf.drop_before(t - 2 * self.tol - self.stale)
        return out

    # ---------------------------------------------------------------- estimation
    def frame(self, r: ReadyFrame):
        """The EstimatorFrame of a ready frame (MeasurementError naming a bad field)."""
        exo = convert.exo_link_wrenches(r.chosen["exo"]) if "exo" in r.chosen else None
        frame = convert.estimator_frame_from_msgs(r.state, r.chosen.get("imu"), r.chosen.get("shoes"), exo)
        if "contacts" in r.chosen:
            frame.foot_contacts = convert.feet_in_contact(r.chosen["contacts"])
        return frame

    def estimate(self, r: ReadyFrame) -> TorqueEstimate | None:
        """The estimate of a ready frame, or None (dropped: `last_error`, `last_field` say why)."""
        try:
            frame = self.frame(r)
            t0 = time.perf_counter()
            est = self.est.estimate(frame, want_var=self.want_var)
            self.solve_times.append(time.perf_counter() - t0)
        except ExoEstimationError as exc:
            self.dropped += 1
            self.last_field = exc.field if isinstance(exc, MeasurementError) else type(exc).__name__
            self.last_error = f"frame t={r.t:.6f}: {exc}"
            return None
        self.count(r.missing, est.degraded)
        return est

    def count(self, missing, degraded=()) -> list[str]:
        """Count one estimated frame (`degraded`: the groups the estimator itself left out); the
        groups it misses (sorted)."""
        self.frames += 1
        flags = sorted(set(missing) | set(degraded))
        if flags:
            self.degraded += 1
            for g in flags:
                self.missing_counts[g] = self.missing_counts.get(g, 0) + 1
        return flags

    def outputs(self, est: TorqueEstimate, state, wanted=(True, True, True, True)):
        """(JointTorques, JointState, LinkWrenches, EffortSummary) of an estimate (rclpy messages),
        built one at a time as they are taken (`convert.iter_estimate_msgs`: torques first); None
        for those not `wanted`."""
        return convert.iter_estimate_msgs(self.model, est, state, wanted=wanted)

    def timing_ms(self) -> tuple[float, float]:
        st = self.solve_times.view()
        return (float(np.median(st)) * 1e3, float(st.max()) * 1e3) if len(st) else (0.0, 0.0)

    # ---------------------------------------------------------------- start-up
    def warm_up(self) -> float:
        """Run the estimator on the model's standing posture (kernels compiled, caches filled)
        so the first real frame is as fast as the hundredth; returns the seconds it took."""
        from exo_estimation.estimation.frame import EstimatorFrame

        t0 = time.perf_counter()
        m = self.model
        links = tuple(i.link for i in m.imus)
        acc = np.tile([0.0, 0.0, 9.81], (len(links), 1))
        feet = ("LeftFoot", "RightFoot")
        weight = (m.total_mass + sum(p.mass for p in self.est_params.payloads)) * 9.81 / 2
        W = np.array([[0, 0, weight, 0, 0, 0]] * 2, dtype=float)
        kw = dict(imu_links=links, imu_acc=acc, contact_links=feet, contact_wrenches=W, contact_wrench_frame="link")
        if self.session == "WE":
            kw.update(exo_links=("Pelvis",), exo_wrenches=np.zeros((1, 6)), exo_force_frame="link")
        frame = EstimatorFrame(base_pos=np.array([0.0, 0.0, 1.0]), base_quat_xyzw=np.array([0.0, 0.0, 0.0, 1.0]),
                               base_twist=np.zeros(6), base_acc=np.zeros(6), s=np.zeros(m.n_joints),
                               ds=np.zeros(m.n_joints), dds=np.zeros(m.n_joints), joint_names=m.joint_names,
                               t=0.0, **kw)
        for _ in range(3):
            try:
                self.est.estimate(frame, want_var=self.want_var)
            except ExoEstimationError:
                break  # a model the standing frame does not fit: nothing to warm
        return time.perf_counter() - t0
