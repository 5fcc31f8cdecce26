"""ROS 2 message type names <-> the generated Python classes (importlib only, no rclpy).

Type names as the ROS graph reports them: ``exo_msgs/msg/ImuFrame``; the short form
``exo_msgs/ImuFrame`` is accepted too.
"""
from __future__ import annotations

import importlib
import re

from .errors import MessageTypeError

_TYPE = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)/(?:msg/)?([A-Z][A-Za-z0-9]*)$")


def parse_type_name(type_name: str) -> tuple[str, str]:
    """('exo_msgs', 'ImuFrame') from 'exo_msgs/msg/ImuFrame' or 'exo_msgs/ImuFrame'."""
    m = _TYPE.match(type_name.strip())
    if not m:
        raise MessageTypeError(f"'{type_name}' is not a message type name like 'exo_msgs/msg/ImuFrame'")
    return m.group(1), m.group(2)


def import_message(type_name: str) -> type:
    """The Python class of a message type (e.g. exo_msgs.msg.ImuFrame)."""
    package, name = parse_type_name(type_name)
    try:
        module = importlib.import_module(f"{package}.msg")
    except ImportError as exc:
        raise MessageTypeError(f"message package '{package}' cannot be imported ({exc})") from exc
    cls = getattr(module, name, None)
    if cls is None or not hasattr(cls, "get_fields_and_field_types"):
        raise MessageTypeError(f"package '{package}' has no message '{name}'")
    return cls


def type_name_of(msg_or_cls: object) -> str:
    """'pkg/msg/Name' of a message instance or class."""
    cls = msg_or_cls if isinstance(msg_or_cls, type) else type(msg_or_cls)
    return f"{cls.__module__.split('.')[0]}/msg/{cls.__name__}"
