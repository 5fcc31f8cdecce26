"""Benchmark: the segment IK on real Xsens recordings, against the previous solver in the same run.

Run: python benchmarks/bench_ik.py [--frames 480] [--files F.mvnx ...] [--baseline-model humanSubject01]

For every MVNX file (default: the real exports of the optional data, `realdata/xsens/**.mvnx`,
plus a synthetic 240 Hz take of the fake suit) it runs, warm-started frame after frame, as many
passes over the file as make `--frames` frames (a 4-frame take is too short to time alone):

- **before**: `BaselineSegmentIK`, a verbatim copy of the IK this project had before the
  per-articulation solver (whole-body Gauss-Newton on the 22 orientation errors, limits by
  clipping, at most 30 iterations), on `--baseline-model` (IIT's humanSubject01 when the
  optional models are there, else exoSubject01) without calibration, as the pipeline ran real
  files then;
- **after**: `kinematics.ik.SegmentIK` (per-articulation bounded LM, compiled) on the subject
  model built from the recording's segment points with the recording's calibration, as
  `exo import-mvnx` runs it; and, for a like-for-like time, on the baseline model too.

Printed per file and solver: ms per frame (mean, median, the first cold frame apart),
iterations (before: whole-body iterations; after: the largest articulation's), frames that
stopped at `max_iter`, joints on a limit per frame, the optimality check (the same objective
solved with 200 iterations and no tolerance: how much lower its weighted RMS residual is, deg),
and the flexion of knees / hips / elbows against the file's `jointAngle` (RMS deg; the same ZXY
decomposition on both sides, `kinematics.mvn_joint_angles`; for "before" also the raw model
coordinate, as the issue measured it). The last line per file is the time ratio before / after.
"""
from __future__ import annotations

import argparse
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np
import pinocchio as pin

from exo_estimation import optional_data
from exo_estimation.errors import MeasurementError
from exo_estimation.ingest.imu_from_mvn import rotation_matrices
from exo_estimation.ingest.mvn_segments import SEGMENT_NAMES
from exo_estimation.kinematics.link_frames import LinkFrames, log3_batch
from exo_estimation.linalg import solve1

FLEXION = ("jRightKnee", "jLeftKnee", "jRightHip", "jLeftHip", "jRightElbow", "jLeftElbow")
#: model coordinate and sign the issue compared with jointAngle's flexion (before)
RAW = {"jRightKnee": ("jRightKnee_roty", 1), "jLeftKnee": ("jLeftKnee_roty", 1), "jRightHip": ("jRightHip_roty", -1),
       "jLeftHip": ("jLeftHip_roty", -1), "jRightElbow": ("jRightElbow_rotz", 1), "jLeftElbow": ("jLeftElbow_rotz", -1)}


# ------------------------------------------------------------------------- the previous solver
@dataclass
class BaselineResult:
    q: np.ndarray
    iterations: int
    residual_rad: float
    converged: bool


class BaselineSegmentIK:
    """The previous `SegmentIK` (verbatim algorithm): Gauss-Newton / damped least squares on the
    orientation errors of the 22 non-base segments, weights 1, `lambda` 1e-8, limits by clipping,
    stop at |e|_inf < tol, |ds|_inf < tol, or step and RMS both < 1e-3 rad, at most `max_iter`."""

    def __init__(self, model, segments: Sequence[str] = SEGMENT_NAMES, segment_R_link: Mapping | None = None,
                 damping: float = 1e-8, max_iter: int = 30, tol: float = 1e-7, step_tol: float = 1e-3):
        self.model = model
        self.pm = model.model
        self.data = self.pm.createData()
        self.segments = tuple(segments)
        self.base_index = self.segments.index(model.base_link)
        self.frames = [model.link_frame_id(s) for s in self.segments]
        self.others = [k for k in range(len(self.segments)) if k != self.base_index]
        self.fitted = tuple(self.segments[k] for k in self.others)
        self.seg_R_link = np.array([np.asarray((segment_R_link or {}).get(s, np.eye(3)), dtype=float)
                                    for s in self.segments])
        self._calibrated = not np.array_equal(self.seg_R_link, np.broadcast_to(np.eye(3), self.seg_R_link.shape))
        self.w = np.ones(len(self.others))
        self.damping, self.max_iter, self.tol, self.step_tol = float(damping), int(max_iter), float(tol), float(step_tol)
        self.lower, self.upper = model.joint_lower_limits(), model.joint_upper_limits()
        self.base_H_link = self.pm.frames[self.frames[self.base_index]].placement
        self.link_frames = LinkFrames(model, [self.segments[k] for k in self.others])
        self._lam = self.damping * np.eye(model.n_joints)
        self._q_prev = None

    def link_rotations(self, orientations_xyzw):
        q = np.asarray(orientations_xyzw, dtype=float)
        if q.shape != (len(self.segments), 4) or not np.all(np.isfinite(q)):
            raise MeasurementError("orientations", f"expected {len(self.segments)} finite quaternions")
        R = rotation_matrices(q, normalize=True)
        return R @ self.seg_R_link if self._calibrated else R

    def solve(self, pelvis_position, orientations_xyzw, q_init=None, max_iter=None, step_tol=None):
        pm, d = self.pm, self.data
        Rt = self.link_rotations(orientations_xyzw)
        p = np.asarray(pelvis_position, dtype=float)
        W_H_base = pin.SE3(Rt[self.base_index], p) * self.base_H_link.inverse()
        q = np.array(q_init if q_init is not None else (self._q_prev if self._q_prev is not None else pin.neutral(pm)),
                     dtype=float)
        q[:3] = W_H_base.translation
        q[3:7] = pin.Quaternion(W_H_base.rotation).coeffs()
        targets = Rt[self.others]
        sw = np.sqrt(self.w)[:, None]
        converged, it, res = False, 0, np.inf
        max_iter = self.max_iter if max_iter is None else int(max_iter)
        step_tol = self.step_tol if step_tol is None else float(step_tol)
        for it in range(1, max_iter + 1):
            pin.computeJointJacobians(pm, d, q)
            R = self.link_frames.rotations(d)
            e = log3_batch(np.transpose(R, (0, 2, 1)) @ targets)
            Jw = self.link_frames.world_angular_jacobians(d)[:, :, 6:]
            J = np.transpose(R, (0, 2, 1)) @ Jw
            A = (J * sw[:, :, None]).reshape(-1, J.shape[2])
            b = (e * sw).ravel()
            res = float(np.sqrt(np.mean(e * e)))
            if np.max(np.abs(e)) < self.tol:
                converged = True
                break
            ds = solve1(A.T @ A + self._lam, A.T @ b)
            q[7:] = np.clip(q[7:] + ds, self.lower, self.upper)
            step = np.max(np.abs(ds))
            if step < self.tol or (step < step_tol and res < step_tol):
                converged = True
                break
        self._q_prev = q.copy()
        return BaselineResult(q, it, res, converged)


def baseline_objective_rms(ik: BaselineSegmentIK, q, orientations_xyzw) -> float:
    """RMS orientation error (rad) of the baseline's objective at q."""
    pin.framesForwardKinematics(ik.pm, ik.data, q)
    R = np.array([ik.data.oMf[ik.frames[k]].rotation for k in ik.others])
    e = log3_batch(np.transpose(R, (0, 2, 1)) @ ik.link_rotations(orientations_xyzw)[ik.others])
    return float(np.sqrt(np.mean(e * e)))


# ------------------------------------------------------------------------- measurements
def _link_rotations(model, data, q):
    pin.framesForwardKinematics(model.model, data, q)
    return np.array([data.oMf[model.link_frame_id(s)].rotation for s in SEGMENT_NAMES])


def run(label: str, model, ik, frames, passes: int, angles, R_inv, after: bool) -> dict:
    """Warm-started over `passes` passes of the frames; statistics of the last pass for flexion."""
    data = model.create_data()
    lo, hi = model.joint_lower_limits(), model.joint_upper_limits()
    times, its, conv, limits = [], [], [], []
    flex, raw_flex, xs, opt = [], [], [], []
    first = None
    for p in range(passes):
        for f in frames:
            t0 = time.perf_counter()
            r = ik.solve(f.position[0], f.orientation_xyzw)
            dt = time.perf_counter() - t0
            if first is None:
                first = dt
                continue
            times.append(dt)
            its.append(r.iterations)
            conv.append(r.converged)
            s = r.q[7:]
            limits.append(int(np.sum((s <= lo + 1e-9) | (s >= hi - 1e-9))))
            if p == passes - 1:
                if angles is not None and f.joint_angle_deg is not None:
                    A = angles.angles_deg(_link_rotations(model, data, r.q) @ R_inv)[:, 2]
                    flex.append(A)
                    xs.append(f.joint_angle_deg[:, 2])
                    raw_flex.append({j: np.degrees(s[model.joint_indices([c])[0]]) * sg for j, (c, sg) in RAW.items()})
                opt.append(_optimality(ik, r, f, after))
    out = {"label": label, "ms_mean": 1e3 * np.mean(times), "ms_median": 1e3 * np.median(times), "ms_first": 1e3 * first,
           "iters_mean": float(np.mean(its)), "iters_max": int(np.max(its)), "max_iter_frames": int(np.sum(~np.array(conv))),
           "frames": len(times), "limits": float(np.mean(limits)), "opt_gain_deg": float(np.max(opt))}
    if flex:
        F, X = np.array(flex), np.array(xs)
        lab = list(angles.labels)
        d = lambda a, b: (a - b + 180.0) % 360.0 - 180.0  # noqa: E731
        out["flexion"] = {j: float(np.sqrt(np.mean(d(F[:, lab.index(j)], X[:, lab.index(j)]) ** 2)))
                          for j in FLEXION if j in lab}
        out["raw"] = {j: float(np.sqrt(np.mean(d(np.array([r[j] for r in raw_flex]), X[:, lab.index(j)]) ** 2)))
                      for j in FLEXION if j in lab}
    return out


def _optimality(ik, r, f, after: bool) -> float:
    """How much lower (deg) the same objective gets from this solution with 200 iterations."""
    if after:
        saved = ik._q_prev
        r200 = ik.solve(f.position[0], f.orientation_xyzw, q_init=r.q, max_iter=200, tol=0.0)
        ik._q_prev = saved
        return float(np.degrees(max(0.0, r.residual_rad - r200.residual_rad)))
    saved = ik._q_prev
    before = baseline_objective_rms(ik, r.q, f.orientation_xyzw)
    r200 = ik.solve(f.position[0], f.orientation_xyzw, q_init=r.q, max_iter=200, step_tol=0.0)
    ik._q_prev = saved
    return float(np.degrees(max(0.0, before - baseline_objective_rms(ik, r200.q, f.orientation_xyzw))))


def _print(res: dict) -> None:
    line = (f"  {res['label']:<34} {res['ms_mean']:7.3f} ms/frame (median {res['ms_median']:.3f}, first cold "
            f"{res['ms_first']:.1f}), iterations {res['iters_mean']:.1f} (max {res['iters_max']}), "
            f"stopped at max_iter {res['max_iter_frames']}/{res['frames']}, {res['limits']:.1f} joints on a limit, "
            f"200-iteration gain {res['opt_gain_deg']:.4f} deg")
    print(line)
    if "flexion" in res:
        print("    flexion RMS vs jointAngle (deg, ZXY of the links): "
              + ", ".join(f"{j[1:]} {v:.2f}" for j, v in res["flexion"].items()))
        if res["label"].startswith("before"):
            print("    flexion RMS vs jointAngle (deg, raw model coordinate): "
                  + ", ".join(f"{j[1:]} {v:.2f}" for j, v in res["raw"].items()))


def bench_file(path: str, passes: int, baseline_model: str) -> None:
    from exo_estimation.ingest.mvnx import read_mvnx
    from exo_estimation.kinematics.calibration import calibration_from_mvnx, default_calibration_source
    from exo_estimation.kinematics.ik import SegmentIK
    from exo_estimation.kinematics.mvn_joint_angles import MvnJointAngles
    from exo_estimation.model.human_model import HumanModel
    from exo_estimation.model.mvn_subject import geometry_from_mvnx, subject_urdf
    from exo_estimation.model.resolve import resolve_urdf

    info, frames = read_mvnx(path)
    print(f"{Path(path).name}: MVNX v{info.version or '?'} {info.configuration or ''} {info.frame_rate:g} Hz, "
          f"{len(frames)} frames x {passes} passes")
    angles = MvnJointAngles.from_mvnx(info) if info.joints else None
    base = HumanModel.from_urdf(resolve_urdf(baseline_model))
    eye = np.tile(np.eye(3), (23, 1, 1))
    before = run(f"before: previous IK, {baseline_model}", base, BaselineSegmentIK(base), frames, passes, angles, eye, False)
    subject = HumanModel.from_urdf_string(subject_urdf(geometry_from_mvnx(info)))
    cal = calibration_from_mvnx(subject, info, default_calibration_source(info))
    R_inv = np.array([np.asarray(cal.segment_R_link[s]).T for s in SEGMENT_NAMES])
    after = run(f"after: IK, subject model, {cal.source}", subject, SegmentIK(subject, segment_R_link=cal.segment_R_link),
                frames, passes, angles, R_inv, True)
    cal_b = calibration_from_mvnx(base, info, default_calibration_source(info))
    Rb_inv = np.array([np.asarray(cal_b.segment_R_link[s]).T for s in SEGMENT_NAMES])
    same = run(f"after: IK, {baseline_model}, {cal_b.source}", base, SegmentIK(base, segment_R_link=cal_b.segment_R_link),
               frames, passes, angles, Rb_inv, True)
    for r in (before, after, same):
        _print(r)
    print(f"  time ratio before / after: {before['ms_mean'] / after['ms_mean']:.1f}x (subject model), "
          f"{before['ms_mean'] / same['ms_mean']:.1f}x (same model {baseline_model})")


def bench_synthetic(rate: float, seconds: float, baseline_model: str) -> None:
    from exo_estimation.ingest import fake_mvn
    from exo_estimation.kinematics.ik import SegmentIK
    from exo_estimation.model.human_model import HumanModel
    from exo_estimation.model.resolve import resolve_urdf

    model = HumanModel.from_urdf(resolve_urdf(baseline_model))
    frames = list(fake_mvn.model_frames(model, fake_mvn.builtin_motion(model, rate, seconds)))
    print(f"synthetic: the fake suit's built-in motion on {baseline_model}, {rate:g} Hz, {len(frames)} frames")
    eye = np.tile(np.eye(3), (23, 1, 1))
    before = run("before: previous IK", model, BaselineSegmentIK(model), frames, 1, None, eye, False)
    after = run("after: IK", model, SegmentIK(model), frames, 1, None, eye, True)
    _print(before)
    _print(after)
    print(f"  time ratio before / after: {before['ms_mean'] / after['ms_mean']:.1f}x")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--files", nargs="*", default=None, help="MVNX files (default: the optional data's real exports)")
    ap.add_argument("--frames", type=int, default=480, help="frames timed per file (passes over it, warm start carried on)")
    ap.add_argument("--baseline-model", default=None, help="model of the 'before' run (default humanSubject01 if present)")
    args = ap.parse_args(argv)
    baseline = args.baseline_model or ("humanSubject01" if optional_data.human_models_dir() else "exoSubject01")
    files = args.files
    if files is None:
        root = optional_data.realdata_dir()
        files = sorted(str(p) for p in (root / "xsens").glob("**/*.mvnx")) if root else []
        if not files:
            print(f"no real recordings: {optional_data.absent_reason('real files of other software (realdata/)')}")
    import os
    print(f"load average: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    for path in files:
        from exo_estimation.ingest.mvnx import iter_mvnx
        n = sum(1 for _ in iter_mvnx(path)[1])
        bench_file(path, max(1, -(-args.frames // max(n, 1))), baseline)
    bench_synthetic(240.0, 2.0, baseline)
    return 0


if __name__ == "__main__":
    sys.exit(main())
