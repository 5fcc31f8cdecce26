"""Domain errors of exo_sim_bridge (see docs/conventions.md, "Errors").

Every error says which file / topic / field is wrong. Other parts of the package may add classes.
"""
from __future__ import annotations


class ExoSimBridgeError(Exception):
    """Base of the package's errors."""


class SimError(ExoSimBridgeError):
    """Base of the simulated-subject errors (exo_sim_bridge/sim/)."""


class SimParameterError(SimError, ValueError):
    """A simulation parameter is out of range; ``parameter`` names it (e.g. ``tool_mass``)."""

    def __init__(self, parameter: str, message: str):
        super().__init__(f"parameter '{parameter}': {message}")
        self.parameter = parameter


class TargetOutOfReach(SimParameterError):
    """A pointing target (or start point) cannot be reached by the tool tip with the feet fixed."""


class SimModelError(SimError):
    """The subject's URDF cannot be prepared for / compiled by MuJoCo."""


class MotionSolveError(SimError):
    """The prescribed-motion solver (IK / differential IK) failed to meet its tasks."""
