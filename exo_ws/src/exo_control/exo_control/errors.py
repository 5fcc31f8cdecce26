"""Domain errors of exo_control. Each message names the offending field, line, key or link.

Nodes catch these per frame, publish a diagnostic and keep running (docs/conventions.md).
"""


class ExoControlError(Exception):
    """Base class of the package's errors."""


class ForceTableError(ExoControlError):
    """A PAEXO force table (CSV) that cannot be used. `line` is 1-based (0 = whole file)."""

    def __init__(self, source: str, line: int, message: str):
        where = f"{source}: line {line}" if line > 0 else source
        super().__init__(f"{where}: {message}")
        self.source = source
        self.line = line


class StateError(ExoControlError):
    """A human state that cannot be used (NaN/Inf, missing joint, bad quaternion). `field` names it."""

    def __init__(self, field: str, message: str):
        super().__init__(f"{field}: {message}")
        self.field = field


class ControlModelError(ExoControlError):
    """A model (URDF) that lacks a link/joint the controller needs, or a bad model parameter."""


class GameConfigError(ExoControlError):
    """A game parameter that cannot be used (non-positive size, wrong number of points...)."""


# --- W-EXOS wrist exoskeleton (seed 001 Ch. 4) and the Flight Simulator game ---------------


class UnreachableOrientation(ExoControlError):
    """A wrist orientation the W-EXOS chain cannot reach (seed 001 §4.4.1).

    With the non-perpendicular axes (gamma1 = 10 deg, gamma2 = 15 deg) the handle direction
    R @ a3 cannot come closer than 10 deg to the J1 axis; `reason` says which test failed.
    """

    def __init__(self, reason: str, wrist_angles_deg=None):
        where = "" if wrist_angles_deg is None else f" (PS, RUD, FE = {wrist_angles_deg} deg)"
        super().__init__(f"unreachable wrist orientation{where}: {reason}")
        self.reason = reason


class OutOfDeviceRange(UnreachableOrientation):
    """The orientation has inverse-kinematics solutions, but none inside the device joint ranges."""


class WexosParameterError(ExoControlError):
    """A W-EXOS parameter or input that cannot be used (wrong length, NaN, non-positive). `field` names it."""

    def __init__(self, field: str, message: str):
        super().__init__(f"{field}: {message}")
        self.field = field


# --- Exoskeleton model interface (exo_model/) and the devices of seeds 000, 001, 002 -------------


class ExoParameterError(ExoControlError):
    """A device parameter that cannot be used (wrong type, non-finite, out of range, unknown key).

    ``parameter`` names it as the registry and the node spell it (e.g. ``pressure_kpa``).
    """

    def __init__(self, parameter: str, message: str):
        super().__init__(f"{parameter}: {message}")
        self.parameter = parameter
        self.field = parameter


class UnknownExoModel(ExoParameterError):
    """An ``exo_model`` name that is not registered; the message lists the registered names."""

    def __init__(self, name: str, known):
        super().__init__("exo_model", f"unknown exoskeleton model {name!r}; known: {', '.join(sorted(known))}")
        self.name = name
