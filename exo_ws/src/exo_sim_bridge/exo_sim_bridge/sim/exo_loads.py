"""Exoskeleton loads on the simulated subject: the PAEXO wrenches (seed 003 §II-E, §IV-B).

An exo source is any callable ``exo(t, q) -> (forces_world (3, 3) N, points (3, 3) m[,
moments_world (3, 3) N m])`` giving the forces on ``EXO_LINKS = (RightUpperArm, LeftUpperArm,
Pelvis)`` (world coordinates), their application points in the link frames and, optionally, a
moment on each link (world coordinates; absent = pure forces). ``unpack`` normalizes both forms.
``paexo_source`` wires the PAEXO model of ``exo_control.paexo`` (shoulder angles eq. 13-16 ->
support table / default model -> forces; by default the hip belt also carries the couple that
keeps the weightless device in equilibrium, ``exo_control/paexo/forces.py``, so the device's net
wrench on the subject is only its weight ``device_mass * g`` at the belt).
"""
from __future__ import annotations

from typing import Callable

import numpy as np

from exo_sim_bridge.errors import SimParameterError
from exo_sim_bridge.sim.subject import EXO_LINKS

ExoSource = Callable[[float, np.ndarray], tuple[np.ndarray, np.ndarray]]


def unpack(out) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(forces_world, points, moments_world) of an exo source's output (moments zero if absent)."""
    forces, points = np.asarray(out[0], float), np.asarray(out[1], float)
    moments = np.asarray(out[2], float) if len(out) > 2 else np.zeros_like(forces)
    return forces, points, moments


def paexo_source(subject, support_level: float = 1.0, config=None, device_mass: float = 0.0,
                 belt_couple: bool = True) -> ExoSource:
    """PAEXO wrenches as an exo source returning (forces, points, moments) (``subject``: a
    SimSubject or a HumanModel; ``config``: an ``exo_control.paexo.forces.PaexoConfig``, else one
    from ``support_level``, ``device_mass`` (kg, on the belt) and ``belt_couple``)."""
    from exo_control.paexo.forces import PaexoConfig, paexo_forces
    from exo_control.paexo.kinematics import paexo_link_placements, shoulder_angles

    if config is None:
        if not np.isfinite(support_level) or support_level < 0:
            raise SimParameterError("support_level", f"must be >= 0, got {support_level}")
        if not np.isfinite(device_mass) or device_mass < 0:
            raise SimParameterError("device_mass", f"must be >= 0 kg, got {device_mass}")
        config = PaexoConfig(support_level=float(support_level), device_mass=float(device_mass),
                             belt_couple=bool(belt_couple))
    model = getattr(subject, "human", subject).model
    data = model.createData()

    def source(t: float, q: np.ndarray):
        placements = paexo_link_placements(model, data, q)
        out = paexo_forces(shoulder_angles(model, q, "right"), shoulder_angles(model, q, "left"),
                           placements, config)
        by_link = {lf.link: lf for lf in out.links}
        forces = np.array([by_link[link].force_world for link in EXO_LINKS])
        points = np.array([by_link[link].point for link in EXO_LINKS])
        moments = np.array([by_link[link].moment_world for link in EXO_LINKS])
        return forces, points, moments

    return source
