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

from exo_estimation.errors import ExoEstimationError, MeasurementError, ModelError, NotIdentifiable
from exo_estimation.estimation.frame import EstimatorFrame, validate
from exo_estimation.estimation.ground_contact import ContactDetector, split_ground_wrench
from exo_estimation.estimation.kinematics_terms import FrameKinematics, cross
from exo_estimation.estimation.metrics import effort, relative_error
from exo_estimation.estimation.params import EstimatorParams
from exo_estimation.estimation.payload import payload_wrench_batch
from exo_estimation.estimation.task1 import centroidal_maps, check_identifiable, solve_task1_batch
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

    def _state_batch(self, xs: list, idx):
        """Pinocchio q (F,nq), nu (F,nv) and (if the base accelerations are known) nu_dot (F,nv),
        and s_ddot (F,n) of F validated frames; joints not listed are 0."""
        n = self.hm.n_joints

        def stack(key):
            v = np.stack([x[key] for x in xs])
            if idx is None:
                return v
            out = np.zeros((len(xs), n))
            out[:, idx] = v
            return out

        quat = np.stack([x["base_quat_xyzw"] for x in xs])
        qn = np.sqrt(quat[:, None, :] @ quat[:, :, None])[:, 0]
        q = np.concatenate([np.stack([x["base_pos"] for x in xs]), quat / qn, stack("s")], axis=1)
        nu = np.concatenate([np.stack([x["base_twist"] for x in xs]), stack("ds")], axis=1)
        dds = stack("dds")
        a = None if xs[0]["base_acc"] is None else np.concatenate([np.stack([x["base_acc"] for x in xs]), dds], axis=1)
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
        """One frame (the batch of one of `estimate_batch`); raises the frame's error."""
        out = self.estimate_batch([frame], mode, session, want_var)[0]
        if isinstance(out, Exception):
            raise out
        return out

    def estimate_batch(self, frames: Sequence[EstimatorFrame], mode: str | None = None, session: str | None = None,
                       want_var: bool = True) -> list:
        """F frames at once: in their order, each frame's `TorqueEstimate`, or the
        `ExoEstimationError` that prevented it (the error `estimate` raises for that frame).

        Frames of the same structure (joint, IMU, contact and exo names and frames, base
        acceleration given or not) are estimated together: one Pinocchio pass and one compiled
        elimination per frame, every numpy step once for all of them (its numbers per frame are
        those of a one-frame batch). Measured (CPU time per frame, 600 frames of the simulated 60 Hz
        session, this 2-core machine at load ~8): one frame at a time 1.5-1.8 ms (2.4-3.4 ms with
        the former numpy Task 2 assembly), batches of 32 0.71-0.78 ms; without Numba 4.0 ms one
        by one, 2.4 ms in batches of 32."""
        t0 = time.perf_counter()
        mode = self.mode if mode is None else self._check_mode(mode)
        session = self.session if session is None else self._check_session(session)
        out: list = [None] * len(frames)
        groups: dict = {}
        for i, frame in enumerate(frames):
            try:
                x = validate(frame, self.hm.n_joints)
                key = self._structure(frame, x, mode, session)
            except ExoEstimationError as exc:
                out[i] = exc
                continue
            groups.setdefault(key, []).append((i, frame, x))
        for key, members in groups.items():
            self._estimate_group(key, members, mode, session, want_var, out)
        dt = (time.perf_counter() - t0) / max(len(frames), 1)
        for r in out:
            if isinstance(r, TorqueEstimate):
                r.solve_time_s = dt
        return out

    def _structure(self, frame: EstimatorFrame, x: dict, mode: str, session: str) -> tuple:
        """What frames must share to be estimated together; raises the errors `estimate` would
        raise for this frame before any number is computed, in the same order."""
        P = self.params
        jn = frame.joint_names
        jkey = None if jn is None else (jn if isinstance(jn, tuple) else tuple(jn))
        self._joint_index(jkey)
        needs_acc = mode == "sot" or bool(P.payloads)
        if needs_acc and x["base_acc"] is None:
            raise MeasurementError("base_acc", "the base acceleration is required for Task 1 and the payload")
        contacts = tuple(frame.contact_links)
        estimated = self.contact_detector is not None and not contacts
        if estimated and x["base_acc"] is None:
            raise MeasurementError("base_acc", "the base acceleration is required to estimate the ground contacts")
        measured = set()
        if contacts:
            measured.update(self._links(contacts, "contact_links")[0].tolist())
        exo = None
        if session == "WE" and len(frame.exo_links):
            exo = (tuple(frame.exo_links), frame.exo_force_frame == "world", "exo_wrenches" in x)
            measured.update(self._links(exo[0], "exo_links")[0].tolist())
        for p in P.payloads:
            measured.add(self._body_of_link[p.link])
        if estimated:
            others = [u for u in P.unknown_wrench_links
                      if u not in self.contact_links and self._body_of_link[u] not in measured]
            if others:
                raise NotIdentifiable(
                    f"estimated ground contacts: the feet take Task 1's six centroidal equations, so no other "
                    f"unmeasured wrench can be estimated ({', '.join(others)}); set unknown_wrench_links to [] "
                    "or measure them")
        elif mode == "sot":
            missing = [self._body_of_link[c] for c in self.contact_links if c not in contacts]
            unknown = missing + [self._body_of_link[u] for u in P.unknown_wrench_links
                                 if self._body_of_link[u] not in measured and self._body_of_link[u] not in missing]
            check_identifiable(tuple(unknown), self.body_links)
        imus = tuple(frame.imu_links)
        self._imu_slots(imus)
        return (jkey, x["base_acc"] is not None, contacts, frame.contact_wrench_frame, exo, imus, estimated)

    def _estimate_group(self, key: tuple, members: list, mode: str, session: str, want_var: bool, out: list) -> None:
        """Estimate frames of one structure (`_structure`), results into `out` at their indices."""
        jkey, _, contacts, contact_frame, exo, imus, estimated = key
        P = self.params
        frames = [m[1] for m in members]
        xs = [m[2] for m in members]
        F = len(xs)
        q, nu, a, dds = self._state_batch(xs, self._joint_index(jkey))
        needs_acc = mode == "sot" or bool(P.payloads)
        pj = tuple(self._body_of_link[p.link] + 1 for p in P.payloads)
        kb = self.kin.update_batch(q, nu, a if (needs_acc or estimated) else None,
                                   centroidal=mode == "sot" or estimated, joints=pj)
        nb = self.nb
        degraded: list[str] = []

        # -- external wrench measurements, body frames (sum of sources, variances add)
        Y = np.zeros((F, nb, 6))
        V = np.full((F, nb, 6), P.unmeasured_wrench_cov)
        measured = np.zeros(nb, dtype=bool)
        shoe_bodies: list[int] = []
        if len(contacts):
            bodies, duals, Rlk = self._links(contacts, "contact_links")
            w = np.stack([x["contact_wrenches"] for x in xs])
            if contact_frame == "mixed":
                w = _rotate_T(kb.oR[:, bodies] @ Rlk, w)
            wb = (duals @ w[..., None])[..., 0]
            ft = np.asarray(P.foot_ft_cov, dtype=float)
            shoe_bodies = bodies.tolist()
            for k, b in enumerate(shoe_bodies):
                self._add(Y, V, measured, b, wb[:, k], ft)
        missing_contacts = [c for c in self.contact_links if c not in contacts]
        if missing_contacts and not estimated:
            degraded.append("shoes")
        exo_bodies: list[int] = []
        if session == "WE":
            if exo is None:
                degraded.append("exo")
            else:
                links, world, as_wrenches = exo
                bodies, duals, Rlk = self._links(links, "exo_links")
                Rl = kb.oR[:, bodies] @ Rlk if world else None
                if as_wrenches:
                    w = np.stack([x["exo_wrenches"] for x in xs])
                    if world:
                        w = _rotate_T(Rl, w)
                else:
                    f = np.stack([x["exo_forces"] for x in xs])
                    if world:
                        f = (f[..., None, :] @ Rl)[..., 0, :]
                    w = np.concatenate([f, cross(np.stack([x["exo_points"] for x in xs]), f)], axis=-1)
                wb = (duals @ w[..., None])[..., 0]
                ec = P.exo_cov6()
                exo_bodies = bodies.tolist()
                for k, b in enumerate(exo_bodies):
                    self._add(Y, V, measured, b, wb[:, k], ec)
        for p in P.payloads:
            b = self._body_of_link[p.link]
            dual = self._link_dual[p.link]
            wl = payload_wrench_batch(p.mass, np.asarray(p.point), kb.oR[:, b] @ self._link_R[p.link],
                                      (dual.T @ kb.joint_v[b + 1][..., None])[..., 0],
                                      (dual.T @ kb.joint_a[b + 1][..., None])[..., 0], self._g)
            self._add(Y, V, measured, b, (dual @ wl[..., None])[..., 0], np.full(6, P.payload_cov))
        feet_on: list[tuple[str, ...]] = [()] * F
        if estimated:
            feet_on = self._estimated_ground(frames, kb, Y, V, measured)
            missing_contacts = []
        unknown = [self._body_of_link[c] for c in missing_contacts]
        unknown += [self._body_of_link[u] for u in P.unknown_wrench_links
                    if not measured[self._body_of_link[u]] and self._body_of_link[u] not in unknown]

        # -- Task 1
        task1: dict[str, np.ndarray] = {}
        if mode == "sot":
            Pv = V.copy()
            Yt = Y.copy()
            for u in unknown:
                Pv[:, u] = P.unknown_wrench_prior_cov
                Yt[:, u] = 0.0
            A = centroidal_maps(kb.oR, kb.op, kb.com)
            b = kb.dhg - self._mg6
            r1, _ = solve_task1_batch(A, Yt, Pv, b, P.centroidal_cov, tuple(unknown), self.body_links)
            for u in unknown:
                Y[:, u] = r1[:, u]
                V[:, u] = P.task1_wrench_cov
                task1[self.body_links[u]] = r1[:, u]
        else:
            for u in missing_contacts:
                V[:, self._body_of_link[u]] = np.inf

        # -- IMUs present in this frame
        K = len(self.imu_links)
        slots, wimu = self._imu_slots(imus)
        acc = np.zeros((F, K, 3))
        acc[:, slots] = np.stack([x["imu_acc"] for x in xs])
        if len(slots) < K:
            degraded.append("accelerometers")

        # -- Task 2
        r2 = self.task2.solve_batch(kb, nu[:, 6:], dds, acc, wimu, Y, V, want_var=want_var)

        ext = r2.f_ext.copy()
        on = wimu > 0
        pred = self.task2.predicted_imu_batch(r2.alpha, r2.imu_bias)
        for k, (i, frame, _) in enumerate(members):
            if not r2.ok[k]:
                out[i] = MeasurementError("task2", "the MAP information matrix is not positive definite "
                                                   "(a zero or negative covariance?): no estimate for this frame")
                continue
            rel = {
                "accelerometers": relative_error(acc[k][on], pred[k][on]),
                "shoes": relative_error(Y[k][shoe_bodies], r2.f_ext[k][shoe_bodies]) if shoe_bodies else float("nan"),
                "exo": relative_error(Y[k][exo_bodies], r2.f_ext[k][exo_bodies]) if exo_bodies else float("nan"),
            }
            wb_eff, area_eff = effort(r2.tau[k], self._area_idx, self.hm.body_areas)
            out[i] = TorqueEstimate(
                t=float(frame.t), joint_names=self.hm.joint_names, tau=r2.tau[k],
                tau_var=None if r2.tau_var is None else r2.tau_var[k], body_area=self._body_area,
                ext_wrench_links=self.body_links, ext_wrenches=ext[k],
                task1_wrenches={name: w[k].copy() for name, w in task1.items()},
                effort_whole_body=wb_eff, effort_area=area_eff, relative_error=rel, mode=mode,
                session=session, degraded=tuple(degraded), contact_source="estimated" if estimated else "shoes",
                feet_in_contact=feet_on[k], joint_wrenches=r2.f[k])

    def sole_points(self, frame: EstimatorFrame) -> np.ndarray:
        """World points (contact links, 3) of the feet's soles at the frame's state, as
        `_estimated_ground` computes them (bit for bit): what a `ContactDetector` run outside the
        estimator takes (`exo reestimate` detects the contacts in order, then solves the frames in
        any order). Raises MeasurementError for a state that `estimate` would reject."""
        if self.contact_detector is None:
            raise MeasurementError("ground_contacts", "sole points are those of ground_contacts: estimated")
        x = validate(frame, self.hm.n_joints)
        jn = frame.joint_names
        q, _, _, _ = self._state_batch([x], self._joint_index(None if jn is None else tuple(jn)))
        return self._sole_points(*self.kin.placements(q))[0]

    def _sole_points(self, oR: np.ndarray, op: np.ndarray) -> np.ndarray:
        """(F, contact links, 3) world sole points from the bodies' placements (F, N_B, ...)."""
        bodies = [b for b, _ in self._sole]
        points = np.array([p for _, p in self._sole])
        return np.einsum("feij,ej->fei", oR[:, bodies], points) + op[:, bodies]

    def _estimated_ground(self, frames, kb, Y, V, measured) -> list[tuple[str, ...]]:
        """Without shoes: the feet's wrenches of every frame from the centroidal equations and the
        contact state (ground_contact.py), entered as measurements with `estimated_contact_cov`
        (every other external wrench is known: `_structure` raised NotIdentifiable otherwise).
        The contact detector is stateful: the frames are taken in their order (a batch holds one
        session's frames in time order, as `exo reestimate` and the node give them)."""
        P = self.params
        A = centroidal_maps(kb.oR, kb.op, kb.com)                       # (F, nb, 6, 6)
        W_g = (kb.dhg - self._mg6) - np.einsum("fbij,fbj->fi", A, Y)    # the ground's total, world about the CoM
        bodies = [b for b, _ in self._sole]
        feet = []
        all_soles = self._sole_points(kb.oR, kb.op)
        w_com = np.empty((len(frames), len(bodies), 6))
        for k, frame in enumerate(frames):
            soles = all_soles[k]
            if frame.foot_contacts is not None:
                said = set(map(str, frame.foot_contacts))
                on = tuple(f in said for f in self.contact_links)
            else:
                on = self.contact_detector.update(float(frame.t), soles)
            w_com[k] = split_ground_wrench(W_g[k], kb.com[k], soles, on)  # world axes about the CoM
            feet.append(tuple(f for f, c in zip(self.contact_links, on) if c))
        Y[:, bodies] = np.linalg.solve(A[:, bodies], w_com[..., None])[..., 0]  # -> the feet's body frames
        for b in bodies:
            V[:, b] = P.estimated_contact_cov
            measured[b] = True
        return feet

    @staticmethod
    def _add(Y, V, measured, b, w, var):
        """Add the wrench `w` (F,6) with variance `var` (6,) to body b of every frame."""
        if measured[b]:
            Y[:, b] += w
            V[:, b] += var
        else:
            Y[:, b] = w
            V[:, b] = var
            measured[b] = True


def _rotate_T(R: np.ndarray, w: np.ndarray) -> np.ndarray:
    """[R^T f; R^T t] for (..., e,3,3) rotations and (..., e,6) wrenches (body motion in a link frame
    fixed to it: X^-1 m with X^-T the link's dual transform, written inline where used)."""
    return (w.reshape(w.shape[:-1] + (2, 3)) @ R).reshape(w.shape)
