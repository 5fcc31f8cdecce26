"""One virtual-study session: the overhead protocol on a simulated subject, estimated offline
through the live graph's cores, reduced to per-block efforts of the estimate and the truth.

Per suit sample (``rate``, 60 Hz as seed 003 §III-A), exactly the live graph's data flow
without DDS (docs/graph.md): ``SimStreamer`` (MuJoCo subject wearing the device, default sensor
noise) -> the messages sim_human publishes (``xsens/imu_frame``, ``xsens/segments``,
``shoes/wrenches``, rosbags classes of ``exo_bag.typestore.bag_kit``, read back by
``exo_estimation.convert``) -> the human_state core (``HumanStateAssembler``) -> the exo_injection
core (``ExoInjectionCore``, WE) -> the torque_estimator core (``TorqueEstimatorCore``: the same
synchronization and estimator) -> joint torques. The protocol is the game_targets core
(``OverheadGame``, seed 003 §III: blocks of 24 trials, 2 s holds, breaks) and the subject follows
it as sim_human follows game/target and game/status (start point, then the target at REACH).

Decisions (docs/models/study.md):
- the game reads the subject's true tool tip (what the subject does must not depend on the
  estimate);
- the breaks are in the timeline (stamps, game status) but not simulated frame by frame: the
  30 s are added to the clock when a break starts, the subject's motion resumes where it
  stopped (no frame of a break enters any block, seed 003 Fig. 7 is per block);
- NE and the WE conditions of one subject use the subject's seed: the same trial order, posture
  variation and sensor noise (a paired design: the difference is the device);
- the conditions that differ only in how the estimator models the device (``est.`` overrides)
  share one simulation (the subject wears the same device): one task, several estimator chains.

``run_task(task)`` returns a JSON-able dict: per condition the per-block efforts (whole body,
areas, per-joint mean |tau|, N m) of the estimate and of the MuJoCo truth, the estimate-vs-truth
RMSE per area, frame counters; the task's wall times per stage.
"""
from __future__ import annotations

import hashlib
import json
import os
import tempfile
import time
from dataclasses import asdict, dataclass, field

import numpy as np

#: the study's device settings where they differ from the model defaults (the seed's device)
DEVICE_DEFAULTS = {"paexo": {"device_mass": 1.8}}  # PAEXO 1.8 kg on the belt (seed 003 §II-E)
PHASE_REACH = 2


def _value(text: str):
    import yaml

    return yaml.safe_load(text)


@dataclass(frozen=True)
class Condition:
    """A session condition: ``NE``, or a device worn by the subject (``sim`` overrides) and as the
    estimator models it (``est`` overrides). Spelled ``DEVICE[:key=value,...]``; a key
    ``est.<field>`` changes the estimator's model only, ``sim.<field>`` the worn device only, a
    bare ``<field>`` both (e.g. ``paexo:est.belt_couple=false``)."""

    label: str
    device: str = ""
    sim: tuple = ()
    est: tuple = ()

    @classmethod
    def parse(cls, text: str) -> "Condition":
        text = text.strip()
        if text.upper() == "NE":
            return cls("NE")
        from exo_control.exo_model.registry import exo_model_class

        name, _, rest = text.partition(":")
        device = exo_model_class(name.strip()).name  # UnknownExoModel names the known models
        sim, est = dict(DEVICE_DEFAULTS.get(device, {})), dict(DEVICE_DEFAULTS.get(device, {}))
        for item in filter(None, (s.strip() for s in rest.split(","))):
            key, eq, val = item.partition("=")
            if not eq:
                raise ValueError(f"condition {text!r}: {item!r} is not key=value")
            key, v = key.strip(), _value(val.strip())
            if key.startswith("est."):
                est[key[4:]] = v
            elif key.startswith("sim."):
                sim[key[4:]] = v
            else:
                sim[key], est[key] = v, v
        label = device + (":" + rest.strip() if rest.strip() else "")
        return cls(label, device, tuple(sorted(sim.items())), tuple(sorted(est.items())))

    @property
    def worn(self) -> tuple:
        """What the subject wears (the simulation): (device, sim overrides)."""
        return (self.device, self.sim)


@dataclass(frozen=True)
class Protocol:
    """Seed 003 §III: ``blocks`` of ``trials`` (24 = 2 sizes x 4 start points x 3, at most 24),
    ``break_time`` s between blocks; suit ``rate`` Hz; IK sub-step rate of the prescribed motion."""

    blocks: int = 5
    trials: int = 24
    break_time: float = 30.0
    rate: float = 60.0
    substep_rate: float = 60.0
    noise: bool = True
    trial_timeout: float = 20.0

    def __post_init__(self) -> None:
        if not 1 <= int(self.blocks) <= 50:
            raise ValueError(f"blocks: must be in 1..50, got {self.blocks}")
        if not 1 <= int(self.trials) <= 24:
            raise ValueError(f"trials: must be in 1..24 per block, got {self.trials}")
        if not (np.isfinite(self.break_time) and self.break_time >= 0):
            raise ValueError(f"break_time: must be >= 0 s, got {self.break_time}")
        if not (np.isfinite(self.rate) and 1.0 <= self.rate <= 240.0):
            raise ValueError(f"rate: must be in 1..240 Hz, got {self.rate}")


@dataclass(frozen=True)
class SessionTask:
    """One simulation of one subject (NE or one worn device) and the estimator conditions it
    feeds. ``urdf`` is the subject's model text (so a remote worker needs no shared disk)."""

    subject: object              # subjects.StudySubject
    urdf: str
    conditions: tuple            # Condition, same ``worn``
    protocol: Protocol = field(default_factory=Protocol)

    @property
    def key(self) -> str:
        """Stable name of the task's result (cache file): subject, worn device, a digest of
        everything that determines the result."""
        spec = {"subject": asdict(self.subject), "urdf": hashlib.sha256(self.urdf.encode()).hexdigest(),
                "conditions": [asdict(c) for c in self.conditions], "protocol": asdict(self.protocol),
                "version": 1}
        digest = hashlib.sha256(json.dumps(spec, sort_keys=True, default=str).encode()).hexdigest()[:12]
        worn = self.conditions[0].device or "NE"
        return f"{self.subject.sid}_{worn}_{digest}"


# =============================================================================== the run
class _Chain:
    """One estimator condition: exo_injection core (WE) + torque_estimator core, and its torques."""

    def __init__(self, cond: Condition, human, tool_com, kit):
        from exo_control.exo_model.injection import ExoInjectionCore
        from exo_estimation.estimation.estimator_core import TorqueEstimatorCore, TorqueEstimatorParams
        from exo_estimation.estimation.params import EstimatorParams

        self.cond, self.kit = cond, kit
        we = bool(cond.device)
        self.exo = ExoInjectionCore(cond.device, human, dict(cond.est)) if we else None
        # the overhead profiles' estimator (profiles/params/overhead_common.yaml): the tool at the
        # hand CoM as a known payload, only the left hand (on the screen frame) unknown
        tp = TorqueEstimatorParams(urdf_path="study", session="WE" if we else "NE", exo_topic="exo/wrenches",
                                   payload_points=tuple(float(v) for v in tool_com), compute_variance=False)
        ep = EstimatorParams().replace(unknown_wrench_links=("LeftHand",))
        self.core = TorqueEstimatorCore(tp, ep, human)
        self.core.warm_up()
        self.tau: dict[int, np.ndarray] = {}  # by stamp (us: the message stamps round-trip in ns)
        self.exo_errors = 0

    def feed(self, t: float, hs_msg, imu_msg, shoe_msg) -> None:
        c = self.core
        if self.exo is not None:
            from exo_control.errors import ExoControlError
            try:
                c.add_group("exo", self.exo.wrenches_msg(self.exo.compute(hs_msg), t, self.kit))
            except ExoControlError:
                self.exo_errors += 1
        c.add_group("imu", imu_msg)
        c.add_group("shoes", shoe_msg)
        c.add_state(hs_msg)
        self._drain(c.ready(complete=True))

    def finish(self) -> None:
        self._drain(self.core.ready(complete=True, end=True))

    def _drain(self, ready) -> None:
        for r in ready:
            est = self.core.estimate(r)
            if est is not None:
                self.tau[_us(r.t)] = np.asarray(est.tau, dtype=float)


def _us(t: float) -> int:
    return int(round(t * 1e6))


def _study_game(geometry, protocol: Protocol, seed: int, session: str):
    from exo_control.game.overhead import OverheadGame, OverheadProtocol

    game = OverheadGame(OverheadProtocol(target=tuple(float(v) for v in geometry.target),
                                         subject_height=float(geometry.height), n_blocks=protocol.blocks,
                                         break_time=protocol.break_time, trial_timeout=protocol.trial_timeout,
                                         seed=seed, session=session))
    game.schedule = tuple(block[:protocol.trials] for block in game.schedule)  # --trials N: the first N
    return game


def run_task(task: SessionTask, progress=None) -> dict:
    """Simulate, estimate and reduce one task (see module docstring). ``progress(frames)`` is
    called every 600 frames."""
    from exo_bag.analysis.effort import StatusSeries, TorqueSeries, block_efforts
    from exo_bag.typestore import bag_kit
    from exo_control.game import overhead_geometry as G
    from exo_control.game.overhead import EventKind, Phase
    from exo_estimation import convert
    from exo_estimation.ingest.imu_from_mvn import ImuFrameData
    from exo_estimation.kinematics.state_assembler import HumanStateAssembler, HumanStateParams
    from exo_estimation.model import HumanModel
    from exo_sim_bridge.sim.exo_loads import model_source
    from exo_sim_bridge.sim.noise import NoiseParams
    from exo_sim_bridge.sim.session import SessionConfig
    from exo_sim_bridge.sim.streamer import SimStreamer, mvn_frame
    from exo_sim_bridge.sim.truth import FEET

    t_start = time.perf_counter()
    timing = {"setup": 0.0, "simulation": 0.0, "messages": 0.0, "human_state": 0.0, "estimation": 0.0}
    p, subj = task.protocol, task.subject
    device, sim_overrides = task.conditions[0].worn
    tmp = tempfile.NamedTemporaryFile("w", suffix=".urdf", delete=False, encoding="utf-8")
    try:
        tmp.write(task.urdf)
        tmp.close()
        human = HumanModel.from_urdf(tmp.name)
        exo = model_source(human, device, dict(sim_overrides)) if device else None
        sim = SimStreamer(SessionConfig(urdf=tmp.name, rate=p.rate, shoe_rate=p.rate, seed=subj.seed,
                                        noise=NoiseParams() if p.noise else None, exo=exo,
                                        substep_rate=max(p.rate, p.substep_rate), n_trials=1))
    finally:
        os.unlink(tmp.name)
    s = sim.subject
    kit = bag_kit()
    asm = HumanStateAssembler.from_params(HumanStateParams(urdf_path="study", rate_hz=p.rate, velocity_source="segments",
                                                           acceleration_source="segments"), human)
    chains = [_Chain(c, human, s.tool.com, kit) for c in task.conditions]
    game = _study_game(sim.geometry, p, subj.seed, "WE" if device else "NE")
    pin_model, pin_data = s.human.model, s.human.model.createData()
    tip_offset = np.asarray(s.tool.tip, dtype=float)
    timing["setup"] = time.perf_counter() - t_start

    t0, offset, k = 1000.0, 0.0, 0
    stamps, blocks, phases, truth = [], [], [], []
    max_frames = int(p.rate * p.trial_timeout * p.trials * p.blocks * 1.2) + 1

    def on_events(events):
        nonlocal offset
        for ev in events:
            if ev.kind == EventKind.TRIAL_START:
                tgt = game.target
                sim.on_game_target(tgt.target_id, tgt.position, tgt.start_point)
            elif ev.kind == EventKind.REACH_START:
                sim.on_game_phase(ev.target_id, PHASE_REACH)
            elif ev.kind == EventKind.BREAK_START:
                offset += p.break_time  # the break passes without simulated frames (decision above)

    on_events(game.update(0.0, None))
    while game.phase != Phase.DONE and k < max_frames:
        a = time.perf_counter()
        smp = sim.next_sample()
        b = time.perf_counter()
        t = t0 + smp.frame.t + offset
        feet = smp.foot_wrenches_measured(s.shoe_sensors)
        imu_msg = convert.imu_frame_to_msg(ImuFrameData(k, s.imu_names, s.imu_links, smp.imu_quat_xyzw, smp.imu_gyro,
                                                        smp.imu_acc), t, kit)
        mvn = mvn_frame(smp, s)
        seg_msg = convert.segment_kinematics_to_msg(mvn, t, kit)
        shoe_msg = convert.link_wrenches_to_msg((FEET, feet), "shoes", t, kit=kit)
        c = time.perf_counter()
        states = asm.add_segments(convert.segment_kinematics_from_msg(seg_msg))
        hs = [(seg["t"], convert.human_state_to_msg(st, human.joint_names, human.base_link, seg["t"], kit))
              for seg, st in states]
        d = time.perf_counter()
        for ts, hs_msg in hs:
            for ch in chains:
                ch.feed(ts, hs_msg, imu_msg, shoe_msg)
        e = time.perf_counter()
        tip = G.tool_tip_position(pin_model, pin_data, smp.frame.q, tip_offset)
        on_events(game.update(t - t0, tip))
        st = game.status
        stamps.append(t)
        blocks.append(st.block)
        phases.append(int(st.phase))
        truth.append(np.asarray(smp.truth.tau, dtype=float))
        timing["simulation"] += b - a
        timing["messages"] += c - b
        timing["human_state"] += d - c
        timing["estimation"] += e - d
        k += 1
        if progress and k % 600 == 0:
            progress(k)
    for ch in chains:
        ch.finish()

    ns = np.round(np.asarray(stamps) * 1e9).astype(np.int64)
    session = "WE" if device else "NE"
    status = StatusSeries(ns, [session] * len(ns), np.asarray(blocks), np.asarray(phases))
    names = list(human.joint_names)
    areas = [human.body_area[j] for j in names]
    truth = np.asarray(truth)
    truth_series = TorqueSeries(ns, names, areas, truth, [session] * len(ns))
    out = {"key": task.key, "subject": asdict(subj), "worn": device or "NE", "frames": k,
           "simulated_s": float(k / p.rate), "complete": game.phase == Phase.DONE, "conditions": {}}
    truth_blocks = [asdict(b) for b in block_efforts(truth_series, status)]
    # the legs alone (hips, knees, ankles) per frame: what no upper-body support can remove
    legs = ["left_leg" if a in ("left_leg", "right_leg") else "torso" for a in areas]
    legs_blocks = {b.block: b.area.get("left_leg", 0.0) for b in
                   block_efforts(TorqueSeries(ns, names, legs, truth, [session] * len(ns)), status)}
    index = {_us(t): i for i, t in enumerate(stamps)}
    for ch in chains:
        rows = [index[t] for t in sorted(ch.tau) if t in index]
        est = np.array([ch.tau[_us(stamps[i])] for i in rows]).reshape(len(rows), len(names))
        est_series = TorqueSeries(ns[rows], names, areas, est, [session] * len(rows))
        err = est - truth[rows]
        labels = np.asarray(areas)
        rmse = {"all": float(np.sqrt(np.mean(err ** 2))) if len(rows) else float("nan")}
        rmse.update({a: float(np.sqrt(np.mean(err[:, labels == a] ** 2))) for a in sorted(set(areas)) if len(rows)})
        out["conditions"][ch.cond.label] = {
            "condition": asdict(ch.cond), "estimate": [asdict(b) for b in block_efforts(est_series, status)],
            "truth": truth_blocks, "rmse": rmse, "estimated_frames": len(rows), "dropped": ch.core.dropped,
            "degraded": ch.core.degraded, "exo_errors": ch.exo_errors, "last_error": ch.core.last_error}
    out["truth_legs"] = legs_blocks
    timing["total"] = time.perf_counter() - t_start
    out["timing"] = timing
    out["joint_area"] = dict(zip(names, areas))
    return out
