"""Domain errors of exo_viz; each names the field (parameter, message field, bag topic) at fault."""
from __future__ import annotations


class VizError(Exception):
    """Base class. `field` names what is wrong (a parameter, a message field, a topic)."""

    def __init__(self, field: str, message: str):
        super().__init__(f"{field}: {message}" if field else message)
        self.field = field


class NeReferenceError(VizError):
    """The NE reference of the change mode cannot be built (bag unreadable, no joint torques)."""


class StateError(VizError):
    """A human state that cannot be drawn (unknown joint, bad quaternion, wrong lengths)."""
