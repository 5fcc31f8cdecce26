"""Evaluation of simulated overhead sessions: estimate vs MuJoCo truth, NE vs WE.

Shared by ``exo demo`` (exo_bringup/demo.py) and tests/test_overhead_graph.py. Core (no rclpy):
reads the session bags with ``exo_bag.reader.BagReader``.

- **Matching**: an estimate (``joint_torques``, header stamp t) is paired with the truth
  (``sim/truth/joint_torques``) of the same stamp (|dt| <= ``tol``, default 1 ms; the sim stamps
  its readings and its truth alike, ``t0 + k / rate``).
- **RMSE** per body area a: sqrt(mean over matched frames and the joints of a of
  (tau_est - tau_true)^2), N m; "all" over every joint.
  ``rmse_complete``: over the frames whose ``paexo/forces`` of the same stamp was recorded (WE; a
  frame without it is estimated without the exo wrench, degraded).
- **Rates**: (n - 1) / (last - first reception time) per topic, Hz.
- **Dropped frames**: human states with no estimate of the same stamp (plus the counters of the
  nodes' last diagnostics: torque_estimator ``dropped``, sim_human ``late_samples``).
- **Effort** (seed 003 eq. 18 per area): mean over frames of ||tau_area||_2, N m; the NE -> WE
  reduction in % = 100 (E_NE - E_WE) / E_NE (positive = less effort with the exo).
- **Holds**: frames where the right-arm joint speed ||qdot_right_arm|| (human_state, moving
  average over 5 frames) stays below ``speed_tol`` (0.15 rad/s) for at least ``min_hold`` s
  (0.6 s of sim time: the game's 2 s holds are wall time, shorter in sim time when the
  simulation runs slower than real time), trimmed by ``trim`` s (0.15 s) at both ends. NE and WE use the same sim seed, so
  their k-th holds are the same trial; pairs whose mean right-arm postures differ by more than
  0.05 rad are not compared.
- **Shoulder flexion moment**: the three right-shoulder joints (rotx, roty, rotz) intersect, so
  their torques tau_sh (3) are the projections of one moment M (world): tau_sh = A^T M with A the
  (3, 3) world axes of the joints (angular part of the joint Jacobian), M = A^-T tau_sh; the
  flexion moment is M . e_lat, e_lat = the Pelvis y axis (lateral). No single joint is the
  flexion axis in the overhead posture: at q = 0 the IIT right arm points along -y, rotz swings it
  forward (exo_control/test/test_paexo_forces.py: rotz = pi/2 = arm forward), rotx lowers it, and
  roty (the flexion axis only with rotx = 0) sits at about 45 deg between the lateral and the
  vertical during the holds of the simulated task (``roty_axis_world`` in the output).
- **Injected support** (WE, per frame): tau_sup = J_sh(q)^T w with J_sh the shoulder columns of
  the LOCAL frame Jacobian of ``RightUpperArm`` (Pinocchio, [linear; angular] rows) and w the
  PAEXO bracelet wrench of ``paexo/forces`` in RightUpperArm axes about its origin ([f; tau]):
  the joint torque an external wrench on the arm takes over (tau = M a + h - J^T w); its flexion
  moment, averaged over the holds, is the expected NE -> WE drop of the shoulder flexion moment.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from exo_estimation import convert

AREAS = ("torso", "left_arm", "right_arm", "left_leg", "right_leg")
TOPICS = {"est": "/joint_torques", "truth": "/sim/truth/joint_torques", "state": "/human_state",
          "imu": "/xsens/imu_frame", "shoes": "/shoes/wrenches", "paexo": "/paexo/forces",
          "diag": "/diagnostics"}
RATE_TOPICS = ("/xsens/imu_frame", "/shoes/wrenches", "/human_state", "/paexo/forces",
               "/joint_torques", "/sim/truth/joint_torques")


def _ns(header) -> int:
    return int(header.stamp.sec) * 10**9 + int(header.stamp.nanosec)


@dataclass
class Session:
    """The arrays of one recorded session (stamps in ns)."""

    name: str
    joint_names: list[str]
    body_area: list[str]
    est_t: np.ndarray
    est: np.ndarray                  # (N, n) N m
    truth_t: np.ndarray
    truth: np.ndarray                # (M, n) N m
    state_t: np.ndarray
    state_q: np.ndarray              # (K, n) rad, joint order of joint_names
    state_v: np.ndarray              # (K, n) rad/s
    state_base: np.ndarray           # (K, 7) base position, quaternion xyzw
    paexo_t: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    paexo_w: np.ndarray = field(default_factory=lambda: np.zeros((0, 6)))  # RightUpperArm, link axes
    reception: dict = field(default_factory=dict)   # topic -> reception ns array
    diagnostics: dict = field(default_factory=dict)  # node -> {key: value} (last)


def load_session(bag, name: str = "") -> Session:
    """Read a session bag written by bag_recorder (profiles/overhead_*.yaml)."""
    from exo_bag.reader import BagReader
    reader = BagReader(bag)
    want = [t for t in TOPICS.values() if t in reader.topics]
    cols = {k: [] for k in ("est_t", "est", "truth_t", "truth", "st_t", "st_q", "st_v", "st_b", "px_t", "px_w")}
    reception: dict[str, list[int]] = {}
    diag: dict[str, dict] = {}
    names = areas = None
    for m in reader.messages(want):
        reception.setdefault(m.topic, []).append(m.timestamp)
        if m.topic in (TOPICS["est"], TOPICS["truth"]):
            msg = m.decode()
            if names is None:
                names, areas = list(msg.joint_names), list(msg.body_area)
            order = _order(list(msg.joint_names), names)
            key = "est" if m.topic == TOPICS["est"] else "truth"
            cols[key + "_t"].append(_ns(msg.header))
            cols[key].append(np.asarray(msg.torque, dtype=float)[order])
        elif m.topic == TOPICS["state"]:
            msg = m.decode()
            cols["st_t"].append(_ns(msg.header))
            cols["st_q"].append((list(msg.joint_names), np.asarray(msg.position, float), np.asarray(msg.velocity, float)))
            p, o = msg.base_pose.position, msg.base_pose.orientation
            cols["st_b"].append([p.x, p.y, p.z, o.x, o.y, o.z, o.w])
        elif m.topic == TOPICS["paexo"]:
            msg = m.decode()
            links, W, frames = convert.link_wrench_arrays_from_msg(msg.wrenches)
            for link, w, frame in zip(links, W, frames):
                if link == "RightUpperArm":
                    cols["px_t"].append(_ns(msg.header))
                    cols["px_w"].append(_link_axes(frame, list(w)))
        elif m.topic == TOPICS["diag"]:
            for st in m.decode().status:
                diag[st.name] = {kv.key: kv.value for kv in st.values}
    if names is None:
        from exo_bag.errors import BagError
        raise BagError(f"{bag}: no {TOPICS['est']} / {TOPICS['truth']} messages")
    q = np.array([s[1][_order(s[0], names)] for s in cols["st_q"]]).reshape(-1, len(names))
    v = np.array([s[2][_order(s[0], names)] for s in cols["st_q"]]).reshape(-1, len(names))
    a = lambda k, shape=None: np.asarray(cols[k], dtype=float).reshape(shape) if shape else np.asarray(cols[k], dtype=np.int64)  # noqa: E731
    return Session(name or Path(bag).name, names, areas, a("est_t"), a("est", (-1, len(names))),
                   a("truth_t"), a("truth", (-1, len(names))), a("st_t"), q, v, a("st_b", (-1, 7)),
                   a("px_t"), a("px_w", (-1, 6)),
                   {k: np.asarray(v_, dtype=np.int64) for k, v_ in reception.items()}, diag)


_WORLD_WARNED = False


def _link_axes(frame: str, w) -> np.ndarray:
    if frame not in ("", "link"):
        # world axes: rotated into the link later (support_torque) needs R; keep and flag with NaN
        return np.full(6, np.nan)
    return np.asarray(w, dtype=float)


def _order(names: list[str], reference: list[str]) -> np.ndarray:
    if names == reference:
        return np.arange(len(names))
    idx = {n: k for k, n in enumerate(names)}
    return np.array([idx[n] for n in reference])


# ----------------------------------------------------------------------------- metrics
def match_stamps(ta: np.ndarray, tb: np.ndarray, tol_ns: int = 1_000_000) -> tuple[np.ndarray, np.ndarray]:
    """Indices (ia, ib) of the pairs ta[ia] ~ tb[ib] (nearest, |dt| <= tol_ns)."""
    ta, tb = np.asarray(ta, dtype=np.int64), np.asarray(tb, dtype=np.int64)
    if len(ta) == 0 or len(tb) == 0:
        return np.zeros(0, dtype=int), np.zeros(0, dtype=int)
    order = np.argsort(tb)
    sb = tb[order]
    pos = np.clip(np.searchsorted(sb, ta), 1, len(sb) - 1) if len(sb) > 1 else np.zeros(len(ta), dtype=int)
    left = pos - 1 if len(sb) > 1 else pos
    pick = np.where(np.abs(sb[left] - ta) <= np.abs(sb[pos] - ta), left, pos)
    ok = np.abs(sb[pick] - ta) <= tol_ns
    return np.nonzero(ok)[0], order[pick[ok]]


def rmse_by_area(est: np.ndarray, truth: np.ndarray, body_area: list[str]) -> dict[str, float]:
    """RMSE (N m) per body area and over all joints ("all") of matched (N, n) arrays."""
    err = np.asarray(est, float) - np.asarray(truth, float)
    areas = np.asarray(body_area)
    out = {a: float(np.sqrt(np.mean(err[:, areas == a] ** 2))) for a in AREAS if np.any(areas == a)}
    out["all"] = float(np.sqrt(np.mean(err ** 2)))
    return out


def area_effort(tau: np.ndarray, body_area: list[str]) -> dict[str, float]:
    """Mean over frames of the torque norm per area and of the whole body ("whole_body"), N m."""
    tau = np.asarray(tau, float)
    areas = np.asarray(body_area)
    out = {a: float(np.mean(np.linalg.norm(tau[:, areas == a], axis=1))) for a in AREAS if np.any(areas == a)}
    out["whole_body"] = float(np.mean(np.linalg.norm(tau, axis=1)))
    return out


def reduction_percent(ne: dict[str, float], we: dict[str, float]) -> dict[str, float]:
    """100 (NE - WE) / NE per key (positive: less effort with the exo)."""
    return {k: 100.0 * (ne[k] - we[k]) / ne[k] if ne[k] else float("nan") for k in ne if k in we}


def rates(reception: dict[str, np.ndarray], topics=RATE_TOPICS) -> dict[str, float]:
    """Achieved rate (Hz) per topic from the reception times (ns)."""
    out = {}
    for t in topics:
        r = np.sort(np.asarray(reception.get(t, []), dtype=np.int64))
        if len(r) > 1 and r[-1] > r[0]:
            out[t] = (len(r) - 1) / ((r[-1] - r[0]) * 1e-9)
    return out


def hold_segments(t_ns: np.ndarray, speed: np.ndarray, speed_tol: float = 0.15, min_hold: float = 0.6,
                  trim: float = 0.15, smooth: int = 5) -> list[tuple[int, int]]:
    """[start, stop) index ranges of the holds (see module docstring)."""
    t = np.asarray(t_ns, dtype=np.int64) * 1e-9
    s = np.asarray(speed, float)
    if len(s) == 0:
        return []
    if smooth > 1 and len(s) >= smooth:
        s = np.convolve(s, np.ones(smooth) / smooth, mode="same")
    still = s < speed_tol
    out = []
    k = 0
    while k < len(still):
        if not still[k]:
            k += 1
            continue
        j = k
        while j < len(still) and still[j]:
            j += 1
        if t[j - 1] - t[k] >= min_hold:
            a = int(np.searchsorted(t, t[k] + trim))
            b = int(np.searchsorted(t, t[j - 1] - trim, side="right"))
            if b > a:
                out.append((a, b))
        k = j
    return out


def right_arm_speed(s: Session) -> np.ndarray:
    cols = np.asarray(s.body_area) == "right_arm"
    return np.linalg.norm(s.state_v[:, cols], axis=1)


def session_holds(s: Session) -> list[tuple[int, int]]:
    """Hold index ranges into s.state_t."""
    return hold_segments(s.state_t, right_arm_speed(s))


SHOULDER_JOINTS = ("jRightShoulder_rotx", "jRightShoulder_roty", "jRightShoulder_rotz")


class ShoulderModel:
    """Right-shoulder moments of a configuration (module docstring: flexion, support torque)."""

    def __init__(self, urdf: str, link: str = "RightUpperArm"):
        import pinocchio as pin
        from exo_estimation.model import HumanModel
        self.pin = pin
        self.human = HumanModel.from_urdf(urdf)
        self.model = self.human.model
        self.data = self.model.createData()
        self.frame = self.human.link_frame_id(link)
        self.v_idx = [self.model.joints[self.model.getJointId(j)].idx_v for j in SHOULDER_JOINTS]

    def q(self, base: np.ndarray, positions: np.ndarray, names: list[str]) -> np.ndarray:
        return self.human.configuration(base[:3], base[3:], positions, names)

    def axes(self, q: np.ndarray) -> np.ndarray:
        """(3, 3): columns = world axes of rotx, roty, rotz (angular part of the joint Jacobian)."""
        J = self.pin.computeJointJacobians(self.model, self.data, q)
        return np.asarray(J[3:, self.v_idx]).copy()

    def support(self, q: np.ndarray, wrench_link: np.ndarray) -> np.ndarray:
        """tau_sup (3,) = J_shoulder(q)^T w, w = [f; tau] in the link's axes about its origin."""
        J = self.pin.computeFrameJacobian(self.model, self.data, q, self.frame, self.pin.LOCAL)
        return np.asarray(J[:, self.v_idx]).T @ wrench_link

    @staticmethod
    def flexion(tau3: np.ndarray, axes: np.ndarray, lateral: np.ndarray) -> float:
        """Moment about the lateral axis: M = A^-T tau (the moment the 3 intersecting joints
        transmit, world), flexion = lateral . M."""
        return float(lateral @ np.linalg.solve(axes.T, tau3))


def _lateral(base: np.ndarray) -> np.ndarray:
    """Pelvis y axis in the world (the subject's left; base quaternion xyzw)."""
    x, y, z, w = base[3:] / np.linalg.norm(base[3:])
    return np.array([2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w)])


@dataclass
class ShoulderCheck:
    joint: str
    holds: int
    est_ne: float      # N m, flexion moment, mean over the compared hold frames
    est_we: float
    truth_ne: float
    truth_we: float
    support: float     # N m, mean injected support flexion moment (WE holds)
    roty_axis_world: list   # jRightShoulder_roty's axis in the world during the WE holds (mean)
    frames: int = 0

    @property
    def est_drop(self) -> float:
        return self.est_ne - self.est_we

    @property
    def truth_drop(self) -> float:
        return self.truth_ne - self.truth_we

    @property
    def drop_error_percent(self) -> float:
        return 100.0 * abs(self.est_drop - self.support) / abs(self.support) if self.support else float("nan")


def _hold_flexion(s: Session, seg: tuple[int, int], sm: ShoulderModel, cols: np.ndarray, paexo: bool):
    """Per-frame flexion moments (est, truth, support) over a hold; and the roty axes."""
    ts = s.state_t[seg[0]:seg[1]]
    ie, je = match_stamps(ts, s.est_t)
    it, jt = match_stamps(ts, s.truth_t)
    ip, jp = match_stamps(ts, s.paexo_t) if paexo else (np.zeros(0, int), np.zeros(0, int))
    est_of, tru_of, pax_of = dict(zip(ie, je)), dict(zip(it, jt)), dict(zip(ip, jp))
    out = {"est": [], "truth": [], "support": [], "axis": []}
    for i in range(len(ts)):
        if i not in est_of or i not in tru_of or (paexo and i not in pax_of):
            continue
        k = seg[0] + i
        q = sm.q(s.state_base[k], s.state_q[k], s.joint_names)
        A = sm.axes(q)
        lat = _lateral(s.state_base[k])
        out["est"].append(sm.flexion(s.est[est_of[i], cols], A, lat))
        out["truth"].append(sm.flexion(s.truth[tru_of[i], cols], A, lat))
        if paexo:
            out["support"].append(sm.flexion(sm.support(q, s.paexo_w[pax_of[i]]), A, lat))
        out["axis"].append(A[:, 1])
    return out


def shoulder_check(ne: Session, we: Session, sm: ShoulderModel, posture_tol: float = 0.05) -> ShoulderCheck:
    """NE vs WE right-shoulder flexion moment during the paired holds (module docstring)."""
    cols = np.array([ne.joint_names.index(j) for j in SHOULDER_JOINTS])
    arm = np.asarray(ne.body_area) == "right_arm"
    h_ne, h_we = session_holds(ne), session_holds(we)
    vals = {k: [] for k in ("est_ne", "est_we", "truth_ne", "truth_we", "support")}
    weights, axes = [], []
    for a, b in zip(h_ne, h_we):
        qa = ne.state_q[a[0]:a[1]][:, arm].mean(axis=0)
        qb = we.state_q[b[0]:b[1]][:, arm].mean(axis=0)
        if np.max(np.abs(qa - qb)) > posture_tol:
            continue
        fn, fw = _hold_flexion(ne, a, sm, cols, False), _hold_flexion(we, b, sm, cols, True)
        if not fn["est"] or not fw["est"]:
            continue
        weights.append(min(len(fn["est"]), len(fw["est"])))
        vals["est_ne"].append(np.mean(fn["est"]))
        vals["truth_ne"].append(np.mean(fn["truth"]))
        vals["est_we"].append(np.mean(fw["est"]))
        vals["truth_we"].append(np.mean(fw["truth"]))
        vals["support"].append(np.mean(fw["support"]))
        axes.extend(fw["axis"])
    w = np.asarray(weights, float)
    mean = {k: float(np.average(v, weights=w)) if len(w) else float("nan") for k, v in vals.items()}
    axis = np.mean(axes, axis=0).round(3).tolist() if axes else []
    return ShoulderCheck("right shoulder flexion", len(w), mean["est_ne"], mean["est_we"], mean["truth_ne"],
                         mean["truth_we"], mean["support"], axis, int(w.sum()) if len(w) else 0)


# ----------------------------------------------------------------------------- session summary
def evaluate_session(s: Session) -> dict:
    """RMSE per area, rates, dropped frames, effort (estimate and truth) of one session."""
    ia, ib = match_stamps(s.est_t, s.truth_t)
    est, truth = s.est[ia], s.truth[ib]
    complete = np.ones(len(ia), dtype=bool)
    if len(s.paexo_t):  # WE: frames whose paexo/forces message exists (else the estimator ran without it)
        complete[:] = False
        complete[match_stamps(s.est_t[ia], s.paexo_t)[0]] = True
    _, matched_states = match_stamps(s.est_t, s.state_t)
    est_diag = s.diagnostics.get("torque_estimator", {})
    sim_diag = s.diagnostics.get("sim_human", {})
    return {
        "session": s.name,
        "frames": {"human_state": int(len(s.state_t)), "estimates": int(len(s.est_t)),
                   "truth": int(len(s.truth_t)), "matched": int(len(ia))},
        "rmse": rmse_by_area(est, truth, s.body_area) if len(ia) else {},
        "rmse_complete": rmse_by_area(est[complete], truth[complete], s.body_area) if complete.any() else {},
        "frames_without_paexo": int((~complete).sum()),
        "rates_hz": rates(s.reception),
        "dropped": {"states_without_estimate": int(len(s.state_t) - len(set(matched_states.tolist()))),
                    "estimator_dropped": int(est_diag.get("dropped", 0) or 0),
                    "estimator_degraded": int(est_diag.get("degraded", 0) or 0),
                    "sim_late_samples": int(sim_diag.get("late_samples", 0) or 0)},
        "effort_est": area_effort(est, s.body_area) if len(ia) else {},
        "effort_truth": area_effort(truth, s.body_area) if len(ia) else {},
        "holds": len(session_holds(s)),
    }


def compare_sessions(ne: Session, we: Session, urdf: str) -> dict:
    """NE vs WE: effort per area (estimate and truth, whole sessions and holds), reductions,
    the right-shoulder flexion support check.

    The holds (tool tip on the target, the same posture in both sessions) are the comparable
    part: the whole-session means cover whatever trials and phases each session reached in its
    wall time (the game runs on the wall clock), so their difference mixes in the trial mix."""
    e_ne, e_we = evaluate_session(ne), evaluate_session(we)
    out = {"effort_ne": e_ne["effort_est"], "effort_we": e_we["effort_est"],
           "reduction_percent": reduction_percent(e_ne["effort_est"], e_we["effort_est"]),
           "reduction_percent_truth": reduction_percent(e_ne["effort_truth"], e_we["effort_truth"])}
    hold_eff, hold_truth = {}, {}
    for key, s in (("ne", ne), ("we", we)):
        idx = np.concatenate([np.arange(a, b) for a, b in session_holds(s)] or [np.zeros(0, dtype=int)])
        ia, _ = match_stamps(s.est_t, s.state_t[idx])
        hold_eff[key] = area_effort(s.est[ia], s.body_area) if len(ia) else {}
        it, _ = match_stamps(s.truth_t, s.state_t[idx])
        hold_truth[key] = area_effort(s.truth[it], s.body_area) if len(it) else {}
    out["hold_effort_ne"], out["hold_effort_we"] = hold_eff["ne"], hold_eff["we"]
    out["hold_effort_truth_ne"], out["hold_effort_truth_we"] = hold_truth["ne"], hold_truth["we"]
    out["hold_reduction_percent_truth"] = (reduction_percent(hold_truth["ne"], hold_truth["we"])
                                           if hold_truth["ne"] and hold_truth["we"] else {})
    out["hold_difference_nm"] = {k: hold_eff["ne"][k] - hold_eff["we"][k] for k in hold_eff["ne"] if k in hold_eff["we"]}
    out["hold_reduction_percent"] = reduction_percent(hold_eff["ne"], hold_eff["we"]) if hold_eff["ne"] and hold_eff["we"] else {}
    sc = shoulder_check(ne, we, ShoulderModel(urdf))
    out["shoulder"] = {"joint": sc.joint, "holds_compared": sc.holds, "frames": sc.frames, "est_ne": sc.est_ne, "est_we": sc.est_we,
                       "est_drop": sc.est_drop, "truth_ne": sc.truth_ne, "truth_we": sc.truth_we,
                       "truth_drop": sc.truth_drop, "support": sc.support,
                       "drop_error_percent": sc.drop_error_percent, "roty_axis_world": sc.roty_axis_world}
    return out


# ----------------------------------------------------------------------------- text
def format_session(ev: dict) -> list[str]:
    lines = [f"session {ev['session']}: {ev['frames']['matched']} estimates matched to the truth "
             f"({ev['frames']['human_state']} human states, {ev['frames']['estimates']} estimates, "
             f"{ev['frames']['truth']} truth frames), {ev['holds']} holds"]
    lines.append("  torque RMSE vs MuJoCo truth (N m): " + "  ".join(f"{k} {v:.3f}" for k, v in ev["rmse"].items()))
    if ev["frames_without_paexo"]:
        lines.append(f"  ... over the {ev['frames']['matched'] - ev['frames_without_paexo']} frames with paexo/forces "
                     f"({ev['frames_without_paexo']} without: estimated without the exo wrench): "
                     + "  ".join(f"{k} {v:.3f}" for k, v in ev["rmse_complete"].items()))
    lines.append("  rates (Hz): " + "  ".join(f"{k.lstrip('/')} {v:.1f}" for k, v in ev["rates_hz"].items()))
    lines.append("  dropped: " + "  ".join(f"{k} {v}" for k, v in ev["dropped"].items()))
    return lines


def format_comparison(cmp: dict) -> list[str]:
    keys = [k for k in (*AREAS, "whole_body") if k in cmp["effort_ne"]]
    lines = ["NE vs WE effort (mean torque norm, N m; reduction = 100 (NE - WE) / NE):",
             f"  {'area':<11}{'NE':>9}{'WE':>9}{'red. %':>9}{'truth %':>9}{'hold NE-WE':>12}"
             f"{'hold red. %':>12}{'truth %':>9}"]
    for k in keys:
        lines.append(f"  {k:<11}{cmp['effort_ne'][k]:>9.2f}{cmp['effort_we'][k]:>9.2f}"
                     f"{cmp['reduction_percent'][k]:>9.1f}{cmp['reduction_percent_truth'].get(k, float('nan')):>9.1f}"
                     f"{cmp['hold_difference_nm'].get(k, float('nan')):>12.2f}"
                     f"{cmp.get('hold_reduction_percent', {}).get(k, float('nan')):>12.1f}"
                     f"{cmp.get('hold_reduction_percent_truth', {}).get(k, float('nan')):>9.1f}")
    s = cmp["shoulder"]
    lines.append(f"right-shoulder flexion moment (about the lateral axis; jRightShoulder_roty's axis in the world "
                 f"{s['roty_axis_world']}) during {s['holds_compared']} holds ({s['frames']} frames): NE {s['est_ne']:.2f} N m, WE {s['est_we']:.2f} N m, drop {s['est_drop']:.2f} N m "
                 f"(truth drop {s['truth_drop']:.2f}); injected support {s['support']:.2f} N m: "
                 f"error {s['drop_error_percent']:.1f} %")
    return lines
