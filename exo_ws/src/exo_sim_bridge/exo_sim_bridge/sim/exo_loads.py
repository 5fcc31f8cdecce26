"""Exoskeleton loads on the simulated subject: the PAEXO pure forces (seed 003 §II-E, §IV-B).

An exo source is any callable ``exo(t, q) -> (forces_world (3, 3) N, points (3, 3) m)`` giving
pure forces on ``EXO_LINKS = (RightUpperArm, LeftUpperArm, Pelvis)`` (world coordinates) and
their application points in the link frames. ``paexo_source`` wires the PAEXO model of
``exo_control.paexo`` (shoulder angles eq. 13-16 -> support table / default model -> forces).
"""
from __future__ import annotations

from typing import Callable

import numpy as np

from exo_sim_bridge.errors import SimParameterError
from exo_sim_bridge.sim.subject import EXO_LINKS

ExoSource = Callable[[float, np.ndarray], tuple[np.ndarray, np.ndarray]]


def paexo_source(subject, support_level: float = 1.0, config=None) -> ExoSource:
    """PAEXO forces as an exo source (``subject``: a SimSubject or a HumanModel; ``config``: an
    ``exo_control.paexo.forces.PaexoConfig``)."""
    from exo_control.paexo.forces import PaexoConfig, paexo_forces
    from exo_control.paexo.kinematics import paexo_link_placements, shoulder_angles

    if config is None:
        if not np.isfinite(support_level) or support_level < 0:
            raise SimParameterError("support_level", f"must be >= 0, got {support_level}")
        config = PaexoConfig(support_level=float(support_level))
    model = getattr(subject, "human", subject).model
    data = model.createData()

    def source(t: float, q: np.ndarray):
        placements = paexo_link_placements(model, data, q)
        out = paexo_forces(shoulder_angles(model, q, "right"), shoulder_angles(model, q, "left"),
                           placements, config)
        by_link = {lf.link: lf for lf in out.links}
        forces = np.array([by_link[link].force_world for link in EXO_LINKS])
        points = np.array([by_link[link].point for link in EXO_LINKS])
        return forces, points

    return source
