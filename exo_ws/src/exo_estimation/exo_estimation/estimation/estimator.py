"""`Estimator`: the stack-of-tasks MAP joint-torque estimator, one frame at a time (seed 003 §II-D).

    est = Estimator(HumanModel.from_urdf(path), EstimatorParams(), mode="sot", session="WE")
    out = est.estimate(EstimatorFrame(...))        # -> TorqueEstimate

Modes: "sot" = Task 1 (unmeasured hand wrench from the centroidal constraint, `task1`) then
Task 2 (the sparse MAP, `task2`) with Task 1's output as wrench measurements; "task2" = the MAP
alone, every link without a measurement assumed wrench-free. Sessions (eq. 11-12): "NE" uses the
IMUs and the shoes; "WE" adds the exoskeleton (PAEXO) forces. The known payload (the 0.66 kg tool)
is always a wrench measurement computed from the hand's motion (`payload`).

Sensor groups that are missing from a frame are removed from the estimate and reported in
`TorqueEstimate.degraded` (an IMU that is absent gets zero weight; an expected contact link
without a measurement becomes an unknown wrench, which Task 1 may then find not identifiable).
The workspace (kinematics, sparse pattern) is allocated once in the constructor.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np
import pinocchio as pin

from exo_estimation.errors import MeasurementError, ModelError, NotIdentifiable
from exo_estimation.estimation.frame import EstimatorFrame, validate
from exo_estimation.estimation.ground_contact import ContactDetector, split_ground_wrench
from exo_estimation.estimation.kinematics_terms import FrameKinematics, cross
from exo_estimation.estimation.metrics import effort, relative_error
from exo_estimation.estimation.params import EstimatorParams
from exo_estimation.estimation.payload import payload_wrench
from exo_estimation.estimation.task1 import centroidal_maps, solve_task1
from exo_estimation.estimation.task2 import Task2Solver
from exo_estimation.estimation.task2_tree import TreeTask2Solver
from exo_estimation.model.human_model import HumanModel

MODES = ("sot", "task2")
SESSIONS = ("NE", "WE")
GROUPS = ("accelerometers", "shoes", "exo")


@dataclass
class TorqueEstimate:
    """Result of one frame. Joint arrays are in `joint_names` order (the model's order).

    tau (N m), tau_var ((N m)^2, None if not requested), ext_wrenches (L,6) [N; N m] on
    `ext_wrench_links` in link frames about the link origin, task1_wrenches: the Task 1 estimates
    of the unmeasured links, effort_whole_body / effort_area (N m, eq. 18-19), relative_error
    (eq. 17) per sensor group, degraded: the sensor groups removed from this frame.
    """

    t: float
    joint_names: tuple[str, ...]
    tau: np.ndarray
    tau_var: np.ndarray | None
    body_area: tuple[str, ...]
    ext_wrench_links: tuple[str, ...]
    ext_wrenches: np.ndarray
    task1_wrenches: dict[str, np.ndarray]
    effort_whole_body: float
    effort_area: dict[str, float]
    relative_error: dict[str, float]
    mode: str
    session: str
    degraded: tuple[str, ...] = ()
    contact_source: str = "shoes"          # "shoes" (measured) or "estimated" (ground_contact.py)
    feet_in_contact: tuple[str, ...] = ()  # with estimated contacts: the feet that took the ground wrench
    solve_time_s: float = 0.0
    joint_wrenches: np.ndarray | None = field(default=None, repr=False)  # (n,6) body frames

    def torques_for(self, names: Sequence[str]) -> np.ndarray:
        idx = {j: k for k, j in enumerate(self.joint_names)}
        try:
            return self.tau[[idx[str(n)] for n in names]]
        except KeyError as exc:
            raise MeasurementError("joint_names", f"unknown joint {exc}") from None


def _se3(x) -> pin.SE3:
    if isinstance(x, pin.SE3):
        return x
    H = np.asarray(x, dtype=float)
    if H.shape != (4, 4) or not np.all(np.isfinite(H)):
        raise MeasurementError("imu_link_H_sensor", f"expected a finite 4x4 transform, got shape {H.shape}")
    return pin.SE3(H[:3, :3], H[:3, 3])


class Estimator:
    """See the module docstring. `imus`: sequence of (link, link_H_sensor 4x4 or pin.SE3)
    (default: the model's 17 IMUs); `contact_links`: links whose wrench is expected measured;
    `solver`: "tree" (block elimination along the kinematic tree, `task2_tree`, the default) or
    "sparse" (SuperLU on the assembled 924 x 924 information matrix, `task2`); same MAP."""

    def __init__(self, model: HumanModel, params: EstimatorParams | None = None, mode: str = "sot",
                 session: str = "WE", imus: Sequence[tuple[str, object]] | None = None,
                 contact_links: Sequence[str] = ("LeftFoot", "RightFoot"), solver: str = "tree"):
        self.hm = model
        self.params = params or EstimatorParams()
        self.mode = self._check_mode(mode)
        self.session = self._check_session(session)
        m = model.model
        self.nb = m.njoints - 1
        self.body_links = tuple(self._body_link(i) for i in range(1, m.njoints))
        self._body_of_link: dict[str, int] = {}
        self._link_dual: dict[str, np.ndarray] = {}
        self._link_R: dict[str, np.ndarray] = {}
        if imus is None:
            imus = [(imu.link, imu.link_H_sensor) for imu in model.imus]
        self.imu_links = tuple(str(link) for link, _ in imus)
        self.imu_names = tuple(imu.name for imu in model.imus) if len(imus) == len(model.imus) else ()
        bodies, Rs, ps = [], [], []
        for link, H in imus:
            b = self.body_of(link, "imu_links")
            JH = model.joint_H_link(link) * _se3(H)
            bodies.append(b), Rs.append(JH.rotation), ps.append(JH.translation)
        self.contact_links = tuple(contact_links)
        for c in self.contact_links:
            self.body_of(c, "contact_links")
        self.kin = FrameKinematics(model)
        self._joint_idx_cache: dict = {}
        self._imu_cache: dict = {}
        self._links_cache: dict = {}
        if solver not in ("tree", "sparse"):
            raise MeasurementError("solver", f"must be 'tree' or 'sparse', got {solver!r}")
        cls = TreeTask2Solver if solver == "tree" else Task2Solver
        self.task2 = cls(model, bodies, Rs, ps, self.params)
        areas = model.body_areas
        self._area_idx = np.array([areas.index(model.body_area[j]) for j in model.joint_names])
        self._body_area = tuple(model.body_area[j] for j in model.joint_names)
        self._g = np.asarray(self.params.gravity, dtype=float)
        self._mass = model.total_mass
        self._mg6 = np.concatenate([self._mass * self._g, np.zeros(3)])
        self._payload_bodies = {}
        for p in self.params.payloads:
            self.body_of(p.link, "payloads.link")
        for u in self.params.unknown_wrench_links:
            self.body_of(u, "unknown_wrench_links")
        self.contact_detector = None
        if self.params.ground_contacts == "estimated":
            self.contact_detector = ContactDetector(self.params.contact_height_tol, self.params.contact_speed_tol)
            self._sole = []  # (foot body, sole point in the foot's joint frame): the FootSole frame if any
            for foot in self.contact_links:
                sole = foot + "Sole" if foot + "Sole" in model.link_names else foot
                self._sole.append((self.body_of(foot, "contact_links"),
                                   np.asarray(model.joint_H_link(sole).translation, dtype=float)))

    # ------------------------------------------------------------------ names
    def _body_link(self, joint_id: int) -> str:
        for f in self.hm.model.frames:
            if f.type == pin.FrameType.BODY and f.parentJoint == joint_id and f.placement.isIdentity():
                return f.name
        raise ModelError(f"no link frame for joint '{self.hm.model.names[joint_id]}'")

    def body_of(self, link: str, field_name: str) -> int:
        link = str(link)
        if link not in self._body_of_link:
            try:
                jid = self.hm.link_joint_id(link)
                jHl = self.hm.joint_H_link(link)
            except ModelError:
                raise MeasurementError(field_name, f"unknown link '{link}'") from None
            self._body_of_link[link] = jid - 1
            self._link_dual[link] = jHl.toDualActionMatrix()
            self._link_R[link] = jHl.rotation
        return self._body_of_link[link]

    @staticmethod
    def _check_mode(mode: str) -> str:
        if mode not in MODES:
            raise MeasurementError("mode", f"must be one of {MODES}, got {mode!r}")
        return mode

    @staticmethod
    def _check_session(session: str) -> str:
        if session not in SESSIONS:
            raise MeasurementError("session", f"must be one of {SESSIONS}, got {session!r}")
        return session

    # ------------------------------------------------------------------ helpers
    def link_rotation(self, link: str) -> np.ndarray:
        """World rotation of a link frame in the current frame's kinematics."""
        return self.kin.oR[self._body_of_link[link]] @ self._link_R[link]

    def _to_body(self, link: str, w_link: np.ndarray) -> np.ndarray:
        return self._link_dual[link] @ w_link

    def _links(self, links, field_name: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Body indices (e,), joint<-link wrench transforms (e,6,6) and link rotations in their
        joint frames (e,3,3) of a list of link names (cached per list; unknown names raise
        MeasurementError(field_name))."""
        key = (field_name, tuple(links))
        hit = self._links_cache.get(key)
        if hit is None:
            names = [str(l) for l in links]
            bodies = np.array([self.body_of(l, field_name) for l in names], dtype=int)
            hit = (bodies, np.array([self._link_dual[l] for l in names]), np.array([self._link_R[l] for l in names]))
            self._links_cache[key] = hit
        return hit

    def _from_body(self, link: str, w_body: np.ndarray) -> np.ndarray:
        return np.linalg.solve(self._link_dual[link], w_body)

    def _joint_index(self, names) -> np.ndarray | None:
        """Model indices of the frame's joint columns (cached per name list)."""
        if names is None:
            return None
        raw = names if isinstance(names, tuple) else tuple(names)
        hit = self._joint_idx_cache.get(raw, False)
        if hit is False:
            key = tuple(str(n) for n in raw)
            try:
                idx = self.hm.joint_indices(key)
            except ModelError as exc:
                raise MeasurementError("joint_names", str(exc)) from None
            if len(set(idx.tolist())) != len(idx):
                raise MeasurementError("joint_names", "duplicate joint names")
            # None when the columns are already in model order (no scatter needed)
            hit = None if np.array_equal(idx, np.arange(self.hm.n_joints)) else idx
            self._joint_idx_cache[raw] = hit
        return hit

    def _state(self, x: dict, frame: EstimatorFrame):
        """Pinocchio q, nu and (if the base acceleration is known) nu_dot; joints not listed are 0."""
        idx = self._joint_index(frame.joint_names)
        n = self.hm.n_joints

        def scatter(values):
            if idx is None:
                return values
            out = np.zeros(n)
            out[idx] = values
            return out

        quat = x["base_quat_xyzw"]
        q = np.concatenate([x["base_pos"], quat / np.sqrt(quat @ quat), scatter(x["s"])])
        nu = np.concatenate([x["base_twist"], scatter(x["ds"])])
        dds = scatter(x["dds"])
        a = None if x["base_acc"] is None else np.concatenate([x["base_acc"], dds])
        return q, nu, a, dds

    def _imu_slots(self, links) -> tuple[np.ndarray, np.ndarray]:
        raw = links if isinstance(links, tuple) else tuple(links)
        hit = self._imu_cache.get(raw)
        if hit is None:
            key = tuple(str(l) for l in raw)
            pos = {l: i for i, l in enumerate(self.imu_links)}
            pos.update({nm: i for i, nm in enumerate(self.imu_names)})
            slots = []
            for l in key:
                if l not in pos:
                    raise MeasurementError("imu_links", f"unknown IMU or IMU link '{l}'")
                slots.append(pos[l])
            if len(set(slots)) != len(slots):
                raise MeasurementError("imu_links", "two readings for the same IMU")
            w = np.zeros(len(self.imu_links))
            w[slots] = 1.0
            hit = (np.asarray(slots, dtype=int), w)
            self._imu_cache[raw] = hit
        return hit

    # ------------------------------------------------------------------ estimation
    def estimate(self, frame: EstimatorFrame, mode: str | None = None, session: str | None = None,
                 want_var: bool = True) -> TorqueEstimate:
        t0 = time.perf_counter()
        mode = self.mode if mode is None else self._check_mode(mode)
        session = self.session if session is None else self._check_session(session)
        P = self.params
        x = validate(frame, self.hm.n_joints)
        q, nu, a, dds = self._state(x, frame)
        needs_acc = mode == "sot" or bool(P.payloads)
        if needs_acc and a is None:
            raise MeasurementError("base_acc", "the base acceleration is required for Task 1 and the payload")
        estimated = self.contact_detector is not None and len(frame.contact_links) == 0
        if estimated and a is None:
            raise MeasurementError("base_acc", "the base acceleration is required to estimate the ground contacts")
        kin = self.kin.update(q, nu, a if (needs_acc or estimated) else None, centroidal=mode == "sot" or estimated)
        nb = self.nb
        degraded: list[str] = []

        # -- external wrench measurements, body frames (sum of sources, variances add)
        Y = np.zeros((nb, 6))
        V = np.full((nb, 6), P.unmeasured_wrench_cov)
        measured = np.zeros(nb, dtype=bool)
        shoe_bodies: list[int] = []
        if len(frame.contact_links):
            bodies, duals, Rlk = self._links(frame.contact_links, "contact_links")
            w = x["contact_wrenches"]
            if frame.contact_wrench_frame == "mixed":
                w = _rotate_T(kin.oR[bodies] @ Rlk, w)
            wb = (duals @ w[:, :, None])[:, :, 0]
            ft = np.asarray(P.foot_ft_cov, dtype=float)
            shoe_bodies = bodies.tolist()
            for k, b in enumerate(shoe_bodies):
                self._add(Y, V, measured, b, wb[k], ft)
        missing_contacts = [c for c in self.contact_links if c not in frame.contact_links]
        if missing_contacts and not estimated:
            degraded.append("shoes")
        exo_bodies: list[int] = []
        if session == "WE":
            if len(frame.exo_links) == 0:
                degraded.append("exo")
            else:
                bodies, duals, Rlk = self._links(frame.exo_links, "exo_links")
                world = frame.exo_force_frame == "world"
                Rl = kin.oR[bodies] @ Rlk if world else None
                if "exo_wrenches" in x:
                    w = x["exo_wrenches"]
                    if world:
                        w = _rotate_T(Rl, w)
                else:
                    f = x["exo_forces"]
                    if world:
                        f = (f[:, None, :] @ Rl)[:, 0, :]
                    w = np.concatenate([f, cross(x["exo_points"], f)], axis=1)
                wb = (duals @ w[:, :, None])[:, :, 0]
                ec = P.exo_cov6()
                exo_bodies = bodies.tolist()
                for k, b in enumerate(exo_bodies):
                    self._add(Y, V, measured, b, wb[k], ec)
        for p in P.payloads:
            b = self._body_of_link[p.link]
            jd = kin.data
            wl = payload_wrench(p.mass, np.asarray(p.point), self.link_rotation(p.link),
                                _link_motion(jd.v[b + 1], self._link_dual[p.link]),
                                _link_motion(jd.a[b + 1], self._link_dual[p.link]), self._g)
            self._add(Y, V, measured, b, self._to_body(p.link, wl), np.full(6, P.payload_cov))
        feet_on: tuple[str, ...] = ()
        if estimated:
            feet_on = self._estimated_ground(frame, kin, Y, V, measured)
            missing_contacts = []
        unknown = [self._body_of_link[c] for c in missing_contacts]
        unknown += [self._body_of_link[u] for u in P.unknown_wrench_links
                    if not measured[self._body_of_link[u]] and self._body_of_link[u] not in unknown]

        # -- Task 1
        task1_wrenches: dict[str, np.ndarray] = {}
        if mode == "sot":
            d = kin.data
            Pv = V.copy()
            Yt = Y.copy()
            for u in unknown:
                Pv[u] = P.unknown_wrench_prior_cov
                Yt[u] = 0.0
            A = centroidal_maps(kin.oR, kin.op, d.com[0])
            b = d.dhg.vector - self._mg6
            r1 = solve_task1(A, Yt, Pv, b, P.centroidal_cov, tuple(unknown), self.body_links)
            for u in unknown:
                Y[u] = r1.wrenches[u]
                V[u] = P.task1_wrench_cov
                task1_wrenches[self.body_links[u]] = r1.wrenches[u].copy()
        else:
            for u in missing_contacts:
                V[self._body_of_link[u]] = np.inf

        # -- IMUs present in this frame
        K = len(self.imu_links)
        slots, wimu = self._imu_slots(frame.imu_links)
        acc = np.zeros((K, 3))
        acc[slots] = x["imu_acc"]
        if len(slots) < K:
            degraded.append("accelerometers")

        # -- Task 2
        r2 = self.task2.solve(kin, nu[6:], dds, acc, wimu, Y, V, want_var=want_var)

        ext = r2.f_ext.copy()
        on = wimu > 0
        rel = {
            "accelerometers": relative_error(acc[on], self.task2.predicted_imu(kin, r2.alpha)[on]),
            "shoes": relative_error(Y[shoe_bodies], r2.f_ext[shoe_bodies]) if shoe_bodies else float("nan"),
            "exo": relative_error(Y[exo_bodies], r2.f_ext[exo_bodies]) if exo_bodies else float("nan"),
        }
        wb_eff, area_eff = effort(r2.tau, self._area_idx, self.hm.body_areas)
        return TorqueEstimate(
            t=float(frame.t), joint_names=self.hm.joint_names, tau=r2.tau, tau_var=r2.tau_var,
            body_area=self._body_area,
            ext_wrench_links=self.body_links, ext_wrenches=ext, task1_wrenches=task1_wrenches,
            effort_whole_body=wb_eff, effort_area=area_eff, relative_error=rel, mode=mode,
            session=session, degraded=tuple(degraded), contact_source="estimated" if estimated else "shoes",
            feet_in_contact=feet_on, solve_time_s=time.perf_counter() - t0, joint_wrenches=r2.f)

    def _estimated_ground(self, frame, kin, Y, V, measured) -> tuple[str, ...]:
        """Without shoes: the feet's wrenches from the centroidal equations and the contact state
        (ground_contact.py), entered as measurements with `estimated_contact_cov`. Every other
        external wrench must be known (NotIdentifiable names the ones that are not)."""
        P = self.params
        others = [u for u in P.unknown_wrench_links if u not in self.contact_links and not measured[self._body_of_link[u]]]
        if others:
            raise NotIdentifiable(
                f"estimated ground contacts: the feet take Task 1's six centroidal equations, so no other "
                f"unmeasured wrench can be estimated ({', '.join(others)}); set unknown_wrench_links to [] "
                "or measure them")
        d = kin.data
        com = np.asarray(d.com[0], dtype=float)
        A = centroidal_maps(kin.oR, kin.op, com)
        W_g = (d.dhg.vector - self._mg6) - np.einsum("bij,bj->i", A, Y)
        bodies = [b for b, _ in self._sole]
        soles = np.array([kin.oR[b] @ p + kin.op[b] for b, p in self._sole])
        if frame.foot_contacts is not None:
            on = tuple(f in set(map(str, frame.foot_contacts)) for f in self.contact_links)
        else:
            on = self.contact_detector.update(float(frame.t), soles)
        w_com = split_ground_wrench(W_g, com, soles, on)  # world axes about the CoM
        for k, b in enumerate(bodies):
            Y[b] = np.linalg.solve(A[b], w_com[k])  # -> the foot's body frame
            V[b] = P.estimated_contact_cov
            measured[b] = True
        return tuple(f for f, c in zip(self.contact_links, on) if c)

    @staticmethod
    def _add(Y, V, measured, b, w, var):
        if measured[b]:
            Y[b] += w
            V[b] += var
        else:
            Y[b] = w
            V[b] = var
            measured[b] = True


def _rotate_T(R: np.ndarray, w: np.ndarray) -> np.ndarray:
    """[R^T f; R^T t] for (e,3,3) rotations and (e,6) wrenches."""
    return (w.reshape(-1, 2, 3) @ R).reshape(-1, 6)


def _link_motion(m_body: pin.Motion, dual_jHl: np.ndarray) -> np.ndarray:
    """Body motion (joint frame) expressed in a link frame fixed to it: X^-1 m (X^-T = dual)."""
    return dual_jHl.T @ m_body.vector
