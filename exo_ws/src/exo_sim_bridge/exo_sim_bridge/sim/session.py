"""A simulated overhead session: motion -> MuJoCo truth -> noisy sensors -> recording.

``run_session(config)`` integrates the prescribed motion (``overhead_motion``) at the shoe rate,
computes the MuJoCo truth and the sensor readings (``truth``) at every shoe sample, adds noise
(``noise``) and keeps the suit quantities every ``shoe_rate / rate`` samples (Xsens at 60 Hz,
shoes at 1 kHz in seed 003 §III-A; the defaults run both at 60 Hz, the estimator rate).
``export_case(recording, path)`` writes the estimator case NPZ
(docs/formats/estimator-case.md) with the ground truth (``tau_true``,
``contact_wrenches_true``, ``hand_wrenches_true``, ...). Measured foot wrenches in the case are
the four (noisy) shoe readings recombined per foot in the foot frame (``shoe_layout.combine``),
the ``exo_estimation.ingest.shoes`` convention.
"""
from __future__ import annotations

import os
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from exo_estimation.ingest.mvn_segments import SEGMENT_NAMES
from exo_sim_bridge.errors import SimParameterError
from exo_sim_bridge.sim.exo_loads import links_of, unpack
from exo_sim_bridge.sim.noise import NoiseParams, SensorNoise
from exo_sim_bridge.sim.overhead_motion import BuiltinSequence, OverheadMotion, PostureVariation
from exo_sim_bridge.sim.shoe_layout import combine
from exo_sim_bridge.sim.subject import SimSubject
from exo_sim_bridge.sim.task_geometry import build_task_geometry
from exo_sim_bridge.sim.truth import FEET, HAND_LINKS, AppliedLoads, TruthComputer

GRAVITY = np.array([0.0, 0.0, -9.81])


@dataclass
class SessionConfig:
    """Parameters of a simulated session (SI units). ``duration`` (s) overrides ``n_trials``."""

    urdf: str | None = None
    n_trials: int = 4
    duration: float | None = None
    rate: float = 60.0
    shoe_rate: float = 60.0
    seed: int = 0
    tool_mass: float = 0.66
    tool_length: float = 0.20
    left_hand_force: tuple = (0.0, 0.0, 15.0)  # N, world, frame on the hand (supports the arm)
    posture_variation: float = 0.05
    sway_amplitude: float = 0.01
    sway_frequency: float = 0.2
    reach_duration: float = 0.8
    return_duration: float = 1.2
    dwell: float = 2.0
    start_angle_deg: float = 45.0
    noise: NoiseParams | None = field(default_factory=NoiseParams)
    exo: Callable | None = None  # exo(t, q) -> (forces_world, points[, moments_world]) (e,3); see exo_loads
    # Hz, RK4 steps of the motion. 120 (was 240): measured 2026-12-17 over 1200 samples of the
    # default session, q differs by 9e-8 rad, v by 3e-6 rad/s, a by 8e-5 rad/s^2 from 240 Hz (far
    # below any sensor noise; the truth is computed from the same q, v, a) and a sample costs
    # 3.3 ms instead of 6.4: the live sim_human keeps 60 Hz on 2 cores beside the graph
    substep_rate: float = 120.0

    def validate(self) -> None:
        for name in ("rate", "shoe_rate", "substep_rate"):
            val = getattr(self, name)
            if not np.isfinite(val) or val <= 0:
                raise SimParameterError(name, f"must be > 0 Hz, got {val}")
        ratio = self.shoe_rate / self.rate
        if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
            raise SimParameterError("shoe_rate", f"must be an integer multiple of rate ({self.rate} Hz), "
                                    f"got {self.shoe_rate}")
        if self.duration is not None and (not np.isfinite(self.duration) or self.duration <= 0):
            raise SimParameterError("duration", f"must be > 0 s, got {self.duration}")
        if self.n_trials < 1:
            raise SimParameterError("n_trials", f"must be >= 1, got {self.n_trials}")
        if not np.isfinite(self.tool_mass) or self.tool_mass < 0:
            raise SimParameterError("tool_mass", f"must be >= 0 kg, got {self.tool_mass}")
        f = np.asarray(self.left_hand_force, dtype=float)
        if f.shape != (3,) or not np.all(np.isfinite(f)) or np.linalg.norm(f) > 200:
            raise SimParameterError("left_hand_force", f"must be 3 finite values below 200 N, got {self.left_hand_force}")


@dataclass
class Recording:
    """Arrays of a simulated session; suit-rate arrays have T rows, ``shoe_*`` arrays Ts rows."""

    arrays: dict
    meta: dict

    def __getitem__(self, key: str):
        return self.arrays[key]

    def __contains__(self, key: str) -> bool:
        return key in self.arrays

    @property
    def n_frames(self) -> int:
        return len(self.arrays["t"])


def build_session(config: SessionConfig):
    """(subject, geometry, planner, motion, truth computer) of a config (validated)."""
    config.validate()
    subject = SimSubject.from_urdf(config.urdf, tool_mass=config.tool_mass, tool_length=config.tool_length)
    geometry = build_task_geometry(subject, start_angle_deg=config.start_angle_deg)
    planner = BuiltinSequence(geometry, n_trials=config.n_trials, reach_duration=config.reach_duration,
                              return_duration=config.return_duration, dwell=config.dwell, seed=config.seed)
    substeps = max(1, int(round(config.substep_rate / config.shoe_rate)))
    variation = PostureVariation(amplitude=config.posture_variation, sway_amplitude=config.sway_amplitude,
                                 sway_frequency=config.sway_frequency, seed=config.seed)
    motion = OverheadMotion(subject, geometry, planner, rate=config.shoe_rate, substeps=substeps,
                            variation=variation)
    return subject, geometry, planner, motion, TruthComputer(subject)


def run_session(config: SessionConfig | None = None) -> Recording:
    """Run a whole session offline and return its ``Recording``."""
    config = config or SessionConfig()
    subject, geometry, planner, motion, truth = build_session(config)
    duration = config.duration if config.duration is not None else planner.duration
    decim = int(round(config.shoe_rate / config.rate))
    n_shoe = int(np.floor(duration * config.shoe_rate + 1e-9)) + 1
    noise = SensorNoise(config.noise or NoiseParams.zero(), len(subject.imu_names),
                        len(subject.shoe_sensors), seed=config.seed)
    seg_bodies = [subject.body_id(s) for s in SEGMENT_NAMES]
    lh_force = np.asarray(config.left_hand_force, dtype=float)
    exo_links = links_of(config.exo) if config.exo is not None else None
    rows: dict[str, list] = {}
    shoe_rows: dict[str, list] = {"shoe_t": [], "shoe_wrenches": [], "shoe_wrenches_true": []}

    def push(key, val):
        rows.setdefault(key, []).append(np.array(val, copy=True))

    frame = motion.current()
    for i in range(n_shoe):
        if i > 0:
            frame = motion.step()
        exo_f = exo_p = exo_m = None
        if config.exo is not None:
            exo_f, exo_p, exo_m = unpack(config.exo(frame.t, frame.q))
        loads = AppliedLoads(lh_force, geometry.left_hand_link_point, exo_f, exo_p, exo_m, exo_links)
        tr = truth.compute(frame.q, frame.v, frame.a, loads)
        shoe_rows["shoe_t"].append(frame.t)
        shoe_rows["shoe_wrenches_true"].append(tr.shoe_wrenches)
        shoe_rows["shoe_wrenches"].append(noise.shoes(tr.shoe_wrenches))
        if i % decim:
            continue
        q, v, a = frame.q, frame.v, frame.a
        push("t", frame.t)
        push("base_pos", q[:3])
        push("base_quat_xyzw", q[3:7])
        push("base_twist", v[:6])
        push("base_acc", a[:6])
        push("s", q[7:])
        push("ds", v[6:])
        push("dds", a[6:])
        pos, quat, lv, av, la, aa = truth.segment_kinematics(seg_bodies)
        for key, val in (("segment_pos", pos), ("segment_quat_xyzw", quat), ("segment_lin_vel", lv),
                         ("segment_ang_vel", av), ("segment_lin_acc", la), ("segment_ang_acc", aa)):
            push(key, val)
        acc_n, gyro_n, quat_n = noise.imu(tr.imu_acc, tr.imu_gyro, tr.imu_quat_xyzw)
        for key, val in (("imu_acc", acc_n), ("imu_gyro", gyro_n), ("imu_quat_xyzw", quat_n),
                         ("imu_acc_true", tr.imu_acc), ("imu_gyro_true", tr.imu_gyro),
                         ("imu_quat_xyzw_true", tr.imu_quat_xyzw), ("tau_true", tr.tau),
                         ("foot_wrenches_true", tr.foot_wrenches), ("hand_wrenches_true", tr.hand_wrenches),
                         ("exo_forces_true", tr.exo_forces_link), ("exo_moments_true", tr.exo_moments_link),
                         ("base_residual", tr.base_residual),
                         ("shoe_wrenches_at_suit", shoe_rows["shoe_wrenches"][-1]),
                         ("tip_ref", frame.tip_ref), ("trial", frame.trial), ("phase", frame.phase)):
            push(key, val)
    arrays = {k: np.asarray(v) for k, v in rows.items()}
    arrays.update({k: np.asarray(v) for k, v in shoe_rows.items()})
    arrays["foot_wrenches_measured"] = np.array([combine(subject.shoe_sensors, w, FEET)
                                                 for w in arrays["shoe_wrenches_at_suit"]])
    arrays.update(
        joint_names=np.array(subject.joint_names), segment_names=np.array(SEGMENT_NAMES),
        imu_names=np.array(subject.imu_names), imu_links=np.array(subject.imu_links),
        imu_link_H_sensor=np.array([i.link_H_sensor.homogeneous for i in subject.human.imus]),
        shoe_names=np.array([s.name for s in subject.shoe_sensors]),
        shoe_feet=np.array([s.foot for s in subject.shoe_sensors]),
        shoe_foot_H_sensor=np.array([s.foot_H_sensor for s in subject.shoe_sensors]),
        target=geometry.target, start_points=geometry.start_points,
        left_hand_point_world=geometry.left_hand_point,
        hand_points=np.array([geometry.left_hand_link_point, subject.tool.com]),
        exo_points=(np.asarray(config.exo(0.0, motion.geometry.q_standing)[1]) if config.exo else np.zeros((3, 3))),
        exo_links=np.array(links_of(config.exo)),
    )
    cfg = asdict(config)
    cfg.pop("exo")
    meta = dict(config=cfg, urdf=str(Path(subject.human.urdf_path).resolve()) if subject.human.urdf_path else "",
                with_exo=config.exo is not None, tool_com=subject.tool.com.tolist(),
                tool_mass=subject.tool.mass, subject_height=geometry.height,
                screen_height=geometry.screen_height)
    return Recording(arrays, meta)


def export_case(recording: Recording, path: str | os.PathLike, *, measured: bool = True) -> Path:
    """Write the estimator case NPZ (estimator-case-format.md) of ``recording``.

    ``measured=True`` puts the noisy readings (IMU, recombined shoe wrenches) in the measurement
    keys; ``False`` puts the noise-free truth there (the exact-data check). The ground truth goes
    to ``tau_true``, ``contact_wrenches_true``, ``hand_wrenches_true``, ``exo_forces_true``. With an
    exo, ``exo_moments`` (T, e, 3; N m, link frame) carries the link moments (PAEXO's belt couple),
    so the estimator gets the exo wrenches ``[f; p x f + m]`` (``case_io``).
    """
    r, meta = recording.arrays, recording.meta
    path = Path(path)
    if path.suffix != ".npz":
        raise SimParameterError("path", f"the case file must end in .npz, got '{path}'")
    sfx = "" if measured else "_true"
    case = dict(
        urdf=np.array(meta["urdf"]), base_link=np.array("Pelvis"), gravity=GRAVITY.copy(),
        t=r["t"], joint_names=r["joint_names"], base_pos=r["base_pos"],
        base_quat_xyzw=r["base_quat_xyzw"], base_twist=r["base_twist"], base_acc=r["base_acc"],
        s=r["s"], ds=r["ds"], dds=r["dds"], imu_links=r["imu_links"], imu_names=r["imu_names"],
        imu_link_H_sensor=r["imu_link_H_sensor"], imu_acc=r["imu_acc" + sfx], imu_gyro=r["imu_gyro" + sfx],
        imu_quat_xyzw=r["imu_quat_xyzw" + sfx],
        contact_links=np.array(FEET),
        contact_wrenches=r["foot_wrenches_measured"] if measured else r["foot_wrenches_true"],
        contact_wrench_frame=np.array("link"), contact_wrenches_true=r["foot_wrenches_true"],
        payload_links=np.array(["RightHand"]) if meta["tool_mass"] > 0 else np.array([], dtype=str),
        payload_masses=np.array([meta["tool_mass"]]) if meta["tool_mass"] > 0 else np.zeros(0),
        payload_points=np.array([meta["tool_com"]]) if meta["tool_mass"] > 0 else np.zeros((0, 3)),
        tau_true=r["tau_true"], hand_wrench_links=np.array(HAND_LINKS),
        hand_wrenches_true=r["hand_wrenches_true"], hand_points=r["hand_points"],
    )
    if meta["with_exo"]:
        case.update(exo_links=r["exo_links"], exo_points=r["exo_points"],
                    exo_forces=r["exo_forces_true"], exo_force_frame=np.array("link"),
                    exo_forces_true=r["exo_forces_true"], exo_moments=r["exo_moments_true"])
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez(path, **case)
    return path


def main(argv: list[str] | None = None) -> int:
    """``exo simulate --out CASE.npz [--duration S | --trials N] [--seed K] [--no-noise] [--paexo |
    --exo-model NAME] [--device-mass KG] [--urdf F] [--rate HZ]``: run a simulated session and write its estimator case file.
    Exit codes: 0 ok, 2 bad parameter (the message names it)."""
    import argparse
    import sys

    from exo_sim_bridge.errors import SimError

    ap = argparse.ArgumentParser(prog="exo simulate", description="simulated overhead session -> estimator case")
    ap.add_argument("--out", required=True)
    ap.add_argument("--duration", type=float, default=None)
    ap.add_argument("--trials", type=int, default=4)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--rate", type=float, default=60.0)
    ap.add_argument("--urdf", default=None)
    ap.add_argument("--no-noise", action="store_true")
    ap.add_argument("--paexo", action="store_true", help="WE with PAEXO (the same as --exo-model paexo)")
    ap.add_argument("--exo-model", default="", help="WE with this exoskeleton model: paexo, pam, sees, cam")
    ap.add_argument("--device-mass", type=float, default=None,
                    help="kg, the device's weight (default: PAEXO 1.8 kg on the belt, seed 003 §II-E; the others "
                         "their model's default)")
    args = ap.parse_args(argv)
    try:
        exo = None
        name = args.exo_model or ("paexo" if args.paexo else "")
        if name:
            from exo_estimation.model import HumanModel
            from exo_sim_bridge.sim.exo_loads import model_source
            from exo_sim_bridge.sim.subject import DEFAULT_URDF
            mass = args.device_mass if args.device_mass is not None else (1.8 if name.lower() == "paexo" else None)
            overrides = {} if mass is None else ({"chassis_mass": mass} if name.lower() == "sees" else {"device_mass": mass})
            exo = model_source(HumanModel.from_urdf(args.urdf or DEFAULT_URDF), name, overrides)
        cfg = SessionConfig(urdf=args.urdf, n_trials=args.trials, duration=args.duration, rate=args.rate,
                            shoe_rate=args.rate, seed=args.seed, exo=exo,
                            noise=None if args.no_noise else NoiseParams())
        rec = run_session(cfg)
        path = export_case(rec, args.out, measured=not args.no_noise)
    except SimError as exc:
        print(f"exo simulate: {exc}", file=sys.stderr)
        return 2
    print(f"exo simulate: {rec.n_frames} frames ({rec['t'][-1]:.2f} s) -> {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
