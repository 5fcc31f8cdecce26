"""Per-trial features of the Flight Simulator sessions (seed 001 §4.5.2.5, §4.6.2).

Trials are segmented by the game's target id (one trial = from one target's appearance to
its hit or timeout). Features per trial: duration (s); max grasp force (N); mean and std of
the wrist PS and RUD angles (deg, forward kinematics of the joints, seed 001 §4.4.1) and of
the joint angles J1..J3 (deg); mean orientation errors mean|e_J1| (deg, "PS error") and
mean|e_J2| (units, "RUD error"); max |joint velocity| J1..J3 (deg/s); mean |assistive
torque| on J1, J2 (N m).
"""
from __future__ import annotations

import numpy as np

from exo_control.wexos.kinematics import WexosKinematics, wrist_angles

FEATURES = ("duration_s", "max_grasp_n", "mean_ps_deg", "std_ps_deg", "mean_rud_deg", "std_rud_deg",
            "mean_j1_deg", "std_j1_deg", "mean_j2_deg", "std_j2_deg", "mean_j3_deg", "std_j3_deg",
            "mean_err_ps_deg", "mean_err_rud_units", "max_vel_j1_deg_s", "max_vel_j2_deg_s",
            "max_vel_j3_deg_s", "mean_abs_assist_j1_nm", "mean_abs_assist_j2_nm", "result")


def batch_wrist_angles(q: np.ndarray, kin: WexosKinematics | None = None) -> np.ndarray:
    """(N, 3) wrist angles [PS, RUD, FE] (rad) of joint samples (N, 3) (vectorised FK)."""
    kin = kin or WexosKinematics()
    out = np.empty_like(q)
    for i in range(len(q)):
        out[i] = wrist_angles(kin.forward(q[i]))
    return out


def trial_features(rec, kin: WexosKinematics | None = None, stride: int = 5) -> list:
    """One dict per trial of a `SessionRecord`; wrist angles computed every `stride` samples."""
    rows = []
    for k, tid in enumerate(np.unique(rec.target_id)):
        m = rec.target_id == tid
        idx = np.flatnonzero(m)
        w = np.degrees(batch_wrist_angles(rec.q[idx[::stride]], kin))
        qd = np.degrees(rec.q[m])
        v = np.degrees(np.abs(rec.qd[m]))
        rows.append({
            "target": int(tid),
            "duration_s": float(rec.t[idx[-1]] - rec.t[idx[0]] + (rec.t[1] - rec.t[0] if len(rec.t) > 1 else 0)),
            "max_grasp_n": float(rec.grasp[m].max()),
            "mean_ps_deg": float(w[:, 0].mean()), "std_ps_deg": float(w[:, 0].std()),
            "mean_rud_deg": float(w[:, 1].mean()), "std_rud_deg": float(w[:, 1].std()),
            **{f"mean_j{j + 1}_deg": float(qd[:, j].mean()) for j in range(3)},
            **{f"std_j{j + 1}_deg": float(qd[:, j].std()) for j in range(3)},
            "mean_err_ps_deg": float(np.abs(rec.e_j1[m]).mean()),
            "mean_err_rud_units": float(np.abs(rec.e_j2[m]).mean()),
            **{f"max_vel_j{j + 1}_deg_s": float(v[:, j].max()) for j in range(3)},
            "mean_abs_assist_j1_nm": float(np.abs(rec.tau_a[m, 0]).mean()),
            "mean_abs_assist_j2_nm": float(np.abs(rec.tau_a[m, 1]).mean()),
            "result": int(rec.results[k]) if k < len(rec.results) else 0,
        })
    return rows
