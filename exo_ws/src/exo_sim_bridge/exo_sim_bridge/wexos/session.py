"""One simulated Flight Simulator session in-process: device + subject + controller + game.

Loop at `dt` (default 0.02 s = 50 Hz, the game/control rate): the subject perceives the game
errors, the controller (seed 001 eq. 4.9-4.11; MODE_ASSIST or MODE_TRANSPARENT for
no-assist) commands the joints through the safety layer, the device integrates, the game
advances with J1 -> roll and J2 -> pitch. The controller's friction compensation uses the
simulated device's friction law (what identifying it on this device would give).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from exo_control.game.flight import FlightGame, FlightParams
from exo_control.wexos.control import MODE_ASSIST, MODE_TRANSPARENT, WexosController
from exo_sim_bridge.wexos.device import DeviceParams, WexosDevice
from exo_sim_bridge.wexos.subject import SimulatedSubject, SubjectParams


@dataclass
class SessionRecord:
    """Samples (N,) / (N, 3): t s, target_id, q rad, qd rad/s, grasp N, e_j1 deg, e_j2 units,
    tau N m (total), tau_a N m (assistive); `results` per target (GameStatus RESULT_*)."""
    t: np.ndarray
    target_id: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    grasp: np.ndarray
    e_j1: np.ndarray
    e_j2: np.ndarray
    tau: np.ndarray
    tau_a: np.ndarray
    results: list


def run_session(subject: SubjectParams, assist: bool, game: FlightParams | None = None,
                dt: float = 0.02, seed: int = 0, device: DeviceParams | None = None,
                max_time_s: float | None = None) -> SessionRecord:
    game_p = game or FlightParams()
    dev_p = device or DeviceParams()
    g = FlightGame(game_p)
    dev = WexosDevice(dev_p)
    ctrl = WexosController(friction=dev_p.friction)
    rng = np.random.default_rng(seed)
    subj = SimulatedSubject(subject, dt, rng, (dev_p.ranges.lower[1], dev_p.ranges.upper[1]))
    mode = MODE_ASSIST if assist else MODE_TRANSPARENT
    g.start()
    limit = max_time_s or game_p.n_targets * game_p.trial_timeout_s
    rows = []
    while not g.done and g.time < limit:
        e1, e2 = g.errors()
        subj.observe(e1, e2)
        out = ctrl.command(mode, dev.q, dev.qd, e1, e2, state_age_s=0.0)
        tau_h = subj.torque(dev.q, dev.qd)
        rows.append((g.time, g.target_id, *dev.q, *dev.qd, subj.grasp_force(), e1, e2,
                     *out.joint_torque, *out.assistive_torque))
        dev.step(out.joint_torque, tau_h, dt)
        g.step(dev.q[0], dev.q[1], dt)
    a = np.array(rows)
    return SessionRecord(t=a[:, 0], target_id=a[:, 1].astype(int), q=a[:, 2:5], qd=a[:, 5:8],
                         grasp=a[:, 8], e_j1=a[:, 9], e_j2=a[:, 10], tau=a[:, 11:14],
                         tau_a=a[:, 14:17], results=list(g.results))
