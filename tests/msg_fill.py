"""Fill any ROS 2 message with random non-default values by introspection, and diff two messages.

Used by the exo_msgs round-trip test and its publisher peer (msg_roundtrip_peer.py): both
build the same message from the same seed, so the receiver knows exactly what was sent.
Introspection: ``get_fields_and_field_types()`` gives rosidl type strings such as ``double``,
``string``, ``double[36]``, ``sequence<string>``, ``sequence<sensor_msgs/Imu>``, ``std_msgs/Header``.
"""
from __future__ import annotations

import importlib
import re
import zlib
from pathlib import Path
from typing import Any

import numpy as np

MSG_DIR = Path(__file__).resolve().parents[1] / "exo_ws" / "src" / "exo_msgs" / "msg"

_INT_RANGES = {
    "int8": (-128, 127), "uint8": (1, 255), "int16": (-2**15, 2**15 - 1), "uint16": (1, 2**16 - 1),
    "int32": (-2**31, 2**31 - 1), "uint32": (1, 2**32 - 1), "int64": (-2**63, 2**63 - 1),
    "uint64": (1, 2**64 - 1),
}
_ALPHABET = list("abcXYZ_019 -/äµ€✓")
_SEQUENCE = re.compile(r"^sequence<(.+?)(?:, (\d+))?>$")
_ARRAY = re.compile(r"^(.+)\[(\d+)\]$")
_STRING = re.compile(r"^w?string(?:<(\d+)>)?$")


def exo_msg_names() -> list[str]:
    """The names of every exo_msgs message, from the .msg files (e.g. 'ImuFrame')."""
    return sorted(p.stem for p in MSG_DIR.glob("*.msg"))


def message_class(type_name: str) -> type:
    """'pkg/Name' or 'pkg/msg/Name' -> the generated class."""
    parts = type_name.split("/")
    return getattr(importlib.import_module(f"{parts[0]}.msg"), parts[-1])


def rng_for(seed: int, name: str) -> np.random.Generator:
    """A generator that depends only on (seed, name): sender and receiver draw the same values."""
    return np.random.default_rng([seed, zlib.crc32(name.encode())])


def random_message(cls: type, rng: np.random.Generator) -> Any:
    """An instance of `cls` with every field set to a random non-default value."""
    msg = cls()
    for field, type_str in cls.get_fields_and_field_types().items():
        setattr(msg, field, random_value(type_str, rng))
    return msg


def random_value(type_str: str, rng: np.random.Generator) -> Any:
    """A random non-default value of a rosidl field type string."""
    m = _SEQUENCE.match(type_str)
    if m:
        bound = int(m.group(2)) if m.group(2) else 4
        n = int(rng.integers(1, bound + 1))
        return [random_value(m.group(1), rng) for _ in range(n)]
    m = _ARRAY.match(type_str)
    if m:
        return [random_value(m.group(1), rng) for _ in range(int(m.group(2)))]
    m = _STRING.match(type_str)
    if m:
        bound = int(m.group(1)) if m.group(1) else 12
        n = int(rng.integers(1, bound + 1))
        return "".join(rng.choice(_ALPHABET, size=n))
    if type_str == "boolean":
        return True
    if type_str in _INT_RANGES:
        lo, hi = _INT_RANGES[type_str]
        value = int(rng.integers(lo, hi, endpoint=True, dtype=np.int64 if type_str != "uint64" else np.uint64))
        return value or 1
    if type_str == "double":
        return float(rng.normal(0.0, 100.0)) or 1.5
    if type_str == "float":
        return float(np.float32(rng.normal(0.0, 100.0))) or 1.5
    if type_str in ("octet", "byte"):
        return bytes([int(rng.integers(1, 256))])
    if type_str == "char":
        return int(rng.integers(1, 128))
    if "/" in type_str:
        return random_message(message_class(type_str), rng)
    raise ValueError(f"random_value: unsupported field type '{type_str}'")


def _is_message(value: Any) -> bool:
    return hasattr(value, "get_fields_and_field_types")


def diff_messages(expected: Any, actual: Any, path: str = "") -> list[str]:
    """Every field path where `actual` differs from `expected` (exact equality, floats bit-exact)."""
    if _is_message(expected):
        if type(expected) is not type(actual):
            return [f"{path or '<msg>'}: type {type(actual).__name__} != {type(expected).__name__}"]
        out: list[str] = []
        for field in expected.get_fields_and_field_types():
            sub = f"{path}.{field}" if path else field
            out += diff_messages(getattr(expected, field), getattr(actual, field), sub)
        return out
    if isinstance(expected, (list, tuple, np.ndarray)) or type(expected).__name__ == "array":
        exp, act = list(expected), list(actual)
        if len(exp) != len(act):
            return [f"{path}: length {len(act)} != {len(exp)}"]
        out = []
        for i, (e, a) in enumerate(zip(exp, act)):
            out += diff_messages(e, a, f"{path}[{i}]")
        return out
    e = expected.item() if isinstance(expected, np.generic) else expected
    a = actual.item() if isinstance(actual, np.generic) else actual
    if type(e) is not type(a) or e != a:
        return [f"{path}: {a!r} != {e!r}"]
    return []
