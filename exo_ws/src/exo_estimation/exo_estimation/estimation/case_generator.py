"""Synthetic estimator cases by exact inverse dynamics (Pinocchio RNEA), for tests and benchmarks.

The motion (an overhead-work-like trial, seed 003 §III):
- pelvis (floating base) tilted forward and swaying: `base(t) = M0 exp(xi(t))`, xi smooth sines;
  base twist (LOCAL) and its derivative from central differences of `log6(M(t)^-1 M(t +- h))`
  (h = 1e-4 s: the twist/acceleration are O(h^2) approximations of the pose derivative; the
  dynamics below are computed from exactly these values, so the case stays self-consistent);
- upper body: both shoulders elevated (the shoulder axis/sign raising the hand highest is
  found from the model), elbows, spine and neck moving with analytic sines (exact s, ds, dds);
- feet fixed in the world: each leg has 6 free joints (hip x/y/z, knee y, ankle x/y; knee z,
  ankle z and ball-of-foot held at 0) solved per frame by Newton so that the foot pose stays
  at its t = 0 pose; leg velocities and accelerations from the foot constraint
  `J_leg ds_leg = -J_rest nu_rest`, `J_leg dds_leg = -(J_rest a_rest + Jdot nu)` (exact);
- external wrenches: the tool payload (0.66 kg point mass in RightHand, `-(I_c a^g + v x* I_c v)`),
  an unmeasured left-hand support force (pure force at a point of LeftHand, pushing up/back from
  the screen frame), PAEXO-like pure forces at points of RightUpperArm, LeftUpperArm (up, ~30-45 N)
  and Pelvis (the belt reaction, down); the feet carry the rest.
- Foot split rule: RNEA with the hand/exo wrenches gives the base wrench W that the feet must
  supply (tau[:6] in base coordinates); the left foot carries `lam(t) W` and the right foot
  `(1 - lam(t)) W`, each transported to its own link origin (lam = 0.5 + 0.15 sin(2 pi 0.3 t)).
  Then RNEA with all wrenches has tau[:6] = 0 (checked) and gives `tau_true`.
- IMU proper accelerations `R_s^T (p_ddot_s - g)` and gyros from the kinematics at the model's
  IMU poses; optional Gaussian noise with the default covariances of `EstimatorParams`.
`main(argv)`: `exo make-case --urdf U --frames N --out CASE.npz [--noise] [--seed S]`.
"""
from __future__ import annotations

import argparse
import os
import sys

import numpy as np
import pinocchio as pin

from exo_estimation.estimation.case_io import write_case
from exo_estimation.estimation.params import EstimatorParams
from exo_estimation.model.human_model import HumanModel
from exo_estimation.model.resolve import resolve_urdf

LEG_FREE = ("Hip_rotx", "Hip_roty", "Hip_rotz", "Knee_roty", "Ankle_rotx", "Ankle_roty")
EXO_LINKS = ("RightUpperArm", "LeftUpperArm", "Pelvis")
TOOL_MASS = 0.66


def _sine(t, c, a, f, ph):
    w = 2 * np.pi * f
    return c + a * np.sin(w * t + ph), a * w * np.cos(w * t + ph), -a * w * w * np.sin(w * t + ph)


class _Motion:
    def __init__(self, hm: HumanModel):
        self.hm = hm
        m = hm.model
        self.m, self.d = m, m.createData()
        names = hm.joint_names
        self.idx = {j: k for k, j in enumerate(names)}
        lo, hi = hm.joint_lower_limits(), hm.joint_upper_limits()
        self.lo, self.hi = lo, hi
        self.legs = {}
        for side in ("Left", "Right"):
            free = [self.idx[f"j{side}{j}"] for j in LEG_FREE]
            self.legs[side] = np.array(free)
        self.leg_all = np.array([k for k, j in enumerate(names) if any(x in j for x in ("Hip", "Knee", "Ankle", "BallFoot"))])
        # upper-body sines: (centre, amplitude, frequency Hz, phase) per joint
        self.sines = {}
        for side in ("Left", "Right"):
            jn, sign = self._elevation_joint(side)
            c = 1.4 if side == "Right" else 1.2
            self.sines[jn] = (sign * c, sign * 0.15, 0.5, 0.3 if side == "Right" else 1.1)
            for j in ("Elbow_roty", "Elbow_rotz", "Wrist_rotx"):
                k = self.idx[f"j{side}{j}"]
                mid = 0.5 * (lo[k] + hi[k])
                self.sines[names[k]] = (0.3 * mid, 0.1, 0.7, 0.5)
        for j, a in (("jL5S1_roty", 0.08), ("jL4L3_roty", 0.05), ("jT9T8_rotx", 0.04), ("jC1Head_roty", 0.1),
                     ("jT1C7_rotz", 0.1), ("jL1T12_rotx", 0.03)):
            if j in self.idx:
                self.sines[j] = (0.0, a, 0.4, 0.2)
        self.knee0 = {}
        for side in ("Left", "Right"):
            k = self.idx[f"j{side}Knee_roty"]
            self.knee0[side] = 0.6 if hi[k] > 0.6 else -0.6
        self.M0 = pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.12, 0.0), np.array([0.0, 0.0, 1.0]))
        self.foot_fid = {s: hm.link_frame_id(f"{s}Foot") for s in ("Left", "Right")}
        self.s_prev = None
        self.foot_ref = None

    def _elevation_joint(self, side: str):
        """Shoulder joint and sign that raise the hand highest (overhead posture)."""
        m, d = self.m, self.d
        hand = self.hm.link_frame_id(f"{side}Hand")
        best = None
        for ax in ("rotx", "roty", "rotz"):
            jn = f"j{side}Shoulder_{ax}"
            k = self.idx[jn]
            for sign in (1.0, -1.0):
                ang = sign * 1.4
                if not (self.lo[k] <= ang <= self.hi[k]):
                    continue
                q = pin.neutral(m)
                q[7 + k] = ang
                pin.framesForwardKinematics(m, d, q)
                z = d.oMf[hand].translation[2]
                if best is None or z > best[0]:
                    best = (z, jn, sign)
        return best[1], best[2]

    def base(self, t: float) -> pin.SE3:
        xi = np.array([0.02 * np.sin(2 * np.pi * 0.3 * t), 0.03 * np.sin(2 * np.pi * 0.4 * t + 0.5),
                       -0.02 + 0.01 * np.sin(2 * np.pi * 0.5 * t),
                       0.05 * np.sin(2 * np.pi * 0.4 * t + 0.5), 0.06 * np.sin(2 * np.pi * 0.35 * t), 0.04 * np.sin(2 * np.pi * 0.25 * t)])
        return self.M0 * pin.exp6(xi)

    def base_derivatives(self, t: float, h: float = 1e-4):
        M = self.base(t)
        xp = pin.log6(M.inverse() * self.base(t + h)).vector
        xm = pin.log6(M.inverse() * self.base(t - h)).vector
        return M, (xp - xm) / (2 * h), (xp + xm) / (h * h)

    def state(self, t: float):
        m, d, hm = self.m, self.d, self.hm
        n = hm.n_joints
        s, ds, dds = np.zeros(n), np.zeros(n), np.zeros(n)
        for jn, (c, a, f, ph) in self.sines.items():
            k = self.idx[jn]
            s[k], ds[k], dds[k] = _sine(t, c, a, f, ph)
        M, vb, ab = self.base_derivatives(t)
        if self.s_prev is None:
            for side in ("Left", "Right"):
                s[self.idx[f"j{side}Knee_roty"]] = self.knee0[side]
                s[self.idx[f"j{side}Ankle_roty"]] = -0.5 * self.knee0[side]
            q = self._q(M, s)
            pin.framesForwardKinematics(m, d, q)
            self.foot_ref = {k: d.oMf[f].copy() for k, f in self.foot_fid.items()}
        else:
            s[self.leg_all] = self.s_prev[self.leg_all]
            for side in ("Left", "Right"):
                self._solve_leg(side, M, s)
        q = self._q(M, s)
        self.s_prev = s.copy()
        nu = np.concatenate([vb, ds])
        a = np.concatenate([ab, dds])
        # leg velocities / accelerations from the fixed-foot constraints
        pin.computeJointJacobians(m, d, q)
        for side in ("Left", "Right"):
            cols = 6 + self.legs[side]
            fid = self.foot_fid[side]
            J = pin.getFrameJacobian(m, d, fid, pin.ReferenceFrame.LOCAL)
            nu[cols] = 0.0
            nu[cols] = np.linalg.solve(J[:, cols], -J @ nu)
        for side in ("Left", "Right"):
            cols = 6 + self.legs[side]
            fid = self.foot_fid[side]
            a[cols] = 0.0
            pin.forwardKinematics(m, d, q, nu, a)
            acc = pin.getFrameAcceleration(m, d, fid, pin.ReferenceFrame.LOCAL).vector
            J = pin.getFrameJacobian(m, d, fid, pin.ReferenceFrame.LOCAL)
            a[cols] = np.linalg.solve(J[:, cols], -acc)
        return q, nu, a

    def _q(self, M, s):
        quat = pin.Quaternion(M.rotation).coeffs()  # x, y, z, w
        return np.concatenate([M.translation, quat, s])

    def _solve_leg(self, side, M, s):
        m, d = self.m, self.d
        fid = self.foot_fid[side]
        cols = self.legs[side]
        err = np.full(6, np.inf)
        for _ in range(50):
            q = self._q(M, s)
            pin.framesForwardKinematics(m, d, q)
            err = pin.log6(d.oMf[fid].inverse() * self.foot_ref[side]).vector
            if np.linalg.norm(err) < 1e-11:
                return
            pin.computeJointJacobians(m, d, q)
            J = pin.getFrameJacobian(m, d, fid, pin.ReferenceFrame.LOCAL)[:, 6 + cols]
            s[cols] += np.linalg.lstsq(J, err, rcond=None)[0]
        raise RuntimeError(f"case generator: {side} leg IK did not converge (foot error {np.linalg.norm(err):.3g})")


def _force_vec(fs: pin.StdVec_Force, m: pin.Model):
    return fs


def generate_case(hm: HumanModel, n_frames: int = 30, rate: float = 60.0, noise: bool = False,
                  seed: int = 0, exo: bool = True, left_hand_support: bool = True,
                  payload_mass: float = TOOL_MASS, payload_point=(0.0, 0.0, -0.05),
                  params: EstimatorParams | None = None) -> dict:
    """The case dict (keys of docs/formats/estimator-case.md), frames at `rate` Hz."""
    P = params or EstimatorParams()
    rng = np.random.default_rng(seed)
    mo = _Motion(hm)
    m, d = hm.model, hm.create_data()
    g = np.asarray(P.gravity)
    nb = m.njoints - 1
    T = int(n_frames)
    n = hm.n_joints
    imus = hm.imus
    K = len(imus)
    contact = ("LeftFoot", "RightFoot")
    hand_links = ("LeftHand", "RightHand")
    hand_pts = np.array([[0.0, 0.0, -0.06], list(payload_point)])
    exo_pts = np.array([[0.0, 0.0, -0.12], [0.0, 0.0, -0.12], [-0.1, 0.0, 0.0]])
    out = {k: [] for k in ("t", "base_pos", "base_quat_xyzw", "base_twist", "base_acc", "s", "ds", "dds",
                           "imu_acc", "imu_gyro", "contact_wrenches", "exo_forces", "tau", "hands")}
    link_body = {l: hm.link_joint_id(l) for l in contact + hand_links + EXO_LINKS}
    link_pl = {l: hm.joint_H_link(l) for l in link_body}
    for f in range(T):
        t = f / rate
        q, nu, a = mo.state(t)
        pin.forwardKinematics(m, d, q, nu, a)
        # IMU readings now: pin.rnea with external forces does not leave data.a usable
        acc, gyro = np.zeros((K, 3)), np.zeros((K, 3))
        for k, imu in enumerate(imus):
            X = imu.joint_H_sensor
            vs, as_ = X.actInv(d.v[imu.joint_id]), X.actInv(d.a[imu.joint_id])
            R = d.oMi[imu.joint_id].rotation @ X.rotation
            acc[k] = as_.linear + np.cross(vs.angular, vs.linear) - R.T @ g
            gyro[k] = vs.angular
        fext = [np.zeros(6) for _ in range(m.njoints)]  # joint frames

        def add_link_wrench(link, w_link):
            fext[link_body[link]] += link_pl[link].act(pin.Force(w_link)).vector

        def link_R(link):
            return d.oMi[link_body[link]].rotation @ link_pl[link].rotation

        hands = np.zeros((2, 6))
        # tool payload: point mass at payload_point in RightHand, -(I_c a^g + v x* I_c v)
        if payload_mass > 0:
            jid = link_body["RightHand"]
            c_joint = link_pl["RightHand"].act(np.asarray(payload_point, dtype=float))
            I_c = pin.Inertia(payload_mass, c_joint, np.zeros((3, 3)))
            vj = d.v[jid]
            ag = d.a[jid] - d.oMi[jid].actInv(pin.Motion(g, np.zeros(3)))
            f_pl = -(I_c * ag + vj.cross(I_c * vj))
            fext[jid] += f_pl.vector
            hands[1] = link_pl["RightHand"].actInv(f_pl).vector
        if left_hand_support:
            Fw = np.array([-4.0 + 1.5 * np.sin(2 * np.pi * 0.6 * t), 1.0 * np.cos(2 * np.pi * 0.4 * t),
                           18.0 + 4.0 * np.sin(2 * np.pi * 0.5 * t + 0.3)])
            Fl = link_R("LeftHand").T @ Fw
            w = np.concatenate([Fl, np.cross(hand_pts[0], Fl)])
            add_link_wrench("LeftHand", w)
            hands[0] = w
        exo_f = np.zeros((3, 3))
        if exo:
            up_r = 35.0 + 10.0 * np.sin(2 * np.pi * 0.5 * t + 0.3)
            up_l = 30.0 + 8.0 * np.sin(2 * np.pi * 0.5 * t + 1.1)
            exo_f[0] = [2.0, 0.0, up_r]
            exo_f[1] = [2.0, 0.0, up_l]
            exo_f[2] = [-4.0, 0.0, -(up_r + up_l) * 0.9]
            for k, link in enumerate(EXO_LINKS):
                Fl = link_R(link).T @ exo_f[k]
                add_link_wrench(link, np.concatenate([Fl, np.cross(exo_pts[k], Fl)]))
        fv = pin.StdVec_Force()
        for w in fext:
            fv.append(pin.Force(w))
        tau0 = pin.rnea(m, d, q, nu, a, fv).copy()
        W = tau0[:6]
        lam = 0.5 + 0.15 * np.sin(2 * np.pi * 0.3 * t)
        cw = np.zeros((2, 6))
        for k, (link, share) in enumerate(zip(contact, (lam, 1 - lam))):
            jid = link_body[link]
            base_M_foot = d.oMi[1].actInv(d.oMi[jid])
            f_joint = base_M_foot.actInv(pin.Force(share * W))
            fv[jid] = pin.Force(fv[jid].vector + f_joint.vector)
            cw[k] = link_pl[link].actInv(f_joint).vector
        tau = pin.rnea(m, d, q, nu, a, fv).copy()
        if np.abs(tau[:6]).max() > 1e-8:
            raise RuntimeError(f"case generator: base residual {np.abs(tau[:6]).max():.3g} (foot split)")
        out["t"].append(t)
        out["base_pos"].append(q[:3])
        out["base_quat_xyzw"].append(q[3:7])
        out["base_twist"].append(nu[:6])
        out["base_acc"].append(a[:6])
        out["s"].append(q[7:])
        out["ds"].append(nu[6:])
        out["dds"].append(a[6:])
        out["imu_acc"].append(acc)
        out["imu_gyro"].append(gyro)
        out["contact_wrenches"].append(cw)
        out["exo_forces"].append(exo_f)
        out["tau"].append(tau[6:])
        out["hands"].append(hands)
    arr = {k: np.array(v) for k, v in out.items()}
    case = {
        "urdf": os.path.abspath(hm.urdf_path) if hm.urdf_path else "",
        "base_link": hm.base_link,
        "gravity": g.copy(),
        "t": arr["t"],
        "joint_names": np.array(hm.joint_names),
        "base_pos": arr["base_pos"], "base_quat_xyzw": arr["base_quat_xyzw"],
        "base_twist": arr["base_twist"], "base_acc": arr["base_acc"],
        "s": arr["s"], "ds": arr["ds"], "dds": arr["dds"].copy(),
        "imu_links": np.array([i.link for i in imus]), "imu_names": np.array([i.name for i in imus]),
        "imu_link_H_sensor": np.array([i.link_H_sensor.homogeneous for i in imus]).reshape(K, 4, 4),
        "imu_acc": arr["imu_acc"].copy(), "imu_gyro": arr["imu_gyro"],
        "contact_links": np.array(contact), "contact_wrenches": arr["contact_wrenches"].copy(),
        "contact_wrench_frame": "link",
        "tau_true": arr["tau"],
        "contact_wrenches_true": arr["contact_wrenches"],
        "hand_wrench_links": np.array(hand_links), "hand_wrenches_true": arr["hands"], "hand_points": hand_pts,
    }
    if exo:
        case.update({"exo_links": np.array(EXO_LINKS), "exo_points": exo_pts,
                     "exo_forces": arr["exo_forces"].copy(), "exo_force_frame": "world",
                     "exo_forces_true": arr["exo_forces"]})
    if payload_mass > 0:
        case.update({"payload_links": np.array(["RightHand"]), "payload_masses": np.array([payload_mass]),
                     "payload_points": np.array([payload_point], dtype=float)})
    if noise:
        add_noise(case, P, rng)
    return case


def add_noise(case: dict, P: EstimatorParams, rng: np.random.Generator) -> None:
    """Gaussian noise with the covariances of `P` on the IMUs, joint accelerations, shoes, exo."""
    case["imu_acc"] = case["imu_acc"] + rng.normal(scale=np.sqrt(P.accelerometer_cov), size=case["imu_acc"].shape)
    case["dds"] = case["dds"] + rng.normal(scale=np.sqrt(P.joint_acc_cov), size=case["dds"].shape)
    case["contact_wrenches"] = case["contact_wrenches"] + rng.normal(size=case["contact_wrenches"].shape) * np.sqrt(P.foot_ft_cov)
    if "exo_forces" in case:
        case["exo_forces"] = case["exo_forces"] + rng.normal(scale=np.sqrt(P.exo_force_cov), size=case["exo_forces"].shape)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="exo make-case", description=__doc__.split("\n")[0])
    ap.add_argument("--urdf", required=True, help="path, package:// URI or subject name (exoSubject01)")
    ap.add_argument("--frames", type=int, default=120)
    ap.add_argument("--rate", type=float, default=60.0)
    ap.add_argument("--out", required=True)
    ap.add_argument("--noise", action="store_true")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--no-exo", action="store_true")
    ap.add_argument("--no-left-hand", action="store_true", help="no unmeasured left-hand support force")
    ap.add_argument("--payload", type=float, default=TOOL_MASS, help="tool mass in RightHand, kg (0: none)")
    args = ap.parse_args(argv)
    try:
        hm = HumanModel.from_urdf(resolve_urdf(args.urdf))
    except Exception as exc:  # ModelError
        print(f"exo make-case: {exc}", file=sys.stderr)
        return 1
    case = generate_case(hm, args.frames, args.rate, noise=args.noise, seed=args.seed, exo=not args.no_exo,
                         left_hand_support=not args.no_left_hand, payload_mass=args.payload)
    write_case(args.out, case)
    print(f"wrote {args.out}: {args.frames} frames, {hm.n_joints} joints", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
