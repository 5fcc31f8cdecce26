"""A 48-DoF IIT-style human URDF generated from anthropometrics (seed 003 §II-F).

`generate_urdf(height_m, mass_kg)` writes a model with exactly the link names, joint names,
joint axes, joint order, joint limits and massless `_f1/_f2` intermediate links of the IIT
human-gazebo models (optional data, docs/optional-data.md), plus their fixed `*HandCOM` frames
and 17 IMU `<sensor>` tags (iDynTree convention), one fixed sole frame per foot
(`LeftFootSole`/`RightFootSole`: on the sole plane, directly below the ankle joint, axes of the
foot link; massless, so Pinocchio merges it into the foot body as a frame) and the frames of the
four shoe F/T sensors (`LeftFoot_front_ft`, `LeftFoot_rear_ft`, `RightFoot_...`, massless, in
the shoe sole under the forefoot and the heel: `SHOE_SENSOR_FRAMES`).

Zero configuration: T-pose as in the references (x forward, y left, z up; arms along +-y, legs
along -z, feet along +x). Every link frame sits at its proximal joint.

Dimensions (metres) come from Winter's proportions of the height H (`winter_tables.LENGTHS`,
`HEIGHTS`, Winter 2009 Fig. 4.1) unless `segment_lengths` gives them. Masses (kg) are Winter's
mass fractions of the total mass M (Table 4.1; they sum to 1, so the model mass is M); a Winter
segment spread over several IIT links (`winter_tables.LINK_GROUPS`) is shared by shape volume
(homogeneous density). Limb CoMs are at Winter's CoM fractions from the proximal joint (this is
what seed 000 eq. 1.8 uses, b1 = 0.436 L1, a decision: docs/models/human-model.md); other links have their CoM
at the shape centroid. Rotational inertia (kg m^2) about the CoM: the homogeneous solid of the
link's shape (box, cylinder, sphere), axes aligned with the link frame.

Limb radii follow from mass, length and Winter's segment density (r = sqrt(m / (rho pi L)));
trunk depth/widths, neck and shoulder radii and the foot's heel/ball proportions are not in
Winter: they are the design constants `_SHAPE` below, proportional to H.
"""
from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from typing import Mapping

import numpy as np
import pinocchio as pin

from exo_estimation.errors import ModelError
from exo_estimation.model import winter_tables as W

HEIGHT_RANGE_M = (1.0, 2.5)
MASS_RANGE_KG = (20.0, 200.0)

#: Keys of `segment_lengths` (metres): proximal joint to distal joint unless stated.
SEGMENT_LENGTH_KEYS = (
    "Pelvis",    # hip-joint level to jL5S1
    "L5", "L3", "T12",
    "T8",        # jT9T8 to jT1C7 (C7-T1)
    "Neck",      # jT1C7 to jC1Head
    "Head",      # head sphere diameter
    "Shoulder",  # jC7Shoulder to the glenohumeral joint (jShoulder)
    "UpperArm", "ForeArm",
    "Hand",      # wrist to fingertip
    "UpperLeg", "LowerLeg",
    "Foot",      # heel to toe tip
)

#: Partition of the hip-to-C7 trunk height (Winter gives no vertebral levels): the
#: proportions of the IIT reference models (subject 01: 0.098, 0.095, 0.086, 0.086, 0.120 m).
_TRUNK_PARTITION = {"Pelvis": 0.203, "L5": 0.196, "L3": 0.177, "T12": 0.177, "T8": 0.247}

#: Design constants (fractions of H) for dimensions Winter does not give.
_SHAPE = {
    "trunk_depth": 0.11,         # x size of the trunk boxes
    "lumbar_width": 0.16,        # y size of L5, L3, T12
    "chest_width": 0.18,         # y size of T8
    "c7_shoulder_offset": 0.015,  # lateral offset of jC7Shoulder from the midline
    "shoulder_radius": 0.025,
    "neck_radius": 0.025,
    "hand_breadth": 0.05,        # x size of the hand box
    "hip_offset": 0.04775,       # lateral hip joint centre = hip_width / 4 (IIT: 0.0486 H)
}
#: Foot proportions (fractions of the foot length): heel behind the ankle, ball of the foot
#: (jBallFoot) from the heel; toe box height as a fraction of the ankle height.
_HEEL_BEHIND_ANKLE = 0.15
_BALL_FROM_HEEL = 0.75
_TOE_HEIGHT = 0.3
#: Shoe F/T sensors (design constants, no seed gives them): the front sensor under the forefoot at
#: this fraction of the ankle-to-ball distance, the rear one under the heel at this fraction of the
#: heel-behind-ankle distance, both in the shoe sole this far (m) below the foot's sole plane, axes
#: of the foot link. For a 1.68 m subject: front x = +0.107 m, rear x = -0.019 m, z = -0.086 m (the
#: ingestion's default table, exo_estimation.ingest.shoes: +0.11, -0.02, -0.09).
_SHOE_FRONT_FRACTION = 0.7
_SHOE_REAR_FRACTION = 0.5
_SHOE_SOLE_M = 0.02

_EFFORT, _VELOCITY = 30.0, 1.0  # as in the IIT references (N m, rad/s)

# Articulations in the reference order: (name, parent link, child link, axes, limits (rad)).
# Limits copied from the IIT references (identical in the eight subjects).
_R = "Right"
_L = "Left"
_ARTICULATIONS: tuple[tuple[str, str, str, str, tuple[tuple[float, float], ...]], ...] = (
    ("jL5S1", "Pelvis", "L5", "xy", ((-0.610865, 0.610865), (-0.523599, 1.309))),
    ("jL4L3", "L5", "L3", "xy", ((-0.610865, 0.610865), (-0.523599, 1.309))),
    ("jL1T12", "L3", "T12", "xy", ((-0.610865, 0.610865), (-0.523599, 1.309))),
    ("jT9T8", "T12", "T8", "xyz", ((-0.349066, 0.349066), (-0.261799, 0.698132), (-0.610865, 0.610865))),
    ("jT1C7", "T8", "Neck", "xyz", ((-0.610865, 0.610865), (-0.959931, 1.5708), (-1.22173, 1.22173))),
    ("jC1Head", "Neck", "Head", "xy", ((-0.610865, 0.610865), (-0.436332, 0.174533))),
    ("jRightC7Shoulder", "T8", "RightShoulder", "x", ((-0.785398, 0.0872665),)),
    ("jRightShoulder", "RightShoulder", "RightUpperArm", "xyz", ((-2.35619, 1.5708), (-1.5708, 1.5708), (-0.785398, 3.14159))),
    ("jRightElbow", "RightUpperArm", "RightForeArm", "yz", ((-1.5708, 1.48353), (0.0, 2.53073))),
    ("jRightWrist", "RightForeArm", "RightHand", "xz", ((-0.872665, 1.0472), (-0.523599, 0.349066))),
    ("jRightHandCOM", "RightHand", "RightHandCOM", "", ()),
    ("jLeftC7Shoulder", "T8", "LeftShoulder", "x", ((-0.0872665, 0.785398),)),
    ("jLeftShoulder", "LeftShoulder", "LeftUpperArm", "xyz", ((-1.5708, 2.35619), (-1.5708, 1.5708), (-3.14159, 0.785398))),
    ("jLeftElbow", "LeftUpperArm", "LeftForeArm", "yz", ((-1.5708, 1.48353), (-2.53073, 0.0))),
    ("jLeftWrist", "LeftForeArm", "LeftHand", "xz", ((-1.0472, 0.872665), (-0.349066, 0.523599))),
    ("jLeftHandCOM", "LeftHand", "LeftHandCOM", "", ()),
    ("jRightHip", "Pelvis", "RightUpperLeg", "xyz", ((-0.785398, 0.523599), (-2.0944, 0.261799), (-0.785398, 0.785398))),
    ("jRightKnee", "RightUpperLeg", "RightLowerLeg", "yz", ((0.0, 2.35619), (-0.698132, 0.523599))),
    ("jRightAnkle", "RightLowerLeg", "RightFoot", "xyz", ((-0.610865, 0.785398), (-0.523599, 0.872665), (-0.436332, 0.872665))),
    ("jRightBallFoot", "RightFoot", "RightToe", "y", ((-0.174533, 1.5708),)),
    ("jRightFootSole", "RightFoot", "RightFootSole", "", ()),
    ("jRightFoot_front_ft", "RightFoot", "RightFoot_front_ft", "", ()),
    ("jRightFoot_rear_ft", "RightFoot", "RightFoot_rear_ft", "", ()),
    ("jLeftHip", "Pelvis", "LeftUpperLeg", "xyz", ((-0.523599, 0.785398), (-2.0944, 0.261799), (-0.785398, 0.785398))),
    ("jLeftKnee", "LeftUpperLeg", "LeftLowerLeg", "yz", ((0.0, 2.35619), (-0.523599, 0.698132))),
    ("jLeftAnkle", "LeftLowerLeg", "LeftFoot", "xyz", ((-0.785398, 0.610865), (-0.523599, 0.872665), (-0.872665, 0.436332))),
    ("jLeftBallFoot", "LeftFoot", "LeftToe", "y", ((-0.174533, 1.5708),)),
    ("jLeftFootSole", "LeftFoot", "LeftFootSole", "", ()),
    ("jLeftFoot_front_ft", "LeftFoot", "LeftFoot_front_ft", "", ()),
    ("jLeftFoot_rear_ft", "LeftFoot", "LeftFoot_rear_ft", "", ()),
)
_AXIS = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}

#: The 17 Xsens IMU links (seed 003 §III-A), in the reference models' order.
IMU_LINKS = ("Pelvis", "T8", "Head", "RightShoulder", "RightUpperArm", "RightForeArm", "RightHand",
             "LeftShoulder", "LeftUpperArm", "LeftForeArm", "LeftHand", "RightUpperLeg",
             "RightLowerLeg", "RightFoot", "LeftUpperLeg", "LeftLowerLeg", "LeftFoot")
SOLE_FRAMES = {"LeftFoot": "LeftFootSole", "RightFoot": "RightFootSole"}
#: Frames of the shoes' 6-axis F/T sensors (two per foot, seed 003 §III-A): `<foot>_<front|rear>_ft`.
SHOE_SENSOR_FRAMES = {(foot, sensor): f"{foot}_{sensor}_ft" for foot in ("LeftFoot", "RightFoot")
                      for sensor in ("front", "rear")}


# --------------------------------------------------------------------------- inertia of solids
def box_inertia(mass: float, size: tuple[float, float, float]) -> np.ndarray:
    """Principal inertia (kg m^2) of a homogeneous box about its centroid:
    I_xx = m (y^2 + z^2) / 12, ... for edge lengths `size` = (x, y, z) in m, `mass` in kg."""
    x, y, z = size
    return mass / 12.0 * np.array([y * y + z * z, x * x + z * z, x * x + y * y])


def cylinder_inertia(mass: float, radius: float, length: float, axis: str) -> np.ndarray:
    """Principal inertia (kg m^2) of a homogeneous solid cylinder about its centroid:
    m r^2 / 2 about its axis (`axis` in x/y/z), m (3 r^2 + L^2) / 12 about the two others."""
    perp = mass * (3.0 * radius * radius + length * length) / 12.0
    out = np.full(3, perp)
    out["xyz".index(axis)] = 0.5 * mass * radius * radius
    return out


def sphere_inertia(mass: float, radius: float) -> np.ndarray:
    """Principal inertia (kg m^2) of a homogeneous solid sphere: 2/5 m r^2 about any axis."""
    return np.full(3, 0.4 * mass * radius * radius)


# --------------------------------------------------------------------------- the body description
@dataclass(frozen=True)
class Shape:
    """A link's solid: `kind` box (size = x, y, z edges), cylinder (size = radius, length along
    `axis`) or sphere (size = radius); `center`: centroid in the link frame (m)."""

    kind: str
    size: tuple[float, ...]
    center: tuple[float, float, float]
    axis: str = "z"

    @property
    def volume(self) -> float:
        if self.kind == "box":
            return float(np.prod(self.size))
        if self.kind == "cylinder":
            return math.pi * self.size[0] ** 2 * self.size[1]
        return 4.0 / 3.0 * math.pi * self.size[0] ** 3

    def inertia(self, mass: float) -> np.ndarray:
        if self.kind == "box":
            return box_inertia(mass, self.size)  # type: ignore[arg-type]
        if self.kind == "cylinder":
            return cylinder_inertia(mass, self.size[0], self.size[1], self.axis)
        return sphere_inertia(mass, self.size[0])


@dataclass(frozen=True)
class LinkSpec:
    """A massive link: `mass` (kg), `com` (m, link frame), `inertia` (principal, about the CoM,
    link axes, kg m^2) and its `shape`."""

    name: str
    mass: float
    com: tuple[float, float, float]
    inertia: tuple[float, float, float]
    shape: Shape


@dataclass(frozen=True)
class BodySpec:
    """Everything the URDF holds: massive links, joint origins (parent link frame, m),
    IMU poses (link frame) and the segment lengths used (m)."""

    height_m: float
    mass_kg: float
    lengths: dict[str, float]
    links: dict[str, LinkSpec]
    joint_origins: dict[str, tuple[float, float, float]]
    imus: dict[str, pin.SE3] = field(default_factory=dict)


def default_segment_lengths(height_m: float) -> dict[str, float]:
    """Segment lengths (m) from the height H (m) by Winter's proportions (Fig. 4.1): trunk =
    shoulder height - hip height (0.288 H) split by `_TRUNK_PARTITION`, neck = chin - shoulder
    height, head = H - chin height, shoulder = half the shoulder width - C7 offset.

    Decision: Winter's shoulder width 0.259 H is taken as the distance between the two
    glenohumeral joints, so the shoulders are wider than in the IIT models (subject 01: GH at
    0.157 m from the midline, here 0.218 m for 1.68 m); it does not change the seed 000 arm
    torque (only L1, L2, hand length). C7-T1 is placed at Winter's shoulder height 0.818 H, the
    jC7Shoulder joints at the top of T8 (the IIT models put them 0.053 m lower)."""
    h = _check_range("height_m", height_m, HEIGHT_RANGE_M)
    trunk = (W.HEIGHTS["shoulder"] - W.HEIGHTS["hip"]) * h
    out = {k: f * trunk for k, f in _TRUNK_PARTITION.items()}
    out["Neck"] = (W.HEIGHTS["chin"] - W.HEIGHTS["shoulder"]) * h
    out["Head"] = (W.HEIGHTS["top"] - W.HEIGHTS["chin"]) * h
    out["Shoulder"] = (0.5 * W.LENGTHS["shoulder_width"] - _SHAPE["c7_shoulder_offset"]) * h
    out["UpperArm"] = W.LENGTHS["upper_arm"] * h
    out["ForeArm"] = W.LENGTHS["forearm"] * h
    out["Hand"] = W.LENGTHS["hand"] * h
    out["UpperLeg"] = W.LENGTHS["thigh"] * h
    out["LowerLeg"] = W.LENGTHS["leg"] * h
    out["Foot"] = W.LENGTHS["foot_length"] * h
    return out


def _check_range(name: str, value: float, bounds: tuple[float, float]) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ModelError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(v) or not bounds[0] <= v <= bounds[1]:
        raise ModelError(f"{name} = {value!r} outside [{bounds[0]}, {bounds[1]}]")
    return v


def _lengths(height_m: float, segment_lengths: Mapping[str, float] | None) -> dict[str, float]:
    out = default_segment_lengths(height_m)
    for key, value in (segment_lengths or {}).items():
        if key not in out:
            raise ModelError(f"segment_lengths: unknown segment '{key}' (known: {', '.join(SEGMENT_LENGTH_KEYS)})")
        try:
            v = float(value)
        except (TypeError, ValueError):
            raise ModelError(f"segment_lengths['{key}'] must be a number, got {value!r}") from None
        if not math.isfinite(v) or v <= 0.0:
            raise ModelError(f"segment_lengths['{key}'] = {value!r} must be a positive length (m)")
        out[key] = v
    return out


def _shapes(h: float, mass: float, L: dict[str, float]) -> tuple[dict[str, Shape], dict[str, tuple]]:
    """Link shapes (link frames) and CoM positions for the limbs (Winter fractions)."""
    d, s = _SHAPE["trunk_depth"] * h, _SHAPE
    shapes: dict[str, Shape] = {
        "Pelvis": Shape("box", (d, W.LENGTHS["hip_width"] * h, L["Pelvis"]), (0.0, 0.0, L["Pelvis"] / 2)),
        "L5": Shape("box", (d, s["lumbar_width"] * h, L["L5"]), (0.0, 0.0, L["L5"] / 2)),
        "L3": Shape("box", (d, s["lumbar_width"] * h, L["L3"]), (0.0, 0.0, L["L3"] / 2)),
        "T12": Shape("box", (d, s["lumbar_width"] * h, L["T12"]), (0.0, 0.0, L["T12"] / 2)),
        "T8": Shape("box", (d, s["chest_width"] * h, L["T8"]), (0.0, 0.0, L["T8"] / 2)),
        "Neck": Shape("cylinder", (s["neck_radius"] * h, L["Neck"]), (0.0, 0.0, L["Neck"] / 2), "z"),
        "Head": Shape("sphere", (L["Head"] / 2,), (0.0, 0.0, L["Head"] / 2)),
    }
    com: dict[str, tuple] = {}
    fw, ha = W.LENGTHS["foot_width"] * h, W.LENGTHS["ankle_height"] * h
    heel = _HEEL_BEHIND_ANKLE * L["Foot"]
    ball = _BALL_FROM_HEEL * L["Foot"] - heel           # ball of the foot, x from the ankle
    toe = (1.0 - _BALL_FROM_HEEL) * L["Foot"]
    for side, sgn in (("Right", -1.0), ("Left", 1.0)):
        shapes[side + "Shoulder"] = Shape("cylinder", (s["shoulder_radius"] * h, L["Shoulder"]),
                                          (0.0, sgn * L["Shoulder"] / 2, 0.0), "y")
        com[side + "Shoulder"] = (0.0, sgn * W.SHOULDER_COM_PROXIMAL * L["Shoulder"], 0.0)
        for link, key, row, kind in (("UpperArm", "UpperArm", "upper_arm", "cylinder"),
                                     ("ForeArm", "ForeArm", "forearm", "cylinder"),
                                     ("Hand", "Hand", "hand", "box")):
            seg, length = W.SEGMENTS[row], L[key]
            m = seg.mass_fraction * mass
            if kind == "cylinder":
                r = math.sqrt(m / (seg.density * math.pi * length))
                shapes[side + link] = Shape("cylinder", (r, length), (0.0, sgn * length / 2, 0.0), "y")
            else:
                breadth = s["hand_breadth"] * h
                thick = m / (seg.density * length * breadth)
                shapes[side + link] = Shape("box", (breadth, length, thick), (0.0, sgn * length / 2, 0.0))
            com[side + link] = (0.0, sgn * seg.com_proximal * length, 0.0)
        for link, key, row in (("UpperLeg", "UpperLeg", "thigh"), ("LowerLeg", "LowerLeg", "leg")):
            seg, length = W.SEGMENTS[row], L[key]
            r = math.sqrt(seg.mass_fraction * mass / (seg.density * math.pi * length))
            shapes[side + link] = Shape("cylinder", (r, length), (0.0, 0.0, -length / 2), "z")
            com[side + link] = (0.0, 0.0, -seg.com_proximal * length)
        shapes[side + "Foot"] = Shape("box", (heel + ball, fw, ha), ((ball - heel) / 2, 0.0, -ha / 2))
        shapes[side + "Toe"] = Shape("box", (toe, fw, _TOE_HEIGHT * ha), (toe / 2, 0.0, 0.0))
    return shapes, com


def body_spec(height_m: float, mass_kg: float, segment_lengths: Mapping[str, float] | None = None) -> BodySpec:
    """The generated body (see the module docstring): validated inputs, masses, CoMs, inertias,
    joint origins and IMU poses. Raises ModelError naming `height_m`, `mass_kg` or the
    offending `segment_lengths` key."""
    h = _check_range("height_m", height_m, HEIGHT_RANGE_M)
    mass = _check_range("mass_kg", mass_kg, MASS_RANGE_KG)
    L = _lengths(h, segment_lengths)
    shapes, com = _shapes(h, mass, L)
    links: dict[str, LinkSpec] = {}
    for group, members in W.LINK_GROUPS.items():
        m_group = W.group_segment(group).mass_fraction * mass
        vol = sum(shapes[n].volume for n in members)
        for n in members:
            m = m_group * shapes[n].volume / vol
            c = com.get(n, shapes[n].center)
            links[n] = LinkSpec(n, m, tuple(float(x) for x in c), tuple(float(x) for x in shapes[n].inertia(m)), shapes[n])
    ha = W.LENGTHS["ankle_height"] * h
    heel = _HEEL_BEHIND_ANKLE * L["Foot"]
    ball = _BALL_FROM_HEEL * L["Foot"] - heel
    c7 = _SHAPE["c7_shoulder_offset"] * h
    hip = _SHAPE["hip_offset"] * h
    o: dict[str, tuple[float, float, float]] = {
        "jL5S1": (0.0, 0.0, L["Pelvis"]), "jL4L3": (0.0, 0.0, L["L5"]), "jL1T12": (0.0, 0.0, L["L3"]),
        "jT9T8": (0.0, 0.0, L["T12"]), "jT1C7": (0.0, 0.0, L["T8"]), "jC1Head": (0.0, 0.0, L["Neck"]),
    }
    for side, sgn in (("Right", -1.0), ("Left", 1.0)):
        o[f"j{side}C7Shoulder"] = (0.0, sgn * c7, L["T8"])
        o[f"j{side}Shoulder"] = (0.0, sgn * L["Shoulder"], 0.0)
        o[f"j{side}Elbow"] = (0.0, sgn * L["UpperArm"], 0.0)
        o[f"j{side}Wrist"] = (0.0, sgn * L["ForeArm"], 0.0)
        o[f"j{side}HandCOM"] = links[side + "Hand"].com
        o[f"j{side}Hip"] = (0.0, sgn * hip, 0.0)
        o[f"j{side}Knee"] = (0.0, 0.0, -L["UpperLeg"])
        o[f"j{side}Ankle"] = (0.0, 0.0, -L["LowerLeg"])
        o[f"j{side}BallFoot"] = (ball, 0.0, -ha + 0.5 * _TOE_HEIGHT * ha)
        o[f"j{side}FootSole"] = (0.0, 0.0, -ha)
        o[f"j{side}Foot_front_ft"] = (_SHOE_FRONT_FRACTION * ball, 0.0, -ha - _SHOE_SOLE_M)
        o[f"j{side}Foot_rear_ft"] = (-_SHOE_REAR_FRACTION * heel, 0.0, -ha - _SHOE_SOLE_M)
    return BodySpec(h, mass, L, links, o, _imu_poses(links, L))


def _frame(position, normal, along) -> pin.SE3:
    """Sensor frame: z = outward surface normal, x = `along` (segment direction), y = z x x."""
    z = np.asarray(normal, float) / np.linalg.norm(normal)
    x = np.asarray(along, float)
    x = x - z * (x @ z)
    x /= np.linalg.norm(x)
    return pin.SE3(np.column_stack([x, np.cross(z, x), z]), np.asarray(position, float))


def _imu_poses(links: dict[str, LinkSpec], L: dict[str, float]) -> dict[str, pin.SE3]:
    """The 17 Xsens placements, on the shape surface: pelvis on the sacrum (back), T8 on the
    sternum, head at the back, shoulder on top of the scapula, upper arm on the upper-lateral
    side at mid-length, forearm dorsal at 3/4 length, hand on the dorsum at its CoM, thigh
    lateral at mid-length, shank on the tibia front at 0.4 length, foot on the instep."""
    sh = {n: links[n].shape for n in IMU_LINKS}
    up, fwd = (0.0, 0.0, 1.0), (1.0, 0.0, 0.0)
    d = sh["Pelvis"].size[0] / 2
    out = {
        "Pelvis": _frame((-d, 0.0, sh["Pelvis"].center[2]), (-1, 0, 0), up),
        "T8": _frame((sh["T8"].size[0] / 2, 0.0, sh["T8"].center[2]), fwd, up),
        "Head": _frame((-sh["Head"].size[0], 0.0, sh["Head"].center[2]), (-1, 0, 0), up),
    }
    for side, sgn in (("Right", -1.0), ("Left", 1.0)):
        distal_arm = (0.0, sgn, 0.0)
        r = sh[side + "Shoulder"].size[0]
        out[side + "Shoulder"] = _frame((0.0, sgn * L["Shoulder"] / 2, r), up, distal_arm)
        r = sh[side + "UpperArm"].size[0]
        n = np.array([-1.0, 0.0, 1.0]) / math.sqrt(2.0)
        out[side + "UpperArm"] = _frame(np.array([0.0, sgn * L["UpperArm"] / 2, 0.0]) + r * n, n, distal_arm)
        r = sh[side + "ForeArm"].size[0]
        out[side + "ForeArm"] = _frame((0.0, sgn * 0.75 * L["ForeArm"], r), up, distal_arm)
        t = sh[side + "Hand"].size[2]
        out[side + "Hand"] = _frame((0.0, links[side + "Hand"].com[1], t / 2), up, distal_arm)
        r = sh[side + "UpperLeg"].size[0]
        out[side + "UpperLeg"] = _frame((0.0, sgn * r, -L["UpperLeg"] / 2), (0, sgn, 0), (0, 0, -1))
        r = sh[side + "LowerLeg"].size[0]
        out[side + "LowerLeg"] = _frame((r, 0.0, -0.4 * L["LowerLeg"]), fwd, (0, 0, -1))
        foot = sh[side + "Foot"]
        out[side + "Foot"] = _frame((foot.center[0], 0.0, 0.0), up, fwd)
    return {n: out[n] for n in IMU_LINKS}


# --------------------------------------------------------------------------- URDF text
def _f(x: float) -> str:
    return repr(float(x)) if x != 0.0 else "0"


def _v(xs) -> str:
    return " ".join(_f(x) for x in xs)


def _origin(parent: ET.Element, xyz, rpy=(0.0, 0.0, 0.0)) -> None:
    ET.SubElement(parent, "origin", xyz=_v(xyz), rpy=_v(rpy))


def _inertial(link: ET.Element, mass: float, com, inertia) -> None:
    el = ET.SubElement(link, "inertial")
    ET.SubElement(el, "mass", value=_f(mass))
    _origin(el, com)
    ET.SubElement(el, "inertia", ixx=_f(inertia[0]), iyy=_f(inertia[1]), izz=_f(inertia[2]),
                  ixy="0", ixz="0", iyz="0")


def _geometry(link: ET.Element, shape: Shape) -> None:
    # URDF cylinders lie along z: a y-axis cylinder is turned by rpy (pi/2, 0, 0), as in the IIT models
    rpy = (math.pi / 2, 0.0, 0.0) if shape.kind == "cylinder" and shape.axis == "y" else (0.0, 0.0, 0.0)
    for tag in ("visual", "collision"):
        el = ET.SubElement(link, tag)
        _origin(el, shape.center, rpy)
        g = ET.SubElement(el, "geometry")
        if shape.kind == "box":
            ET.SubElement(g, "box", size=_v(shape.size))
        elif shape.kind == "cylinder":
            ET.SubElement(g, "cylinder", radius=_f(shape.size[0]), length=_f(shape.size[1]))
        else:
            ET.SubElement(g, "sphere", radius=_f(shape.size[0]))
        if tag == "visual":
            ET.SubElement(el, "material", name="color")


def _massless(robot: ET.Element, name: str) -> None:
    _inertial(ET.SubElement(robot, "link", name=name), 0.0, (0, 0, 0), (0, 0, 0))


def urdf_from_spec(spec: BodySpec, name: str = "generated_human",
                   limits: Mapping[str, tuple[float, float]] | None = None) -> str:
    """The URDF text of a `BodySpec` (floats written with `repr`: the text round-trips exactly).
    `limits` {joint name: (lower, upper) rad} replaces IIT's limits of those joints."""
    if not isinstance(name, str) or not name or any(c in name for c in "<>&\"'"):
        raise ModelError(f"name must be a non-empty string without XML special characters, got {name!r}")
    robot = ET.Element("robot", name=name)
    ET.SubElement(ET.SubElement(robot, "material", name="color"), "color", rgba="0.1 0.1 0.1 1")

    def add_link(link_name: str) -> None:
        ls = spec.links.get(link_name)
        if ls is None:
            _massless(robot, link_name)
            return
        el = ET.SubElement(robot, "link", name=link_name)
        _inertial(el, ls.mass, ls.com, ls.inertia)
        _geometry(el, ls.shape)

    add_link("Pelvis")
    joints = []
    override = dict(limits or {})
    for art, parent, child, axes, lims in _ARTICULATIONS:
        if not axes:
            add_link(child)
            joints.append((art, "fixed", parent, child, spec.joint_origins[art], None, None))
            continue
        chain = [f"{child}_f{k + 1}" for k in range(len(axes) - 1)] + [child]
        prev = parent
        for k, (ax, lim) in enumerate(zip(axes, lims)):
            add_link(chain[k])
            origin = spec.joint_origins[art] if k == 0 else (0.0, 0.0, 0.0)
            jname = f"{art}_rot{ax}"
            joints.append((jname, "revolute", prev, chain[k], origin, _AXIS[ax], override.pop(jname, lim)))
            prev = chain[k]
    if override:
        raise ModelError(f"limits: unknown joint(s) {', '.join(sorted(override))}")
    for jname, jtype, parent, child, origin, axis, lim in joints:
        j = ET.SubElement(robot, "joint", name=jname, type=jtype)
        _origin(j, origin)
        ET.SubElement(j, "parent", link=parent)
        ET.SubElement(j, "child", link=child)
        if jtype == "revolute":
            ET.SubElement(j, "limit", effort=_f(_EFFORT), velocity=_f(_VELOCITY), lower=_f(lim[0]), upper=_f(lim[1]))
            ET.SubElement(j, "axis", xyz=_v(axis))
    for link, pose in spec.imus.items():
        rpy = pin.rpy.matrixToRpy(pose.rotation)
        for stype, suffix in (("gyroscope", "_gyro"), ("accelerometer", "_accelerometer")):
            s = ET.SubElement(robot, "sensor", name=link + suffix, type=stype)
            ET.SubElement(s, "parent", link=link)
            _origin(s, pose.translation, rpy)
    ET.indent(robot, space="  ")
    header = (f"<!-- 48-DoF human model generated from anthropometrics (exo_estimation.model.anthropometric):"
              f" height {spec.height_m!r} m, mass {spec.mass_kg!r} kg; Winter 2009 tables -->\n")
    return header + ET.tostring(robot, encoding="unicode") + "\n"


# --------------------------------------------------------------------------- public entry points
def generate_urdf(height_m: float, mass_kg: float, segment_lengths: Mapping[str, float] | None = None,
                  name: str = "generated_human") -> str:
    """URDF text of the generated model for a subject of `height_m` (m, 1.0-2.5) and `mass_kg`
    (kg, 20-200), optional `segment_lengths` (m, keys `SEGMENT_LENGTH_KEYS`)."""
    return urdf_from_spec(body_spec(height_m, mass_kg, segment_lengths), name)


def write_urdf(path: str | os.PathLike, height_m: float, mass_kg: float,
               segment_lengths: Mapping[str, float] | None = None, name: str = "generated_human") -> str:
    """Write `generate_urdf(...)` to `path`; returns the path. ModelError if it cannot be written."""
    text = generate_urdf(height_m, mass_kg, segment_lengths, name)
    path = os.fspath(path)
    try:
        with open(path, "w", encoding="utf-8") as fh:
            fh.write(text)
    except OSError as exc:
        raise ModelError(f"path: cannot write URDF '{path}': {exc}") from exc
    return path


def generate_human_model(height_m: float, mass_kg: float, segment_lengths: Mapping[str, float] | None = None,
                         name: str = "generated_human"):
    """`HumanModel` of the generated URDF (see `generate_urdf`)."""
    from exo_estimation.model.human_model import HumanModel

    return HumanModel.from_urdf_string(generate_urdf(height_m, mass_kg, segment_lengths, name))
