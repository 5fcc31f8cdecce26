"""Body areas of the effort analysis (seed 003 §V, Fig. 3): torso, left/right arm, left/right leg.

Decision (Fig. 3 labels arms black, torso magenta, legs red, but the figure is not in the text):
the clavicle joints `j{Left,Right}C7Shoulder_*` belong to the arm of their side, with the
shoulder, elbow and wrist joints; hips, knees, ankles and ball-of-foot joints are the legs; every
other joint (L5S1 ... T9T8, T1C7, C1Head) is the torso.
"""
from __future__ import annotations

BODY_AREAS: tuple[str, ...] = ("torso", "left_arm", "right_arm", "left_leg", "right_leg")

_ARM_KEYS = ("C7Shoulder", "Shoulder", "Elbow", "Wrist")
_LEG_KEYS = ("Hip", "Knee", "Ankle", "BallFoot")


def body_area_of_joint(joint_name: str) -> str:
    """Body area of an IIT-named joint (e.g. `jRightShoulder_rotx` -> `right_arm`)."""
    side = "left" if "Left" in joint_name else "right" if "Right" in joint_name else None
    if side is not None:
        if any(k in joint_name for k in _ARM_KEYS):
            return f"{side}_arm"
        if any(k in joint_name for k in _LEG_KEYS):
            return f"{side}_leg"
    return "torso"
