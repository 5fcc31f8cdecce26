"""`exo import-mvnx RECORDING.mvnx --out BAG`: a real Xsens recording as a bag of the graph's topics.

    exo import-mvnx RECORDING.mvnx --out BAG [--model URDF | --mass KG]
                    [--calibration auto|identity|npose|tpose|none] [--params FILE] [--quiet]

Reads the MVNX file incrementally (`exo_estimation.ingest.mvnx`) and writes a rosbag2 MCAP bag
(`exo_bag.writer.BagWriter`) with the topics the live graph records, stamped from the
recording's own time (the `ms` wall clock of its first frame, Unix epoch, plus each frame's
`time`; a file without `ms` starts at 0 s):

| topic | type | content |
|---|---|---|
| `/xsens/imu_frame` | exo_msgs/ImuFrame | the trackers as `xsens_ingest` publishes them (proper acceleration, gyro, sensor frame) |
| `/xsens/segments` | exo_msgs/SegmentKinematics | the 23 segment poses and twists |
| `/human_state`, `/joint_states` | exo_msgs/HumanState, sensor_msgs/JointState | the `human_state` node's own logic (`HumanStateAssembler`: IK, rates, accelerations) on the subject model and the calibration below; frames the IK flags are left out and counted |
| `/human_state/calibration` | std_msgs/String | the calibration used (JSON: source, the 69 rpy values of `segment_calibration_rpy`), once, at the first stamp |
| `/xsens/foot_contacts` | sensor_msgs/JointState | MVN's foot contacts, when the file has them: `name` = the file's contact definitions (`LeftFoot_Heel`, `LeftFoot_Toe`, `RightFoot_Heel`, `RightFoot_Toe`), `position` = 1.0 in contact / 0.0 not, same stamp as the segments |

Model (`BAG/model.urdf`, the file `human_state` used): `--model URDF` (a path, `package://` URI
or subject name, copied as it is), else the subject's own 48-DoF model from the file's segment
points (`exo_estimation.model.mvn_subject`) with Winter's masses for `--mass` kg (default: the
72.7 kg mean subject of seed 003, said on stdout); its IMU `<sensor>` rotations are then the
suit's tracker orientations measured in the recording (`calibration.sensor_rotations`).
Calibration (`--calibration`): the segment-to-link rotations from the recording's calibration
frame of that name (`auto`: identity, else npose, else tpose, else none;
`exo_estimation.kinematics.calibration`).

Session metadata (`custom_data`): `source_mvnx`, `mvnx_version`, `mvnx_configuration`,
`frame_rate_hz`, `subject_mass_kg`, `model`, `calibration` (JSON), `foot_contacts` (the topic
and labels, or "none"), and at the end `ik_frames`, `ik_flagged`, `ik_residual_deg` (JSON
{segment: [mean, max]}), `flexion_vs_jointangle_deg` (JSON {joint: [RMS, max]}).

Printed: progress (frames, %) on stderr; at the end the per-segment IK residual summary, the
flagged frames with their reasons, and, when the file has `jointAngle`, the flexion of knees,
hips and elbows of the fitted model against Xsens' own (`kinematics.mvn_joint_angles`). Ctrl-C /
SIGTERM, or an error in the middle of the file, closes the bag readable and renames it
`BAG.partial` (exit code 130 / 2). Errors (bad file, bad model, existing BAG): one line,
exit code 2.
"""
from __future__ import annotations

import argparse
import json
import os
import signal
import sys
import threading
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .errors import BagError

TOPICS = {"imu": "/xsens/imu_frame", "segments": "/xsens/segments", "state": "/human_state",
          "joint_states": "/joint_states", "calibration": "/human_state/calibration",
          "foot_contacts": "/xsens/foot_contacts"}
TYPES = {"imu": "exo_msgs/msg/ImuFrame", "segments": "exo_msgs/msg/SegmentKinematics",
         "state": "exo_msgs/msg/HumanState", "joint_states": "sensor_msgs/msg/JointState",
         "calibration": "std_msgs/msg/String", "foot_contacts": "sensor_msgs/msg/JointState"}
FLEXION_JOINTS = ("jRightKnee", "jLeftKnee", "jRightHip", "jLeftHip", "jRightElbow", "jLeftElbow")


@dataclass
class ImportSummary:
    out: str
    frames: int = 0
    imu_frames: int = 0
    imu_errors: int = 0
    states: int = 0
    flagged: int = 0
    errors: int = 0
    flag_reasons: Counter = field(default_factory=Counter)
    residual_deg: dict = field(default_factory=dict)     # {segment: (mean, max)} weighted IK residual
    flexion: dict = field(default_factory=dict)          # FlexionAgreement.summary()
    ik_ms: float = 0.0
    ik_iterations: float = 0.0
    calibration: str = ""
    model: str = ""
    mass_kg: float | None = None
    foot_contacts: int = 0
    wall_s: float = 0.0
    last_error: str = ""


def _stamp_ns(t: float) -> int:
    return int(round(t * 1e9))


def import_mvnx(path: str, out: str, model: str | None = None, mass: float | None = None,
                calibration: str = "auto", params_file: str | None = None, progress=None,
                models_dir: str | None = None) -> ImportSummary:
    """Write BAG `out` from the MVNX `path` (module docstring). Raises BagError (the bag),
    ExoEstimationError (the file, the model, the calibration, a parameter)."""
    from exo_estimation import convert
    from exo_estimation.errors import MeasurementError, ModelError
    from exo_estimation.ingest.imu_from_mvn import imu_frame_from_mvn
    from exo_estimation.ingest.mvn_segments import SEGMENT_NAMES
    from exo_estimation.ingest.mvnx import iter_mvnx
    from exo_estimation.kinematics import calibration as C
    from exo_estimation.kinematics.mvn_joint_angles import FlexionAgreement, MvnJointAngles
    from exo_estimation.kinematics.state_assembler import HumanStateAssembler, HumanStateParams
    from exo_estimation.model import mvn_subject
    from exo_estimation.model.human_model import HumanModel
    from exo_estimation.model.resolve import resolve_urdf
    from exo_runtime.parameters import ParameterError, from_ros_yaml
    import pinocchio as pin

    from .typestore import bag_kit, serialize
    from .writer import BagWriter

    t_wall = time.monotonic()
    summary = ImportSummary(out=str(out))
    if model is not None and mass is not None:
        raise ModelError("give --model URDF or --mass KG, not both (a URDF carries its own masses)")
    info, frames = iter_mvnx(str(path))
    geom = None
    if model is not None:
        urdf_path = resolve_urdf(model, models_dir)
        urdf_text = Path(urdf_path).read_text(encoding="utf-8")
        summary.model = f"{model} ({urdf_path})"
    else:
        summary.mass_kg = float(mass) if mass is not None else mvn_subject.DEFAULT_MASS_KG
        geom = mvn_subject.geometry_from_mvnx(info)
        urdf_text = mvn_subject.subject_urdf(geom, summary.mass_kg, name=_subject_name(info, path))
        summary.model = f"subject model from the recording's segment points, {summary.mass_kg:g} kg"
    hm = HumanModel.from_urdf_string(urdf_text)
    source = C.default_calibration_source(info) if calibration == "auto" else calibration
    cal = C.calibration_from_mvnx(hm, info, source)
    summary.calibration = cal.source
    out_path = Path(out)
    partial = out_path.with_name(out_path.name + ".partial")
    if out_path.exists() or partial.exists():
        raise BagError(f"bag {out_path if out_path.exists() else partial} exists already, not overwriting", out_path)
    try:
        params = from_ros_yaml(params_file, "human_state", HumanStateParams)
    except ParameterError as exc:
        raise BagError(f"--params: {exc}", params_file) from None
    has_contacts = bool(info.foot_contact_labels)
    custom = {"source_mvnx": str(Path(path).resolve()), "mvnx_version": info.version,
              "mvnx_configuration": info.configuration, "frame_rate_hz": f"{info.frame_rate:g}",
              "subject_mass_kg": "" if summary.mass_kg is None else f"{summary.mass_kg:g}", "model": summary.model,
              "calibration": cal.to_json(), "imported_by": "exo import-mvnx",
              "foot_contacts": (f"{TOPICS['foot_contacts']} (sensor_msgs/JointState: {','.join(info.foot_contact_labels)};"
                                " 1 = contact)") if has_contacts else "none"}
    writer = BagWriter(out_path, custom_data=custom)
    try:
        (out_path / "model.urdf").write_text(urdf_text, encoding="utf-8")
        rate = params.rate_hz if params_file and "rate_hz" in _section(params_file) else (info.frame_rate or 240.0)
        params = params.replace(urdf_path=str(out_path / "model.urdf"), segment_calibration_rpy=tuple(cal.rpy()),
                                rate_hz=float(rate))
        asm = HumanStateAssembler.from_params(params, model=hm)
        kit = bag_kit()
        for key, topic in TOPICS.items():
            if key != "foot_contacts" or has_contacts:
                writer.add_topic(topic, TYPES[key])
        names, base = asm.model.joint_names, asm.model.base_link
        fids = [asm.model.link_frame_id(s) for s in SEGMENT_NAMES]
        data = asm.model.create_data()
        R_inv = np.array([np.asarray(cal.segment_R_link[s]).T for s in SEGMENT_NAMES])
        flex = FlexionAgreement(MvnJointAngles.from_mvnx(info), FLEXION_JOINTS) if info.joints else None
        t0 = info.start_epoch_ms / 1000.0
        kept_for_sensors = []
        String = kit.T("std_msgs/msg/String")
        first = True
        last_print = time.monotonic()

        def write_states(states, joint_angles: dict) -> None:
            for seg, st in states:
                ns = _stamp_ns(seg["t"])
                writer.write(TOPICS["state"], ns, serialize(convert.human_state_to_msg(st, names, base, seg["t"], kit)))
                writer.write(TOPICS["joint_states"], ns, serialize(
                    convert.joint_state_to_msg(names, st.position, st.velocity, seg["t"], kit=kit)))
                summary.states += 1
                ja = joint_angles.pop(seg["sample_counter"], None)
                if flex is not None and ja is not None:
                    pin.framesForwardKinematics(asm.model.model, data, st.q)
                    R = np.array([data.oMf[i].rotation for i in fids])
                    flex.add(R @ R_inv, ja)

        joint_angles: dict = {}
        for f in frames:
            t = t0 + (f.time_code_ms - info.start_time_ms) / 1000.0
            ns = _stamp_ns(t)
            if first:
                writer.write(TOPICS["calibration"], ns, serialize(String(data=cal.to_json())))
                first = False
            summary.frames += 1
            imu = None
            if f.tracker_segment_ids is not None:
                try:
                    imu = imu_frame_from_mvn(f)
                except MeasurementError as exc:
                    summary.imu_errors += 1
                    summary.last_error = str(exc)
            if imu is not None:
                writer.write(TOPICS["imu"], ns, serialize(convert.imu_frame_to_msg(imu, t, kit)))
                summary.imu_frames += 1
            seg_msg = convert.segment_kinematics_to_msg(f, t, kit)
            writer.write(TOPICS["segments"], ns, serialize(seg_msg))
            if has_contacts and f.foot_contacts is not None:
                writer.write(TOPICS["foot_contacts"], ns, serialize(convert.joint_state_to_msg(
                    info.foot_contact_labels, np.asarray(f.foot_contacts, dtype=float), [], t, kit=kit)))
                summary.foot_contacts += 1
            if f.joint_angle_deg is not None:
                joint_angles[f.sample_counter] = f.joint_angle_deg
            if geom is not None and len(kept_for_sensors) < 600:
                kept_for_sensors.append(f)
            states = asm.add_imu(imu) if imu is not None else []
            states += asm.add_segments(convert.segment_kinematics_from_msg(seg_msg))
            write_states(states, joint_angles)
            if progress is not None and time.monotonic() - last_print > 1.0:
                last_print = time.monotonic()
                print(f"exo import-mvnx: {summary.frames} frames ({t - t0:.1f} s of recording), "
                      f"{summary.states} states, {asm.ik_flagged} flagged", file=progress, flush=True)
        write_states(asm.flush(), joint_angles)
        if geom is not None and kept_for_sensors:
            # the same model, with the IMU frames of this suit (tracker orientations in the links)
            sensors = C.sensor_rotations(kept_for_sensors, cal)
            urdf_text = mvn_subject.subject_urdf(geom, summary.mass_kg, name=_subject_name(info, path),
                                                 link_R_sensor={k: v for k, v in sensors.items()})
            (out_path / "model.urdf").write_text(urdf_text, encoding="utf-8")
        summary.flagged, summary.errors, summary.last_error = asm.ik_flagged, asm.errors, asm.last_error or summary.last_error
        summary.flag_reasons = asm.flag_reasons
        summary.residual_deg = asm.residual_summary(window=False)
        summary.flexion = flex.summary() if flex is not None else {}
        t_ik = np.asarray(asm.ik_time)
        summary.ik_ms = float(t_ik.mean() * 1e3) if len(t_ik) else 0.0
        summary.ik_iterations = asm.iterations_mean
        writer.custom_data.update({
            "ik_frames": str(summary.states), "ik_flagged": str(summary.flagged),
            "ik_residual_deg": json.dumps({k: [round(m, 3), round(x, 3)] for k, (m, x) in summary.residual_deg.items()}),
            "flexion_vs_jointangle_deg": json.dumps({k: [round(v[0], 3), round(v[1], 3)] for k, v in summary.flexion.items()}),
        })
    except BaseException:
        writer.close()  # readable, under the name that says it is not complete
        out_path.rename(partial)
        raise
    writer.close()
    summary.wall_s = time.monotonic() - t_wall
    return summary


def _section(params_file: str) -> dict:
    from exo_runtime.parameters import read_ros_yaml

    return read_ros_yaml(params_file, "human_state")


def _subject_name(info, path) -> str:
    stem = "".join(c if c.isalnum() or c in "_-" else "_" for c in Path(path).stem)
    return f"mvn_{stem or 'subject'}"


def format_summary(s: ImportSummary) -> str:
    """The report printed at the end (residuals, flags, flexion agreement)."""
    lines = [f"exo import-mvnx: {s.frames} frames ({s.imu_frames} IMU frames, {s.imu_errors} without), "
             f"{s.states} human states, {s.flagged} flagged by the IK, {s.errors} errors, "
             f"{s.foot_contacts} foot-contact samples, {s.wall_s:.1f} s -> {s.out}",
             f"  model: {s.model}", f"  calibration: {s.calibration}",
             f"  human state (IK, rates, accelerations): {s.ik_ms:.3f} ms/frame; IK iterations {s.ik_iterations:.1f} "
             "(largest articulation, mean)",
             "  IK residual per segment (weighted, deg: mean / max):"]
    items = sorted(s.residual_deg.items(), key=lambda kv: -kv[1][1])
    for k in range(0, len(items), 4):
        lines.append("    " + "   ".join(f"{seg:<14} {m:5.1f} / {x:5.1f}" for seg, (m, x) in items[k:k + 4]))
    for reason, n in s.flag_reasons.most_common(5):
        lines.append(f"  flagged {n} x: {reason}")
    if s.flexion:
        lines.append("  flexion vs the file's jointAngle (deg: RMS, max |diff|, Xsens range, frames):")
        for j, (rms, mx, lo, hi, n) in s.flexion.items():
            lines.append(f"    {j:<12} {rms:6.2f} {mx:7.2f}   {lo:7.1f} .. {hi:6.1f}  {n}")
    else:
        lines.append("  (no jointAngle in the file: no flexion comparison)")
    if s.last_error:
        lines.append(f"  last error: {s.last_error}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="exo import-mvnx", description=__doc__.split("\n")[0])
    ap.add_argument("recording", help="MVNX file (MVN Studio 4.x v3 or MVN 2018+ v4 export)")
    ap.add_argument("--out", required=True, help="output bag directory (must not exist)")
    group = ap.add_mutually_exclusive_group()
    group.add_argument("--model", default=None, help="human model URDF (path, package:// URI or subject name) "
                                                     "instead of the subject model from the recording")
    group.add_argument("--mass", type=float, default=None, help="subject mass (kg) for the subject model "
                                                               f"(default 72.7)")
    ap.add_argument("--calibration", choices=("auto", "identity", "npose", "tpose", "none"), default="auto",
                    help="calibration frame of the recording (auto: identity, npose, tpose, none)")
    ap.add_argument("--params", default=None, help="ROS 2 parameter YAML with a human_state: section")
    ap.add_argument("--models-dir", default=None, help="folder of third-party models (as the nodes' models_dir)")
    ap.add_argument("--quiet", action="store_true", help="no progress lines")
    args = ap.parse_args(argv)
    from exo_estimation.errors import ExoEstimationError

    def _term(signum, frame):
        raise KeyboardInterrupt

    prev = signal.signal(signal.SIGTERM, _term) if threading.current_thread() is threading.main_thread() else None
    try:
        if args.model is None:
            print(f"exo import-mvnx: subject model from the recording's segment points, "
                  f"{args.mass if args.mass is not None else 72.7:g} kg"
                  f"{'' if args.mass is not None else ' (the default: give --mass KG)'}", flush=True)
        s = import_mvnx(args.recording, args.out, model=args.model, mass=args.mass, calibration=args.calibration,
                        params_file=args.params, progress=None if args.quiet else sys.stderr,
                        models_dir=args.models_dir)
    except (BagError, ExoEstimationError, OSError) as exc:
        print(f"exo import-mvnx: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"exo import-mvnx: interrupted, the bag so far is {args.out}.partial", file=sys.stderr)
        return 130
    finally:
        if prev is not None:
            signal.signal(signal.SIGTERM, prev)
    print(format_summary(s))
    return 0


if __name__ == "__main__":
    sys.exit(main())
