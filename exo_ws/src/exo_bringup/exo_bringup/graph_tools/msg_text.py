"""A message as YAML text, by introspection (``get_fields_and_field_types``), for `exo echo`.

Works on any generated ROS 2 Python message (duck-typed: no rclpy import). With ``full=True``
the text is valid YAML whose ``yaml.safe_load`` gives back every field value (floats in
``repr`` form, NaN/inf as ``.nan``/``.inf``, strings double-quoted); otherwise sequences longer
than ``max_items`` are shortened to their first items followed by ``...`` and a comment giving
the length.
"""
from __future__ import annotations

import array
import json
import math
from collections.abc import Sequence
from typing import Any


def is_message(value: Any) -> bool:
    """True for a generated ROS 2 message instance."""
    return hasattr(value, "get_fields_and_field_types") and not isinstance(value, type)


def message_to_text(msg: Any, full: bool = False, max_items: int = 5) -> str:
    """The YAML-like text of `msg` (one field per line, nested messages indented by 2)."""
    if not is_message(msg):
        raise TypeError(f"not a ROS 2 message: {type(msg).__name__}")
    return "\n".join(_message_lines(msg, full, max_items)) or "{}"


def _message_lines(msg: Any, full: bool, max_items: int) -> list[str]:
    lines: list[str] = []
    for name in msg.get_fields_and_field_types():
        value = getattr(msg, name)
        lines.extend(_field_lines(name, value, full, max_items))
    return lines


def _field_lines(name: str, value: Any, full: bool, max_items: int) -> list[str]:
    if is_message(value):
        inner = _message_lines(value, full, max_items)
        return [f"{name}:"] + ["  " + line for line in inner] if inner else [f"{name}: {{}}"]
    if _is_sequence(value):
        items = list(value)
        shown = items if full or len(items) <= max_items else items[:max_items]
        more = len(items) - len(shown)
        if items and is_message(items[0]):
            lines = [f"{name}:"] if items else [f"{name}: []"]
            for item in shown:
                inner = _message_lines(item, full, max_items) or ["{}"]
                lines.append("- " + inner[0])
                lines.extend("  " + line for line in inner[1:])
            if more:
                lines.append(f"- '...'  # {len(items)} items")
            return lines
        text = ", ".join(scalar_text(v) for v in shown)
        if more:
            return [f"{name}: [{text}, '...']  # {len(items)} items"]
        return [f"{name}: [{text}]"]
    return [f"{name}: {scalar_text(value)}"]


def _is_sequence(value: Any) -> bool:
    """Lists (sequences of strings/messages), array.array (numeric sequences), numpy (fixed arrays)."""
    if isinstance(value, (str, bytes)):
        return False
    if isinstance(value, (Sequence, array.array)):
        return True
    return getattr(value, "ndim", 0) >= 1  # numpy.ndarray


def scalar_text(value: Any) -> str:
    """YAML text of one scalar field value (bool, int, float, str, byte)."""
    if hasattr(value, "item") and not isinstance(value, (str, bytes)):
        value = value.item()  # numpy scalar
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return ".nan"
        if math.isinf(value):
            return ".inf" if value > 0 else "-.inf"
        text = repr(value)
        mantissa, e, exponent = text.partition("e")
        if e and "." not in mantissa:  # YAML 1.1 (PyYAML) reads 1e-300 as a string, 1.0e-300 as a float
            text = f"{mantissa}.0e{exponent}"
        return text
    if isinstance(value, bytes):
        return str(value[0]) if len(value) == 1 else json.dumps(list(value))
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    return json.dumps(str(value))
