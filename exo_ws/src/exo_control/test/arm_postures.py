"""Postures the device tests put the human in (shared by test_pam and test_cam)."""
import math

import pinocchio as pin


def arms_flexed(h, deg):
    """Both arms hanging, then flexed forward by ``deg`` (rotz about the lateral axis)."""
    q = pin.neutral(h.model)
    for side, s in (("Right", 1.0), ("Left", -1.0)):
        q[7 + h.joint_indices([f"j{side}Shoulder_rotx"])[0]] = s * math.pi / 2
        q[7 + h.joint_indices([f"j{side}Shoulder_rotz"])[0]] = s * math.radians(deg)
    return q
