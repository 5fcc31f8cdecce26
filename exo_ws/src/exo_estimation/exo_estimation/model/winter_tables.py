"""Winter's anthropometric tables (Winter 2009, *Biomechanics and motor control of human
movement*, 4th ed., Table 4.1 and Fig. 4.1), the data behind seed 000 §1.1.2 (eq. 1.4-1.8,
its Table 1.3 is an image missing from the seed text) and seed 003 §II-F.

Units: fractions (dimensionless) of the total body mass M (kg) or of the body height H (m);
densities in kg/m^3. Plain data, no logic: `anthropometric.py` builds the model from it.

Check (seed 000, 1.70 m / 70 kg, elbow extended, 90 deg flexion, eq. 1.8 with
b1 = 0.436 L1, a decision: docs/models/human-model.md): m1 g b1 + m2 g (L1 + 0.430 L2) + m3 g (L1 + L2 + b3)
= 10.01 N m with b3 = 0.506 * hand length; +1 kg / +2 kg at CoM3 give 16.45 / 22.90 N m.
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class WinterSegment:
    """One row of Winter Table 4.1.

    mass_fraction: segment mass / total body mass; com_proximal: distance from the proximal
    end (as defined by `definition`) to the segment CoM / segment length; density: kg/m^3
    (None where Winter gives none).
    """

    definition: str
    mass_fraction: float
    com_proximal: float
    density: float | None


#: Winter Table 4.1, the elementary segments (their mass fractions sum to 1.000).
SEGMENTS: dict[str, WinterSegment] = {
    "hand": WinterSegment("wrist axis / knuckle II middle finger", 0.006, 0.506, 1160.0),
    "forearm": WinterSegment("elbow axis / ulnar styloid", 0.016, 0.430, 1130.0),
    "upper_arm": WinterSegment("glenohumeral axis / elbow axis", 0.028, 0.436, 1070.0),
    "foot": WinterSegment("lateral malleolus / head metatarsal II", 0.0145, 0.50, 1100.0),
    "leg": WinterSegment("femoral condyles / medial malleolus", 0.0465, 0.433, 1090.0),
    "thigh": WinterSegment("greater trochanter / femoral condyles", 0.100, 0.433, 1050.0),
    "head_neck": WinterSegment("C7-T1 and 1st rib / ear canal", 0.081, 1.000, 1110.0),
    "thorax": WinterSegment("C7-T1 / T12-L1 and diaphragm", 0.216, 0.82, 920.0),
    "abdomen": WinterSegment("T12-L1 / L4-L5", 0.139, 0.44, None),
    "pelvis": WinterSegment("L4-L5 / greater trochanter", 0.142, 0.105, None),
}

#: Winter Table 4.1 "shoulder mass" (sternoclavicular joint / glenohumeral axis): no mass
#: fraction of its own (it is part of the thorax), CoM at 0.712 from the sternoclavicular joint.
SHOULDER_COM_PROXIMAL = 0.712

#: Winter Fig. 4.1: segment lengths and landmark heights as fractions of the body height H.
LENGTHS: dict[str, float] = {
    "upper_arm": 0.186,      # glenohumeral joint to elbow
    "forearm": 0.146,        # elbow to wrist
    "hand": 0.108,           # wrist to fingertip
    "thigh": 0.245,          # hip to knee (0.530 - 0.285)
    "leg": 0.246,            # knee to ankle (0.285 - 0.039)
    "foot_length": 0.152,    # heel to toe tip
    "foot_width": 0.055,
    "ankle_height": 0.039,   # ankle joint above the sole
    "hip_width": 0.191,
    "shoulder_width": 0.259,  # between the two glenohumeral joints
}
HEIGHTS: dict[str, float] = {
    "ankle": 0.039,
    "knee": 0.285,
    "hip": 0.530,
    "shoulder": 0.818,       # glenohumeral joint
    "chin": 0.870,
    "top": 1.000,
}

#: Segment groups of the IIT link set that each Winter elementary segment is spread over
#: (homogeneous density within a group, so the group's mass is shared by shape volume).
#: Pelvis carries Winter's pelvis; L5 + L3 the abdomen; T12 + T8 + both shoulders the
#: thorax (Winter has no separate shoulder mass); Neck + Head the head and neck; Foot + Toe
#: the foot. Arms and legs map one to one.
LINK_GROUPS: dict[str, tuple[str, ...]] = {
    "pelvis": ("Pelvis",),
    "abdomen": ("L5", "L3"),
    "thorax": ("T12", "T8", "RightShoulder", "LeftShoulder"),
    "head_neck": ("Neck", "Head"),
    "upper_arm_r": ("RightUpperArm",), "upper_arm_l": ("LeftUpperArm",),
    "forearm_r": ("RightForeArm",), "forearm_l": ("LeftForeArm",),
    "hand_r": ("RightHand",), "hand_l": ("LeftHand",),
    "thigh_r": ("RightUpperLeg",), "thigh_l": ("LeftUpperLeg",),
    "leg_r": ("RightLowerLeg",), "leg_l": ("LeftLowerLeg",),
    "foot_r": ("RightFoot", "RightToe"), "foot_l": ("LeftFoot", "LeftToe"),
}


def group_segment(group: str) -> WinterSegment:
    """The Winter row of a `LINK_GROUPS` key (`upper_arm_r` -> `upper_arm`)."""
    base = group[:-2] if group.endswith(("_r", "_l")) else group
    return SEGMENTS[base]
