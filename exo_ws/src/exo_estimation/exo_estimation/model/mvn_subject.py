"""The subject's own 48-DoF model from MVN's segment points (MVNX `<segments>`, stream type 13).

MVN scales its 23-segment body model to the subject and exports, per segment, points in the
segment frame relative to the segment origin (m): joint centres (`j...`, e.g. `jRightElbow` in
`RightUpperArm`) and anatomical landmarks (`p...`, e.g. `pTopOfHead`). In MVN's reference pose
(every segment orientation identity: standing straight, arms along -y / +y, palms down, feet
along +x; docs/formats/mvnx.md) the segment frames are the world axes, which is exactly the zero
configuration of the IIT-structured model (docs/models/human-model.md). So the joint origins of
the model (each in its parent link frame, at zero configuration) are the MVN joint points of
the parent segment, unchanged:

    origin(jL5S1) = Pelvis/jL5S1,  origin(jRightElbow) = RightUpperArm/jRightElbow, ...

as IIT built its human-gazebo models from MVN subjects. Segment lengths are the norms of these
offsets; the height is sole to head top in the reference pose,
`H = z(pTopOfHead) - z(sole)` summed along the spine and the leg; the sole is the lowest foot
landmark (heel). Masses, CoMs, inertias, shapes and the IMU placements come from the
anthropometric generator (`anthropometric.body_spec`: Winter's mass fractions of `mass_kg`,
shapes from the lengths); the sole frame and the shoe F/T sensor frames are moved to the sole
height of the points. Optionally (`link_R_sensor`) the IMU rotations are those measured on the
suit (`kinematics.calibration.sensor_rotations`).

Joint limits: IIT's (the generator's), except the elbow's first rotation `j<Side>Elbow_roty`,
which gets the whole circle (-pi, pi). Decision (docs/models/human-model.md): that axis is the
upper arm's long axis (the y-z elbow rotates the flexion plane about the humerus before the
flexion), so its range only splits the humeral rotation between the shoulder and the elbow;
MVN's segments split it differently (the upper arm's twist comes from its own tracker) and real
recordings need up to 100 deg there (IIT's range is -90..85 deg), which put the elbow on that
limit and its flexion 28 deg RMS off Xsens' in an MVN 2019 export.

Checks (ModelError naming the segment and point): every joint point needed is present (the
clavicle joint is `j<Side>C7Shoulder` in MVN Studio 4 exports and `j<Side>T4Shoulder` in MVN
2019); each limb and spine offset points along the model's zero-configuration axis within
`LAYOUT_TOLERANCE_DEG` (the points must be in MVN's reference-pose frames); the height and mass
are within the generator's ranges.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Mapping

import numpy as np

from exo_estimation.errors import ModelError
from exo_estimation.model import anthropometric as A

#: the mean subject of seed 003 §III (12 subjects, 72.7 kg): the mass used when none is given
DEFAULT_MASS_KG = 72.7
#: largest angle between a joint offset and the model's zero-configuration axis
LAYOUT_TOLERANCE_DEG = 30.0

_SIDES = (("Right", -1.0), ("Left", 1.0))
#: joint limits of the MVN subject models that differ from the generator's (module docstring)
ELBOW_PLANE_LIMITS = {f"j{side}Elbow_roty": (-math.pi, math.pi) for side in ("Right", "Left")}


def _joint_table() -> dict[str, tuple[str, tuple[str, ...], tuple[float, float, float] | None]]:
    """{model joint: (parent segment, MVN point labels (first found is used), expected axis)}."""
    t: dict = {
        "jL5S1": ("Pelvis", ("jL5S1",), (0, 0, 1)), "jL4L3": ("L5", ("jL4L3",), (0, 0, 1)),
        "jL1T12": ("L3", ("jL1T12",), (0, 0, 1)), "jT9T8": ("T12", ("jT9T8",), (0, 0, 1)),
        "jT1C7": ("T8", ("jT1C7",), (0, 0, 1)), "jC1Head": ("Neck", ("jC1Head",), (0, 0, 1)),
    }
    for side, sgn in _SIDES:
        t[f"j{side}C7Shoulder"] = ("T8", (f"j{side}C7Shoulder", f"j{side}T4Shoulder"), None)
        t[f"j{side}Shoulder"] = (f"{side}Shoulder", (f"j{side}Shoulder",), (0, sgn, 0))
        t[f"j{side}Elbow"] = (f"{side}UpperArm", (f"j{side}Elbow",), (0, sgn, 0))
        t[f"j{side}Wrist"] = (f"{side}ForeArm", (f"j{side}Wrist",), (0, sgn, 0))
        t[f"j{side}Hip"] = ("Pelvis", (f"j{side}Hip",), (0, sgn, 0))
        t[f"j{side}Knee"] = (f"{side}UpperLeg", (f"j{side}Knee",), (0, 0, -1))
        t[f"j{side}Ankle"] = (f"{side}LowerLeg", (f"j{side}Ankle",), (0, 0, -1))
        t[f"j{side}BallFoot"] = (f"{side}Foot", (f"j{side}BallFoot",), None)
    return t


JOINT_POINTS = _joint_table()


@dataclass(frozen=True)
class SegmentGeometry:
    """MVN's subject scaling: {segment: {point label: (3,) m in the segment frame}} and where it came from."""

    points: Mapping[str, Mapping[str, np.ndarray]]
    source: str

    def point(self, segment: str, labels: tuple[str, ...]) -> np.ndarray:
        pts = self.points.get(segment, {})
        for lab in labels:
            if lab in pts:
                return np.asarray(pts[lab], dtype=float)
        raise ModelError(f"{self.source}: segment '{segment}' has no point {' or '.join(labels)} "
                         f"(has {', '.join(sorted(pts)) or 'none'})")

    def landmark(self, segment: str, label: str) -> np.ndarray | None:
        v = self.points.get(segment, {}).get(label)
        return None if v is None else np.asarray(v, dtype=float)


def geometry_from_mvnx(info) -> SegmentGeometry:
    """The segment points of an `MvnxInfo` (ingest/mvnx.py)."""
    return SegmentGeometry(dict(info.segment_points), f"{info.path or 'MVNX'} <segments>")


#: child segment of each model articulation (its origin is the articulation's joint centre)
JOINT_CHILD = {"jL5S1": "L5", "jL4L3": "L3", "jL1T12": "T12", "jT9T8": "T8", "jT1C7": "Neck", "jC1Head": "Head"}
for _side, _ in _SIDES:
    JOINT_CHILD.update({f"j{_side}C7Shoulder": f"{_side}Shoulder", f"j{_side}Shoulder": f"{_side}UpperArm",
                        f"j{_side}Elbow": f"{_side}ForeArm", f"j{_side}Wrist": f"{_side}Hand",
                        f"j{_side}Hip": f"{_side}UpperLeg", f"j{_side}Knee": f"{_side}LowerLeg",
                        f"j{_side}Ankle": f"{_side}Foot", f"j{_side}BallFoot": f"{_side}Toe"})


def geometry_from_scale(scale, source: str = "MVN stream type 13 (scaling)") -> SegmentGeometry:
    """The segment points of a stream's scaling message (`mvn_stream.ScaleMessage`): its points
    of the 23 body segments (IDs 1..23, by name), and, for a joint centre the points lack, the
    difference of the child's and the parent's segment origins in the reference pose (where
    every segment frame is the world frame, so a world difference is a segment-frame offset)."""
    from exo_estimation.ingest.mvn_segments import SEGMENT_NAMES

    points: dict[str, dict[str, np.ndarray]] = {}
    for (sid, _pid), (name, _flags, pos) in scale.points.items():
        if 1 <= sid <= len(SEGMENT_NAMES):
            points.setdefault(SEGMENT_NAMES[sid - 1], {})[name] = np.asarray(pos, dtype=float)
    origins = {k: np.asarray(v, dtype=float) for k, v in scale.segment_origins.items()}
    for joint, (segment, labels, _axis) in JOINT_POINTS.items():
        child = JOINT_CHILD[joint]
        if not any(lab in points.get(segment, {}) for lab in labels) and segment in origins and child in origins:
            points.setdefault(segment, {})[labels[0]] = origins[child] - origins[segment]
    return SegmentGeometry(points, source)


def joint_origins(geom: SegmentGeometry) -> dict[str, np.ndarray]:
    """{model joint: origin (3,) m in the parent link frame} from the points, layout checked."""
    out = {}
    for joint, (segment, labels, axis) in JOINT_POINTS.items():
        v = geom.point(segment, labels)
        if axis is not None:
            n = float(np.linalg.norm(v))
            angle = math.degrees(math.acos(np.clip(v @ np.asarray(axis, float) / n, -1, 1))) if n > 0 else 180.0
            if angle > LAYOUT_TOLERANCE_DEG:
                raise ModelError(f"{geom.source}: point {segment}/{labels[0]} = {np.round(v, 4).tolist()} is "
                                 f"{angle:.0f} deg from the reference-pose axis {axis}: the points are not in "
                                 "MVN's reference-pose segment frames")
        out[joint] = v
    return out


def segment_lengths(geom: SegmentGeometry, origins: Mapping[str, np.ndarray]) -> tuple[dict[str, float], float, float]:
    """(generator `segment_lengths` (m), height H (m), sole height below the ankle (m, > 0))."""
    n = lambda j: float(np.mean([np.linalg.norm(origins[j.format(s)]) for s, _ in _SIDES]))  # noqa: E731
    L = {"Pelvis": float(np.linalg.norm(origins["jL5S1"])), "L5": float(np.linalg.norm(origins["jL4L3"])),
         "L3": float(np.linalg.norm(origins["jL1T12"])), "T12": float(np.linalg.norm(origins["jT9T8"])),
         "T8": float(np.linalg.norm(origins["jT1C7"])), "Neck": float(np.linalg.norm(origins["jC1Head"])),
         "Shoulder": n("j{}Shoulder"), "UpperArm": n("j{}Elbow"), "ForeArm": n("j{}Wrist"),
         "UpperLeg": n("j{}Knee"), "LowerLeg": n("j{}Ankle")}
    soles, feet, hands = [], [], []
    for side, _ in _SIDES:
        foot_pts = geom.points.get(f"{side}Foot", {})
        zs = [float(v[2]) for lab, v in foot_pts.items() if not lab.startswith("j")]
        soles.append(-min(zs) if zs else None)
        heel = geom.landmark(f"{side}Foot", f"p{side}HeelFoot")
        toe = geom.landmark(f"{side}Toe", f"p{side}Toe")
        if heel is not None and toe is not None:
            feet.append(float(origins[f"j{side}BallFoot"][0] + toe[0] - heel[0]))
        top = geom.landmark(f"{side}Hand", f"p{side}TopOfHand")
        if top is not None:
            hands.append(float(np.linalg.norm(top)))
    spine = sum(float(origins[j][2]) for j in ("jL5S1", "jL4L3", "jL1T12", "jT9T8", "jT1C7", "jC1Head"))
    head = geom.landmark("Head", "pTopOfHead")
    leg = float(np.mean([origins[f"j{s}Hip"][2] + origins[f"j{s}Knee"][2] + origins[f"j{s}Ankle"][2]
                         for s, _ in _SIDES]))
    sole = float(np.mean([s for s in soles if s is not None])) if any(s is not None for s in soles) else None
    below_hip = -leg + (sole if sole is not None else 0.0)
    if head is not None and sole is not None:
        H = spine + float(head[2]) + below_hip
        L["Head"] = float(head[2])
    else:  # no landmarks: Winter's chin height (0.870 H) is at the head joint, ankle height 0.039 H
        H = (spine - leg) / (0.870 - 0.039)
        sole = 0.039 * H
    if feet:
        L["Foot"] = float(np.mean(feet))
    if hands:
        L["Hand"] = float(np.mean(hands))
    return L, H, sole


def body_spec(geom: SegmentGeometry, mass_kg: float = DEFAULT_MASS_KG) -> A.BodySpec:
    """The generator's body of the subject (module docstring): MVN joint offsets, Winter masses."""
    origins = joint_origins(geom)
    L, H, sole = segment_lengths(geom, origins)
    if not A.HEIGHT_RANGE_M[0] <= H <= A.HEIGHT_RANGE_M[1]:
        raise ModelError(f"{geom.source}: the points give a height of {H:.3f} m, outside {A.HEIGHT_RANGE_M} m")
    spec = A.body_spec(H, mass_kg, L)  # ModelError names a bad mass_kg
    o = dict(spec.joint_origins)
    for joint, v in origins.items():
        o[joint] = tuple(float(x) for x in v)
    for side, _ in _SIDES:
        ball = origins[f"j{side}BallFoot"][0]
        heel = geom.landmark(f"{side}Foot", f"p{side}HeelFoot")
        behind = -float(heel[0]) if heel is not None else A._HEEL_BEHIND_ANKLE * L.get("Foot", 0.152 * H)
        o[f"j{side}FootSole"] = (0.0, 0.0, -sole)
        o[f"j{side}Foot_front_ft"] = (A._SHOE_FRONT_FRACTION * float(ball), 0.0, -sole - A._SHOE_SOLE_M)
        o[f"j{side}Foot_rear_ft"] = (-A._SHOE_REAR_FRACTION * behind, 0.0, -sole - A._SHOE_SOLE_M)
    return dataclasses.replace(spec, joint_origins=o)


def subject_urdf(geom: SegmentGeometry, mass_kg: float = DEFAULT_MASS_KG, name: str = "mvn_subject",
                 link_R_sensor: Mapping[str, np.ndarray] | None = None) -> str:
    """URDF text of the subject's model; `link_R_sensor` {link: (3, 3)} replaces the rotation of
    that link's IMU (positions stay the generator's placements)."""
    spec = body_spec(geom, mass_kg)
    if link_R_sensor:
        import pinocchio as pin

        imus = dict(spec.imus)
        for link, R in link_R_sensor.items():
            if link not in imus:
                raise ModelError(f"link_R_sensor: '{link}' is not an IMU link ({', '.join(imus)})")
            imus[link] = pin.SE3(np.asarray(R, dtype=float), imus[link].translation)
        spec = dataclasses.replace(spec, imus=imus)
    return A.urdf_from_spec(spec, name, limits=ELBOW_PLANE_LIMITS)
