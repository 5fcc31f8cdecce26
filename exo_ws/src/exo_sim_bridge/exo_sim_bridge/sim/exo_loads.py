"""Exoskeleton loads on the simulated subject: any model of the exoskeleton interface
(``exo_control.exo_model``: PAEXO seed 003, PAM seed 000, SEES seed 001 Ch. 3, cam seed 002).

An exo source is any callable ``exo(t, q) -> (forces_world (e, 3) N, points (e, 3) m[,
moments_world (e, 3) N m])`` giving the forces on the links ``links_of(exo)`` (its ``links``
attribute; PAEXO's ``EXO_LINKS = (RightUpperArm, LeftUpperArm, Pelvis)`` when it has none), in
world coordinates, their application points in the link frames and, optionally, a free moment
on each link (world coordinates; absent = pure forces). ``unpack`` normalizes both forms.

``model_source(subject, name, params)`` wires the registry's model ``name`` on the subject's
``HumanModel`` (docs/models/exo-interface.md, "the simulation"): ``model.loads_at(q)`` per sample,
rows in the order of ``model.links`` (PAEXO 3, PAM and cam 4, SEES 5 links), so the simulated
subject wears exactly what ``exo_injection`` computes from the same state and parameters, and
the MuJoCo truth contains exactly the wrenches the estimator is given (each device's anchor
reactions balance it: the net wrench on the subject is the device's weight at its centre of
mass; PAEXO with ``belt_couple: false`` is seed 003's pure forces, unbalanced).
``paexo_source`` is the PAEXO case with the former keyword arguments.
"""
from __future__ import annotations

from typing import Callable, Mapping

import numpy as np

from exo_sim_bridge.errors import SimParameterError
from exo_sim_bridge.sim.subject import EXO_LINKS

ExoSource = Callable[[float, np.ndarray], tuple[np.ndarray, np.ndarray]]


def unpack(out) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(forces_world, points, moments_world) of an exo source's output (moments zero if absent)."""
    forces, points = np.asarray(out[0], float), np.asarray(out[1], float)
    moments = np.asarray(out[2], float) if len(out) > 2 else np.zeros_like(forces)
    return forces, points, moments


def links_of(source) -> tuple:
    """The links an exo source loads, in the order of its rows (PAEXO's three by default)."""
    return tuple(getattr(source, "links", EXO_LINKS))


class ModelSource:
    """An exo source of an ``exo_control.exo_model`` model (see module docstring)."""

    def __init__(self, model):
        self.model = model
        self.name = model.name
        self.links = tuple(model.links)
        self._last = (None, None)  # (q bytes, ExoLoads): sim_human asks twice per sample (truth, published truth)

    def loads(self, q):
        """The model's ``ExoLoads`` at the Pinocchio configuration ``q`` (the last one remembered:
        1.4 ms per PAEXO evaluation, 2026-12-17)."""
        q = np.asarray(q, dtype=float)
        key = q.tobytes()
        if self._last[0] != key:
            self._last = (key, self.model.loads_at(q))
        return self._last[1]

    def __call__(self, t: float, q: np.ndarray):
        out = self.loads(q)
        return out.forces_world, out.points, out.moments_world


def model_source(subject, name: str, params=None) -> ModelSource:
    """The exo source of the registry's model ``name`` (paexo, pam, sees, cam) on ``subject`` (a
    SimSubject or a HumanModel); ``params``: None (the seed's device), the model's dataclass or a
    mapping of overrides. A bad name or value is a ``SimParameterError`` naming it (``exo_model``
    or ``exo.<parameter>``)."""
    from exo_control.errors import ExoParameterError
    from exo_control.exo_model import create_exo_model

    human = getattr(subject, "human", subject)
    try:
        if isinstance(params, Mapping):
            from exo_control.exo_model.registry import params_for
            params = params_for(name, params)
        return ModelSource(create_exo_model(name, human, params))
    except ExoParameterError as exc:
        where = "exo_model" if exc.parameter == "exo_model" else f"exo.{exc.parameter}"
        raise SimParameterError(where, str(exc).split(": ", 1)[-1]) from None


def paexo_source(subject, support_level: float = 1.0, config=None, device_mass: float = 0.0,
                 belt_couple: bool = True) -> ModelSource:
    """PAEXO wrenches as an exo source returning (forces, points, moments) (``subject``: a
    SimSubject or a HumanModel; ``config``: an ``exo_control.paexo.forces.PaexoConfig``, else one
    from ``support_level``, ``device_mass`` (kg, on the belt) and ``belt_couple``)."""
    from exo_control.paexo.model import PaexoModel, PaexoParams

    if config is None:
        if not np.isfinite(support_level) or support_level < 0:
            raise SimParameterError("support_level", f"must be >= 0, got {support_level}")
        if not np.isfinite(device_mass) or device_mass < 0:
            raise SimParameterError("device_mass", f"must be >= 0 kg, got {device_mass}")
        params = PaexoParams(support_level=float(support_level), device_mass=float(device_mass),
                             belt_couple=bool(belt_couple))
        return ModelSource(PaexoModel(getattr(subject, "human", subject), params))
    return ModelSource(PaexoModel(getattr(subject, "human", subject), None, config=config))
