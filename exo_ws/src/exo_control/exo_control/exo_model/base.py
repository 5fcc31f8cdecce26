"""The exoskeleton model interface: a human state in, support wrenches with covariance, the
device's weight and the anchor reactions that balance it out (``loads.ExoLoads``).

Every device (PAEXO, PAM, SEES, cam) is one ``ExoModel`` subclass with a frozen parameters
dataclass ``Params`` (defaults = the seed's device) and a registry name (``registry``). The
contract:

* ``model = SomeModel(human, params)`` once (``human``: an ``exo_estimation`` ``HumanModel`` or
  a ``pin.Model`` with a free-flyer root); ``model.links`` are the human links it loads,
  ``model.required_joints`` the joints a state must carry;
* per frame ``model.loads(state)`` (a ``state.HumanState``: base pose + joint positions
  [velocities] by name) or ``model.loads_at(q, v)`` (a Pinocchio configuration) -> ``ExoLoads``;
  pure except for the model's kinematics workspace (one model per thread);
* ``StateError`` names a bad state field (missing joint, NaN, bad quaternion);
  ``ExoParameterError`` a bad parameter, at construction.

A subclass implements ``links`` and ``_loads(kin)`` (and ``_setup()`` to derive its working
objects from ``params``) (``kin``: the ``HumanKinematics`` after the
forward kinematics), usually by computing the wrenches on the limbs and letting
``_balanced(...)`` add the anchor reactions (``balance``).
"""
from __future__ import annotations

from abc import ABC, abstractmethod
from typing import ClassVar

import numpy as np

from ..errors import ExoParameterError
from .balance import anchor_loads
from .loads import GRAVITY_WORLD, DeviceWeight, ExoLoads, support_wrench
from .state import HumanKinematics, HumanState


class ExoModel(ABC):
    """Base class of the exoskeleton models (contract in the module docstring)."""

    name: ClassVar[str] = ""
    Params: ClassVar[type]

    def __init__(self, human, params=None):
        if params is None:
            params = self.Params()
        if not isinstance(params, self.Params):
            raise ExoParameterError("params", f"{type(self).__name__} takes {self.Params.__name__}, "
                                              f"got {type(params).__name__}")
        self.params = params
        self._setup()
        self.kin = HumanKinematics(human, self.kinematic_links())

    def _setup(self) -> None:
        """Derive the device's working objects from ``self.params`` (before the kinematics)."""

    @property
    @abstractmethod
    def links(self) -> tuple:
        """Human links the support wrenches act on, in the order of ``ExoLoads.wrenches``."""

    def kinematic_links(self) -> tuple:
        """Links whose placements the model reads (default: ``links``)."""
        return tuple(self.links)

    @property
    def required_joints(self) -> tuple:
        """Joints a ``HumanState`` must carry (those between the base and ``kinematic_links``)."""
        return self.kin.required_joints

    def loads(self, state: HumanState) -> ExoLoads:
        """Support wrenches for one human state (``StateError`` names a bad field)."""
        return self.loads_at(self.kin.configuration(state), self.kin.velocity(state))

    def loads_at(self, q, v=None) -> ExoLoads:
        """Support wrenches at the Pinocchio configuration ``q`` (velocity ``v`` optional)."""
        self.kin.update(q, v)
        return self._loads(self.kin)

    @abstractmethod
    def _loads(self, kin: HumanKinematics) -> ExoLoads:
        """The device's loads once ``kin`` holds the forward kinematics."""

    # -- helper for devices with a frame strapped to anchor links -----------------------------
    def _balanced(self, kin: HumanKinematics, limb, anchors, mass: float, com_world, force_variance: float,
                  moment_variance: float, channels=None, clamped: bool = False) -> ExoLoads:
        """ExoLoads of the limb wrenches plus the anchor reactions that balance the device.

        ``limb``: ``(link, point, force_world, moment_world)`` tuples (point in the link frame);
        ``anchors``: ``balance.Anchor`` tuples; ``com_world`` the device CoM (m, world).
        """
        wrenches = []
        applied = []
        for link, point, f, m in limb:
            X = kin.placement(link)
            w = support_wrench(link, X, point, f, m, force_variance, moment_variance if np.any(m) else 0.0)
            wrenches.append(w)
            applied.append((w.point_world, w.force_world, w.moment_world))
        a_world = [kin.point_world(a.link, a.point) for a in anchors]
        for a, (F, M) in zip(anchors, anchor_loads(applied, a_world, [a.share for a in anchors], mass,
                                                  com_world, GRAVITY_WORLD)):
            wrenches.append(support_wrench(a.link, kin.placement(a.link), a.point, F, M, force_variance,
                                           moment_variance))
        return ExoLoads(self.name, tuple(wrenches), DeviceWeight(float(mass), np.asarray(com_world, float)),
                        dict(channels or {}), bool(clamped))
