"""Ground truth from MuJoCo for one prescribed sample.

Given the Pinocchio state ``(q, v, a)`` of the prescribed motion, MuJoCo (``mj_inverse``) gives the
total generalized force ``qfrc_inverse = M(q) qacc + c(q, qvel)`` that realizes it (gravity,
the tool body included). With the external wrenches ``w_c = [F_c; M_c]`` (world coordinates,
about their application point ``p_c``, generalized force ``Jp_c^T F_c + Jr_c^T M_c`` from
``mj_jac``), the floating-base equation (seed 003 eq. (1)) reads

    qfrc_inverse = S^T tau + sum_c J_c^T w_c,      S = [0_{n x 6}, I_n].

Known wrenches: the left-hand support on the screen frame (a pure force, a session parameter)
and the exoskeleton's forces at points of the links it loads (``AppliedLoads.exo_links``; PAEXO's
RightUpperArm, LeftUpperArm and Pelvis by default, any model of ``exo_control.exo_model``
otherwise) with their moments (optional; PAEXO's belt couple on Pelvis, the anchors' couples of
PAM, SEES, cam: generalized force ``Jr^T M`` through the rotational Jacobian of the body).
The two foot wrenches (about the foot origins, world coordinates) are the unknowns of the six
base rows ``G [w_L; w_R] = r``; **split rule: weighted minimum norm**
``min sum_f |F_f|^2 + |M_f|^2 / L^2`` (``L = moment_length``, 0.05 m: moments cost as forces
at 5 cm, so the feet share the load through forces like a stance centred between them), exact
in the six equations. Then ``tau`` is the actuated part of ``qfrc_inverse - sum J^T w`` (the
base part is zero to round-off: ``base_residual``).

Sensors, read from MuJoCo at the prescribed state (``mj_inverse`` runs the sensor pipeline with
``cacc`` from ``mj_rnePostConstraint``): accelerometer (proper acceleration ``R^T (p_ddot - g)``,
m/s^2, +9.81 up at rest), gyro (rad/s), framequat (MuJoCo wxyz, returned xyzw), all in the IMU
frames. Shoe F/T: each foot wrench is distributed over its front and rear sensors by the
centre of pressure ``x_cop = (z_s F_x - M_y) / F_z`` (foot frame, on the sensors' plane
``z_s``): the front share ``alpha = clip((x_cop - x_rear) / (x_front - x_rear), 0, 1)`` of the
force (0.5 without vertical load) and the same share of the remaining moment, so the two readings
recombine exactly to the foot wrench; each reading is the wrench of the ground on the shoe in
the sensor frame about the sensor origin (``exo_estimation.ingest.shoes`` convention).
Wrenches in outputs are **link frame, about the link origin** unless named ``_world``.
"""
from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from exo_sim_bridge.errors import SimParameterError
from exo_sim_bridge.sim.mj_state import mj_force_to_pin, pin_to_mj, quat_wxyz_to_xyzw
from exo_sim_bridge.sim.subject import EXO_LINKS

FEET = ("LeftFoot", "RightFoot")
HAND_LINKS = ("LeftHand", "RightHand")  # unmeasured hand wrenches (support, tool payload)
MOMENT_LENGTH = 0.05  # m


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """3-vector cross product (numpy's np.cross is slow for single vectors)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


@dataclass
class AppliedLoads:
    """Known external loads of one sample, world coordinates (N).

    ``left_hand_force`` acts at the left-hand contact point (``left_hand_point``, LeftHand frame,
    m); ``exo_forces`` (e, 3) act at ``exo_points`` (e, 3, link frames) of ``exo_links`` (None:
    PAEXO's ``EXO_LINKS``), with the moments ``exo_moments`` (e, 3, world, N m; None = pure forces).
    """

    left_hand_force: np.ndarray
    left_hand_point: np.ndarray
    exo_forces: np.ndarray | None = None
    exo_points: np.ndarray | None = None
    exo_moments: np.ndarray | None = None
    exo_links: tuple | None = None


@dataclass
class TruthFrame:
    tau: np.ndarray  # (n,) N m, HumanModel joint order
    foot_wrenches: np.ndarray  # (2, 6) [LeftFoot, RightFoot], link frame about the link origin
    foot_wrenches_world: np.ndarray  # (2, 6) world coordinates, about the foot origins
    hand_wrenches: np.ndarray  # (2, 6) [LeftHand support, RightHand tool payload], link frame
    exo_forces_link: np.ndarray  # (e, 3) exo forces in their link frames (zeros if none)
    exo_moments_link: np.ndarray  # (e, 3) exo moments (N m) in their link frames (zeros if none)
    imu_acc: np.ndarray  # (k, 3) m/s^2
    imu_gyro: np.ndarray  # (k, 3) rad/s
    imu_quat_xyzw: np.ndarray  # (k, 4)
    shoe_wrenches: np.ndarray  # (4, 6) in the shoe sensor frames, subject.shoe_sensors order
    base_residual: np.ndarray  # (6,) base rows of qfrc_inverse - sum J^T w (should be ~0)
    qfrc_inverse: np.ndarray  # (nv,) Pinocchio coordinates and order
    com: np.ndarray  # (3, 3) whole-body (tool included) centre of mass: position m, velocity m/s,
    #                  acceleration m/s^2 = sum of external forces / mass + g (world)


class TruthComputer:
    """Computes ``TruthFrame``s for one subject (owns one ``MjData``)."""

    def __init__(self, subject, moment_length: float = MOMENT_LENGTH) -> None:
        if not np.isfinite(moment_length) or moment_length <= 0:
            raise SimParameterError("moment_length", f"must be > 0 m, got {moment_length}")
        self.subject = subject
        self.m = subject.mj_model
        self.d = subject.new_data()
        self.L = float(moment_length)
        self.foot_bodies = [subject.body_id(f) for f in FEET]
        self.hand_bodies = [subject.body_id(h) for h in HAND_LINKS]
        self._exo_bodies: dict[tuple, list] = {}
        self.tool_body = (mujoco.mj_name2id(self.m, mujoco.mjtObj.mjOBJ_BODY, "Tool")
                          if subject.tool.mass > 0 else -1)
        self._jp = np.zeros((3, self.m.nv))
        self._jr = np.zeros((3, self.m.nv))

    # ----------------------------------------------------------------- helpers
    def _jac(self, body: int, point: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        mujoco.mj_jac(self.m, self.d, self._jp, self._jr, np.asarray(point, float), body)
        return self._jp.copy(), self._jr.copy()

    def _world_point(self, body: int, link_point: np.ndarray) -> np.ndarray:
        return self.d.xpos[body] + self.d.xmat[body].reshape(3, 3) @ np.asarray(link_point, float)

    def _to_link(self, body: int, F: np.ndarray, M: np.ndarray, point: np.ndarray) -> np.ndarray:
        """World wrench (F, M about ``point``) -> link frame about the link origin."""
        R = self.d.xmat[body].reshape(3, 3)
        M0 = M + _cross(point - self.d.xpos[body], F)
        return np.concatenate([R.T @ F, R.T @ M0])

    def exo_bodies(self, links) -> list:
        """MuJoCo body ids of exo links (cached per link tuple)."""
        links = tuple(EXO_LINKS if links is None else links)
        ids = self._exo_bodies.get(links)
        if ids is None:
            ids = self._exo_bodies[links] = [self.subject.body_id(e) for e in links]
        return ids

    # ----------------------------------------------------------------- main
    def compute(self, q: np.ndarray, v: np.ndarray, a: np.ndarray, loads: AppliedLoads) -> TruthFrame:
        m, d, s = self.m, self.d, self.subject
        d.qpos[:], d.qvel[:], d.qacc[:] = pin_to_mj(s, q, v, a)
        d.xfrc_applied[:] = 0.0
        d.qfrc_applied[:] = 0.0
        mujoco.mj_inverse(m, d)
        mujoco.mj_rnePostConstraint(m, d)  # cacc / cvel for the object accelerations
        qfrc = d.qfrc_inverse.copy()
        known = np.zeros(m.nv)
        # left-hand support (pure force)
        lh_body = self.hand_bodies[0]
        p_lh = self._world_point(lh_body, loads.left_hand_point)
        F_lh = np.asarray(loads.left_hand_force, float)
        jp, _ = self._jac(lh_body, p_lh)
        known += jp.T @ F_lh
        hand = np.zeros((2, 6))
        hand[0] = self._to_link(lh_body, F_lh, np.zeros(3), p_lh)
        # exoskeleton forces at points and free moments
        bodies = self.exo_bodies(loads.exo_links)
        ne = len(bodies)
        exo_link = np.zeros((ne, 3))
        exo_mom_link = np.zeros((ne, 3))
        if loads.exo_forces is not None:
            Fx = np.asarray(loads.exo_forces, float).reshape(ne, 3)
            Px = np.asarray(loads.exo_points, float).reshape(ne, 3)
            Mx = (np.zeros((ne, 3)) if loads.exo_moments is None
                  else np.asarray(loads.exo_moments, float).reshape(ne, 3))
            for k, body in enumerate(bodies):
                p = self._world_point(body, Px[k])
                jp, jr = self._jac(body, p)
                known += jp.T @ Fx[k] + jr.T @ Mx[k]
                Rb = d.xmat[body].reshape(3, 3)
                exo_link[k] = Rb.T @ Fx[k]
                exo_mom_link[k] = Rb.T @ Mx[k]
        # tool payload seen by the hand (truth only: MuJoCo's dynamics contain the Tool body)
        if self.tool_body >= 0:
            acc = np.zeros(6)
            mujoco.mj_objectAcceleration(m, d, mujoco.mjtObj.mjOBJ_BODY, self.tool_body, acc, 0)
            F_tool = -s.tool.mass * acc[3:]  # acc includes -g: proper acceleration of the point
            hand[1] = self._to_link(self.hand_bodies[1], F_tool, np.zeros(3), d.xpos[self.tool_body])
        F_ext = F_lh.copy() if loads.exo_forces is None else F_lh + Fx.sum(axis=0)
        # foot split: weighted minimum norm in the 6 base rows
        r = qfrc[:6] - known[:6]
        G = np.zeros((6, 12))
        jac_feet = []
        for k, body in enumerate(self.foot_bodies):
            jp, jr = self._jac(body, d.xpos[body])
            jac_feet.append((jp, jr))
            G[:, 6 * k:6 * k + 3] = jp[:, :6].T
            G[:, 6 * k + 3:6 * k + 6] = jr[:, :6].T
        winv = np.tile(np.r_[np.ones(3), np.full(3, self.L**2)], 2)
        GW = G * winv
        w = GW.T @ np.linalg.solve(GW @ G.T, r)
        feet_world = w.reshape(2, 6)
        for k, (jp, jr) in enumerate(jac_feet):
            known += jp.T @ feet_world[k, :3] + jr.T @ feet_world[k, 3:]
        gen = mj_force_to_pin(s, q, qfrc - known)
        feet_link = np.array([self._to_link(b, feet_world[k, :3], feet_world[k, 3:], d.xpos[b])
                              for k, b in enumerate(self.foot_bodies)])
        sd = d.sensordata
        mujoco.mj_subtreeVel(m, d)
        root = s.base_body
        mass = float(m.body_subtreemass[root])
        com = np.array([d.subtree_com[root], d.subtree_linvel[root],
                        (F_ext + feet_world[:, :3].sum(axis=0)) / mass + m.opt.gravity])
        adr = s.imu_sensor_adr
        imu_acc = np.array([sd[i:i + 3] for i in adr["acc"]])
        imu_gyro = np.array([sd[i:i + 3] for i in adr["gyro"]])
        imu_quat = quat_wxyz_to_xyzw(np.array([sd[i:i + 4] for i in adr["quat"]]))
        return TruthFrame(tau=gen[6:].copy(), foot_wrenches=feet_link, foot_wrenches_world=feet_world,
                          hand_wrenches=hand, exo_forces_link=exo_link, exo_moments_link=exo_mom_link, imu_acc=imu_acc,
                          imu_gyro=imu_gyro, imu_quat_xyzw=imu_quat,
                          shoe_wrenches=self._shoe_readings(feet_link), base_residual=gen[:6].copy(),
                          qfrc_inverse=mj_force_to_pin(s, q, qfrc), com=com)

    # ----------------------------------------------------------------- segments
    def segment_kinematics(self, bodies) -> tuple[np.ndarray, ...]:
        """World kinematics of ``bodies`` (ids) at the last ``compute`` state.

        Returns pos (b, 3) m, quat_xyzw (b, 4), linear and angular velocity (b, 3) (m/s, rad/s,
        world coordinates, at the link origin), linear acceleration (b, 3) (m/s^2, world, the
        classical acceleration of the link origin, gravity *not* included) and angular
        acceleration (b, 3) rad/s^2 (MuJoCo ``mj_objectVelocity`` / ``mj_objectAcceleration``;
        MuJoCo's ``cacc`` carries ``-g``, added back here).
        """
        m, d = self.m, self.d
        n = len(bodies)
        pos, quat = np.zeros((n, 3)), np.zeros((n, 4))
        lv, av, la, aa = (np.zeros((n, 3)) for _ in range(4))
        res = np.zeros(6)
        g = np.asarray(m.opt.gravity)
        for i, b in enumerate(bodies):
            pos[i] = d.xpos[b]
            quat[i] = quat_wxyz_to_xyzw(d.xquat[b])
            # mjOBJ_XBODY: at the body (= URDF link) frame origin; mjOBJ_BODY would be the CoM
            mujoco.mj_objectVelocity(m, d, mujoco.mjtObj.mjOBJ_XBODY, b, res, 0)
            av[i], lv[i] = res[:3], res[3:]
            mujoco.mj_objectAcceleration(m, d, mujoco.mjtObj.mjOBJ_XBODY, b, res, 0)
            aa[i], la[i] = res[:3], res[3:] + g
        return pos, quat, lv, av, la, aa

    # ----------------------------------------------------------------- shoes
    def _shoe_readings(self, feet_link: np.ndarray) -> np.ndarray:
        """The 4 sensor readings (CoP rule of the module docstring), sensor frames."""
        s, d = self.subject, self.d
        out = np.zeros((len(s.shoe_sensors), 6))
        for k, foot in enumerate(FEET):
            idx = [i for i, ss in enumerate(s.shoe_sensors) if ss.foot == foot]
            front = [i for i in idx if s.shoe_sensors[i].name.endswith("front")]
            rear = [i for i in idx if s.shoe_sensors[i].name.endswith("rear")]
            if len(front) != 1 or len(rear) != 1:
                raise SimParameterError("shoe_sensors", f"{foot} needs one front and one rear sensor")
            i_f, i_r = front[0], rear[0]
            F, M = feet_link[k, :3], feet_link[k, 3:]
            pf, pr = s.shoe_sensors[i_f].position, s.shoe_sensors[i_r].position
            zs = 0.5 * (pf[2] + pr[2])
            if F[2] > 1e-6:
                x_cop = (zs * F[0] - M[1]) / F[2]
                alpha = float(np.clip((x_cop - pr[0]) / (pf[0] - pr[0]), 0.0, 1.0))
            else:
                alpha = 0.5
            M_res = M - _cross(pf, alpha * F) - _cross(pr, (1 - alpha) * F)
            for i, share in ((i_f, alpha), (i_r, 1.0 - alpha)):
                # foot frame wrench about the sensor origin -> world -> sensor (MuJoCo site) frame
                body = self.foot_bodies[k]
                Rb = d.xmat[body].reshape(3, 3)
                Rs = d.site_xmat[s.shoe_site[i]].reshape(3, 3)
                out[i, :3] = Rs.T @ (Rb @ (share * F))
                out[i, 3:] = Rs.T @ (Rb @ (share * M_res))
        return out
