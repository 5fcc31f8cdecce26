"""The ``exo_injection`` node without ROS: a human state message in, the device's support
wrenches as an ``exo_msgs/LinkWrenches`` out (any model of the registry: PAEXO, PAM, SEES, cam).

One object, used by the live node (``nodes/exo_injection.py``, rclpy messages) and by the virtual
study (``exo_sim_bridge.study``, rosbags messages of ``exo_bag.typestore.bag_kit()``): messages are
any objects with the ``exo_msgs/HumanState`` attributes, read by ``exo_estimation.convert``.

Per frame (``compute``): ``HumanState(joint_names, position, base pose, velocity)`` ->
``model.loads(state)`` (``ExoLoads``, docs/models/exo-interface.md); ``wrenches_msg`` builds the
message: per loaded link (``model.links``, as many as the device loads: PAEXO 3, PAM and cam 4,
SEES 5) the wrench ``[f; p x f + m]`` in link axes about the link origin (frame "link"), its 6x6
covariance (``force_variance J J^T`` + ``moment_variance`` on couples) and the application point
(link frame, m); ``source`` = the model name. A bad state raises ``StateError`` naming the field
(the node publishes an ERROR diagnostic and nothing else for that frame).
"""
from __future__ import annotations

from typing import Mapping

import numpy as np

from .registry import create_exo_model, exo_model_class, params_for, parameter_defaults
from .state import HumanState


class ExoInjectionCore:
    """Model by name + counters (see module docstring). ``params``: None, the model's dataclass,
    or a mapping of overrides (the node's declared parameters)."""

    def __init__(self, name: str, human, params=None):
        cls = exo_model_class(name)  # UnknownExoModel names the known ones
        self.name = cls.name
        if isinstance(params, Mapping):
            params = params_for(self.name, params)
        self.model = create_exo_model(self.name, human, params)
        self.frames = self.errors = self.clamped = 0
        self.last_error = ""

    @staticmethod
    def parameter_defaults(name: str) -> dict:
        """The model's parameters as ROS 2 values (what the node declares)."""
        return parameter_defaults(name)

    @property
    def links(self) -> tuple:
        return tuple(self.model.links)

    @staticmethod
    def state_of(msg, t: float = 0.0) -> HumanState:
        """``exo_control`` HumanState of an exo_msgs/HumanState (velocities when present)."""
        from exo_estimation import convert

        p, o = convert.base_pose_from_msg(msg)
        vel = np.asarray(msg.velocity, dtype=float) if len(msg.velocity) == len(msg.position) and len(msg.velocity) else None
        return HumanState(tuple(msg.joint_names), np.asarray(msg.position, dtype=float), p, o, vel, t)

    def compute(self, msg):
        """``ExoLoads`` of one HumanState message (``StateError`` names a bad field; counted)."""
        from exo_estimation import convert

        from ..errors import ExoControlError

        try:
            out = self.model.loads(self.state_of(msg, convert.stamp_from_msg(msg.header.stamp)))
        except ExoControlError as exc:
            self.errors += 1
            self.last_error = str(exc)
            raise
        self.frames += 1
        self.clamped += bool(out.clamped)
        return out

    def wrenches_msg(self, out, t: float, kit=None):
        """exo_msgs/LinkWrenches of ``out`` stamped ``t`` (s): frame "link", covariances, points."""
        from exo_estimation import convert

        kw = {} if kit is None else {"kit": kit}
        return convert.link_wrenches_to_msg((out.links, out.wrenches_link), self.name, t, frame="link",
                                            covariances=out.covariances, application_points=out.points, **kw)
