"""Overhead task geometry from the human model: tool tip, screen, start points (seed 003 §III).

* **Tool tip** (m, world): ``p_tip = p_hand + R_hand (L_tool * a)``, the origin of ``RightHand``
  (the wrist) plus the tool length ``L_tool`` (default 0.25 m: hand 0.17 m + tip beyond the
  fist) along the hand-frame axis ``a`` (default ``(0, -1, 0)``: the hand's long axis, distal).
* **Screen** (seed 003 §III: "the tool tip touched the screen when the participant was standing
  with the right shoulder and elbow flexed at 90 deg"): the calibration posture is the model's
  zero posture (standing) with ``jRightShoulder_rotx = jRightShoulder_rotz = pi/2`` (upper arm
  forward and horizontal, elbow axis lateral) and ``jRightElbow_rotz = pi/2`` (forearm vertical,
  up); the screen is the horizontal plane through the tool tip in that posture, at the subject's
  base pose, and the target is at the screen centre = that tool tip.
* **Start points**: 4 points equally spaced on the circle of radius ``H / 6`` (H = subject
  height, m) centred on the target, in the screen plane, at azimuths ``theta0 + k pi/2`` from the
  world +x axis (forward). Seed 003 §III says only "4 points equally spaced on a circle";
  **decision**: ``theta0 = 45 deg`` by default (``OverheadProtocol.start_angle_deg``, node
  parameter ``start_angle_deg``), i.e. 45/135/225/315 deg as the simulated subject
  (``exo_sim_bridge/sim/task_geometry.py``): at 0 deg the forward point (target + H/6 along +x)
  lies beyond the arm's reach (humanSubject01, H = 1.68 m, tool tip 0.25 m from the wrist: the
  forward point is 0.725 m from the right shoulder, the simulated reach 0.720 m); at 45 deg the
  farthest two are 0.694 m away.
"""
from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from ..errors import ControlModelError, GameConfigError
from ..paexo.kinematics import as_pin_model, link_frame_id

TOOL_LINK = "RightHand"
DEFAULT_TOOL_LENGTH = 0.25
DEFAULT_TOOL_AXIS = (0.0, -1.0, 0.0)
CALIBRATION_JOINTS = {"jRightShoulder_rotx": math.pi / 2, "jRightShoulder_rotz": math.pi / 2,
                      "jRightElbow_rotz": math.pi / 2}


def tool_offset(tool_length: float = DEFAULT_TOOL_LENGTH, tool_axis=DEFAULT_TOOL_AXIS) -> np.ndarray:
    """Tool tip in the RightHand frame, m: ``L_tool * a / |a|``."""
    a = np.asarray(tool_axis, dtype=float)
    if a.shape != (3,) or not np.all(np.isfinite(a)) or np.linalg.norm(a) == 0.0:
        raise GameConfigError(f"tool_axis must be a nonzero 3-vector, got {tool_axis!r}")
    if not (math.isfinite(tool_length) and tool_length >= 0.0):
        raise GameConfigError(f"tool_length must be finite and >= 0 m, got {tool_length}")
    return tool_length * a / np.linalg.norm(a)


def tool_tip_position(model, data: pin.Data, q: np.ndarray, offset: np.ndarray) -> np.ndarray:
    """World position (m) of the tool tip at configuration q (forward kinematics)."""
    m = as_pin_model(model)
    pin.forwardKinematics(m, data, q)
    X = pin.updateFramePlacement(m, data, link_frame_id(m, TOOL_LINK))
    return X.translation + X.rotation @ offset


def calibration_configuration(model, base_position=(0.0, 0.0, 0.0), base_quat_xyzw=(0.0, 0.0, 0.0, 1.0)) -> np.ndarray:
    """q of the screen calibration posture (right shoulder and elbow flexed 90 deg)."""
    m = as_pin_model(model)
    q = pin.neutral(m)
    q[:3] = base_position
    q[3:7] = np.asarray(base_quat_xyzw, dtype=float) / np.linalg.norm(base_quat_xyzw)
    for name, value in CALIBRATION_JOINTS.items():
        if not m.existJointName(name):
            raise ControlModelError(f"the model has no joint {name!r}")
        q[m.joints[m.getJointId(name)].idx_q] = value
    return q


def screen_center(model, offset: np.ndarray, base_position=(0.0, 0.0, 0.0),
                  base_quat_xyzw=(0.0, 0.0, 0.0, 1.0)) -> np.ndarray:
    """Target = screen centre (m, world): the tool tip in the calibration posture."""
    m = as_pin_model(model)
    return tool_tip_position(m, m.createData(), calibration_configuration(m, base_position, base_quat_xyzw), offset)


def start_points(target, subject_height: float, n: int = 4, theta0: float = 0.0) -> np.ndarray:
    """``n`` start points (n x 3, m) equally spaced on the circle of radius H/6 around the target,
    the first at azimuth ``theta0`` (rad, from world +x)."""
    if not (math.isfinite(subject_height) and subject_height > 0.0):
        raise GameConfigError(f"subject_height must be > 0 m, got {subject_height}")
    if n < 1:
        raise GameConfigError(f"number of start points must be >= 1, got {n}")
    t = np.asarray(target, dtype=float)
    r = subject_height / 6.0
    ang = theta0 + 2.0 * np.pi * np.arange(n) / n
    return np.column_stack([t[0] + r * np.cos(ang), t[1] + r * np.sin(ang), np.full(n, t[2])])
