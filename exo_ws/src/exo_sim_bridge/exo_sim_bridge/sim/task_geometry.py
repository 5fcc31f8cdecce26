"""Geometry of the overhead pointing task of seed 003 §III for one subject.

- Feet: flat on the floor (z = 0 at the shoe sensors' plane, ``shoe_layout.sole_z``), at the
  standing posture's positions; their world poses are fixed for the whole session.
- Screen: horizontal, at the height where the tool tip touches it "with the right shoulder and
  elbow flexed at 90 deg" (upper arm forward and horizontal, forearm and hand vertical, solved on
  the right-arm joints by least squares within the joint limits); the target is the tool tip in
  that posture (screen centre).
- Start points: 4 points equally spaced on a circle of radius ``height / 6`` centred on the
  target, in the screen plane, at 45, 135, 225, 315 deg from the forward axis by default
  (``start_angle_deg``; at 0 deg the front point can lie beyond the reach of short arms).
- Left hand: on the screen frame overhead; the contact point is the left-hand centre of mass in a
  reference posture with the left arm raised (upper arm forward-up, forearm vertical), which
  fixes where the frame is; the frame exerts a force on the hand there (a session parameter).
Units: m, rad.
"""
from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
import pinocchio as pin
from scipy.optimize import least_squares

from exo_sim_bridge.errors import SimParameterError, TargetOutOfReach
from exo_sim_bridge.sim.shoe_layout import sole_z

RIGHT_ARM = ("jRightShoulder_rotx", "jRightShoulder_roty", "jRightShoulder_rotz",
             "jRightElbow_roty", "jRightElbow_rotz", "jRightWrist_rotx", "jRightWrist_rotz")
LEFT_ARM = tuple(j.replace("Right", "Left") for j in RIGHT_ARM)
KNEE_FLEXION = 0.08  # rad, slight knee flexion of the standing reference (conditioning)


@dataclass(frozen=True)
class TaskGeometry:
    """All world points in m; ``q_standing`` is the Pinocchio reference posture."""

    height: float
    q_standing: np.ndarray
    feet: dict  # link -> pin.SE3 (world)
    target: np.ndarray
    start_points: np.ndarray  # (4, 3)
    screen_height: float
    left_hand_point: np.ndarray  # world, on the screen frame
    left_hand_link_point: np.ndarray  # same point in the LeftHand frame
    right_shoulder: np.ndarray
    reach: float

    def check_reachable(self, point, parameter: str = "target") -> None:
        p = np.asarray(point, dtype=float)
        if p.shape != (3,) or not np.all(np.isfinite(p)):
            raise SimParameterError(parameter, f"must be a finite 3-vector, got {point}")
        dist = float(np.linalg.norm(p - self.right_shoulder))
        if dist > self.reach:
            raise TargetOutOfReach(parameter, f"point {np.round(p, 3).tolist()} is {dist:.3f} m from "
                                   f"the right shoulder, beyond the reach {self.reach:.3f} m")


def subject_height(subject) -> float:
    """Standing height, m: top of the head geometry minus the sole (neutral posture)."""
    m = subject.mj_model
    d = mujoco.MjData(m)
    d.qpos[3] = 1.0
    mujoco.mj_kinematics(m, d)
    head = subject.body_id("Head")
    foot = subject.body_id("RightFoot")
    top = max(d.geom_xpos[g, 2] + m.geom_rbound[g] for g in range(m.ngeom) if m.geom_bodyid[g] == head)
    return float(top - (d.xpos[foot, 2] + sole_z(subject.shoe_sensors)))


def _joint_q_index(model: pin.Model, names) -> np.ndarray:
    return np.array([model.joints[model.getJointId(n)].idx_q for n in names], dtype=int)


def _fk(model, data, q):
    pin.framesForwardKinematics(model, data, q)
    return data


def _solve_arm(model, data, q, joints, dirs, tool_axis, hand_link, ua, fa):
    """Arm joints so that upper arm, forearm and hand long axes point along ``dirs``."""
    idx = _joint_q_index(model, joints)
    lo, hi = model.lowerPositionLimit[idx], model.upperPositionLimit[idx]
    f_ua, f_fa, f_h = (model.getFrameId(n) for n in (ua, fa, hand_link))

    def resid(x):
        qq = q.copy()
        qq[idx] = x
        d = _fk(model, data, qq)
        u = d.oMf[f_fa].translation - d.oMf[f_ua].translation
        f = d.oMf[f_h].translation - d.oMf[f_fa].translation
        h = d.oMf[f_h].rotation @ tool_axis
        r = [u / np.linalg.norm(u) - dirs[0], f / np.linalg.norm(f) - dirs[1], h - dirs[2]]
        return np.concatenate(r + [1e-3 * x])

    x0 = np.clip(np.zeros(len(idx)), lo + 1e-3, hi - 1e-3)
    best = None
    for seed in range(6):  # a few starts: the least-squares landscape has local minima
        start = x0 if seed == 0 else np.random.default_rng(seed).uniform(lo, hi)
        sol = least_squares(resid, start, bounds=(lo, hi))
        if best is None or sol.cost < best.cost:
            best = sol
    q = q.copy()
    q[idx] = best.x
    return q, float(np.sqrt(2 * best.cost))


def build_task_geometry(subject, *, height: float | None = None, start_angle_deg: float = 45.0,
                        left_upper_arm_dir=(0.6, 0.35, 1.0)) -> TaskGeometry:
    """The task geometry of ``subject`` (see module docstring); ``height`` defaults to the model's."""
    h = subject.human
    model, data = h.model, h.create_data()
    H = subject_height(subject) if height is None else float(height)
    if not np.isfinite(H) or not 1.0 <= H <= 2.5:
        raise SimParameterError("height", f"must be in [1.0, 2.5] m, got {height}")
    q = pin.neutral(model)
    # standing reference: slight knee flexion compensated at hip and ankle (feet stay flat)
    for side in ("Right", "Left"):
        for jn, val in ((f"j{side}Hip_roty", -KNEE_FLEXION / 2), (f"j{side}Knee_roty", KNEE_FLEXION),
                        (f"j{side}Ankle_roty", -KNEE_FLEXION / 2)):
            q[_joint_q_index(model, [jn])] = val
    d = _fk(model, data, q)
    foot_z = d.oMf[h.link_frame_id("RightFoot")].translation[2] + sole_z(subject.shoe_sensors)
    q[2] = -foot_z
    # right arm at 90/90: upper arm forward, forearm and hand (tool axis) up
    tool_axis = subject.tool.axis
    ex, ez = np.array([1.0, 0, 0]), np.array([0, 0, 1.0])
    q90, err = _solve_arm(model, data, q, RIGHT_ARM, (ex, ez, ez), tool_axis, "RightHand",
                          "RightUpperArm", "RightForeArm")
    lua = np.asarray(left_upper_arm_dir, float)
    lh_axis = subject.link_point("LeftHand", "com")
    lh_axis = lh_axis / np.linalg.norm(lh_axis)
    q_ref, _ = _solve_arm(model, data, q90, LEFT_ARM, (lua / np.linalg.norm(lua), ez, ez), lh_axis,
                          "LeftHand", "LeftUpperArm", "LeftForeArm")
    d = _fk(model, data, q_ref)
    hand = d.oMf[h.link_frame_id("RightHand")]
    target = hand.act(subject.tool.tip)
    lh_link_point = subject.link_point("LeftHand", "com")
    lh_point = d.oMf[h.link_frame_id("LeftHand")].act(lh_link_point)
    feet = {f: pin.SE3(d.oMf[h.link_frame_id(f)]) for f in ("LeftFoot", "RightFoot")}
    shoulder = d.oMf[h.link_frame_id("RightUpperArm")].translation.copy()
    ua = d.oMf[h.link_frame_id("RightForeArm")].translation - shoulder
    fa = hand.translation - d.oMf[h.link_frame_id("RightForeArm")].translation
    reach = 0.97 * (np.linalg.norm(ua) + np.linalg.norm(fa) + np.linalg.norm(subject.tool.tip))
    r = H / 6.0
    angles = np.deg2rad(start_angle_deg) + np.arange(4) * np.pi / 2
    starts = target + r * np.stack([np.cos(angles), np.sin(angles), np.zeros(4)], axis=1)
    geo = TaskGeometry(height=H, q_standing=q_ref, feet=feet, target=target, start_points=starts,
                       screen_height=float(target[2]), left_hand_point=lh_point,
                       left_hand_link_point=lh_link_point, right_shoulder=shoulder, reach=float(reach))
    for k, s in enumerate(starts):
        geo.check_reachable(s, f"start_points[{k}]")
    return geo
