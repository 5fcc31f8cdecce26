"""One parameter schema per node: a dataclass whose fields carry default, unit, range and
description, used by the live node and by the offline tools alike.

    @dataclass(frozen=True)
    class HumanStateParams(ParamsBase):
        rate_hz: float = param(240.0, "suit sample rate", unit="Hz", low=1.0, high=2000.0)
        velocity_source: str = param("gyros", "joint rates from", choices=("gyros", "segments"))

- `declare(node, *classes)`: the node's `declare_parameter` calls, one per field, with a
  `ParameterDescriptor` (description with the unit, `FloatingPointRange` / `IntegerRange`,
  the choices in `additional_constraints`); returns the instances read back (validated);
- `from_ros_yaml(path, node_name, *classes)`: the same instances from a standard ROS 2
  parameter file (`/**` then `node_name` / `/node_name`, `ros__parameters`), for
  `exo reestimate --params` and `exo estimate --params`;
- `from_mapping(cls, mapping)`: from a plain dict (unknown keys are errors naming the key and
  the known ones; values are checked against type, range and choices).

This module imports no ROS package at import time (rclpy only inside `declare`), so cores that
define their parameters with it stay ROS-free.
"""
from __future__ import annotations

import dataclasses
import math
import os
from dataclasses import dataclass
from typing import Any, Mapping, Sequence

_META = "exo_param"


class ParameterError(ValueError):
    """A parameter value is of the wrong type, out of range, not one of its choices, or unknown;
    `name` names it."""

    def __init__(self, name: str, message: str):
        super().__init__(f"parameter '{name}': {message}")
        self.name = name


@dataclass(frozen=True)
class Spec:
    description: str
    unit: str = ""
    low: float | None = None
    high: float | None = None
    choices: tuple | None = None
    kind: str = ""  # "" = from the default; "str[]" for a string list whose default is empty

    def text(self) -> str:
        unit = f" [{self.unit}]" if self.unit else ""
        rng = ""
        if self.low is not None or self.high is not None:
            rng = f" (range {self.low if self.low is not None else '-inf'} .. {self.high if self.high is not None else 'inf'})"
        choices = f" (one of: {', '.join(map(str, self.choices))})" if self.choices else ""
        return f"{self.description}{unit}{rng}{choices}"


def param(default, description: str, *, unit: str = "", low: float | None = None, high: float | None = None,
          choices: Sequence | None = None, kind: str = ""):
    """A dataclass field with its parameter spec (list defaults are stored as tuples)."""
    if isinstance(default, list):
        default = tuple(default)
    spec = Spec(description, unit, low, high, tuple(choices) if choices else None, kind)
    return dataclasses.field(default=default, metadata={_META: spec})


def specs(cls) -> list[tuple[str, Spec, Any]]:
    """(name, spec, default) of every parameter field of `cls`."""
    out = []
    for f in dataclasses.fields(cls):
        if _META in f.metadata:
            out.append((f.name, f.metadata[_META], f.default))
    return out


def _kind(default, spec: Spec | None = None) -> str:
    if spec is not None and spec.kind:
        return spec.kind
    if isinstance(default, bool):
        return "bool"
    if isinstance(default, int):
        return "int"
    if isinstance(default, float):
        return "float"
    if isinstance(default, str):
        return "str"
    if isinstance(default, tuple):
        if default and all(isinstance(x, str) for x in default):
            return "str[]"
        return "float[]"
    raise TypeError(f"unsupported parameter default {default!r}")


def _coerce(name: str, spec: Spec, default, value):
    kind = _kind(default, spec)
    try:
        if kind == "bool":
            if not isinstance(value, bool):
                raise TypeError
            v = value
        elif kind == "int":
            if isinstance(value, bool) or not float(value).is_integer():
                raise TypeError
            v = int(value)
        elif kind == "float":
            if isinstance(value, bool):
                raise TypeError
            v = float(value)
            if not math.isfinite(v):
                raise ParameterError(name, f"must be finite, got {value!r}")
        elif kind == "str":
            if not isinstance(value, str):
                raise TypeError
            v = value
        elif kind == "str[]":
            v = tuple(str(x) for x in value) if not isinstance(value, str) else (value,)
        else:  # float[] (an empty default tuple is a float array)
            if isinstance(value, (str, bytes)):
                raise TypeError
            v = tuple(float(x) for x in value)
            if not all(math.isfinite(x) for x in v):
                raise ParameterError(name, f"values must be finite, got {value!r}")
    except (TypeError, ValueError) as exc:
        if isinstance(exc, ParameterError):
            raise
        raise ParameterError(name, f"expected {kind}, got {value!r}") from None
    values = v if isinstance(v, tuple) else (v,)
    if kind in ("int", "float", "float[]"):
        for x in values:
            if spec.low is not None and x < spec.low or spec.high is not None and x > spec.high:
                raise ParameterError(name, f"{x!r} outside [{spec.low}, {spec.high}] {spec.unit}".rstrip())
    if spec.choices is not None and v not in spec.choices:
        raise ParameterError(name, f"{v!r} is not one of {', '.join(map(repr, spec.choices))}")
    return v


class ParamsBase:
    """Mixin of the parameter dataclasses: validation in `__post_init__`, `replace`, `to_dict`."""

    def __post_init__(self) -> None:
        for name, spec, default in specs(type(self)):
            object.__setattr__(self, name, _coerce(name, spec, default, getattr(self, name)))
        self.check()

    def check(self) -> None:
        """Cross-field checks of a subclass (raise ParameterError)."""

    def replace(self, **changes):
        return dataclasses.replace(self, **changes)

    def to_dict(self) -> dict:
        return {n: (list(v) if isinstance(v, tuple) else v) for n, v in
                ((name, getattr(self, name)) for name, _, _ in specs(type(self)))}


def from_mapping(cls, data: Mapping[str, Any], *, where: str = "", allow_unknown: bool = False):
    """An instance of `cls` with the values of `data` (missing keys: defaults)."""
    known = {name for name, _, _ in specs(cls)}
    unknown = sorted(set(data) - known)
    if unknown and not allow_unknown:
        raise ParameterError(unknown[0], f"unknown{' in ' + where if where else ''} (known: {', '.join(sorted(known))})")
    return cls(**{k: v for k, v in data.items() if k in known})


def read_ros_yaml(path: str | os.PathLike, node_name: str) -> dict:
    """The `ros__parameters` of `node_name` in a ROS 2 parameter file: `/**` first, then
    `node_name` and `/node_name` (later wins). ParameterError naming the file on bad content."""
    import yaml

    try:
        with open(path, encoding="utf-8") as fh:
            data = yaml.safe_load(fh) or {}
    except (OSError, yaml.YAMLError) as exc:
        raise ParameterError("params_file", f"cannot read ROS 2 parameter file {path}: {exc}") from None
    if not isinstance(data, Mapping):
        raise ParameterError("params_file", f"{path}: not a mapping of node names")
    out: dict = {}
    for key in ("/**", node_name, "/" + node_name):
        entry = data.get(key)
        if entry is None:
            continue
        if not isinstance(entry, Mapping) or not isinstance(entry.get("ros__parameters", {}), Mapping):
            raise ParameterError("params_file", f"{path}: '{key}' must hold 'ros__parameters:' (a mapping)")
        out.update(entry.get("ros__parameters") or {})
    return out


def from_ros_yaml(path: str | os.PathLike | None, node_name: str, *classes):
    """Instances of `classes` from the node's section of a ROS 2 parameter file (no file: the
    defaults). Keys no class knows are errors (a misspelt parameter must not be ignored)."""
    values = read_ros_yaml(path, node_name) if path else {}
    return _split(values, classes, f"{path} [{node_name}]")


def _split(values: Mapping, classes, where: str):
    known = set().union(*({n for n, _, _ in specs(c)} for c in classes))
    unknown = sorted(set(values) - known)
    if unknown:
        raise ParameterError(unknown[0], f"unknown in {where} (known: {', '.join(sorted(known))})")
    out = tuple(from_mapping(c, values, allow_unknown=True) for c in classes)
    return out[0] if len(out) == 1 else out


def declare(node, *classes):
    """Declare every field of `classes` on an rclpy node (with descriptors) and return the
    instances read back. ParameterError (a ValueError) names a bad value."""
    from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor

    values = {}
    for cls in classes:
        for name, spec, default in specs(cls):
            kind = _kind(default, spec)
            # dynamic typing: a YAML `60` for a double parameter is accepted and coerced here
            d = ParameterDescriptor(description=spec.text(), dynamic_typing=True)
            if spec.choices:
                d.additional_constraints = "one of: " + ", ".join(map(str, spec.choices))
            if kind == "float" and (spec.low is not None or spec.high is not None):
                d.floating_point_range = [FloatingPointRange(
                    from_value=float(spec.low if spec.low is not None else -1.7976931348623157e308),
                    to_value=float(spec.high if spec.high is not None else 1.7976931348623157e308), step=0.0)]
            if kind == "int" and (spec.low is not None or spec.high is not None):
                d.integer_range = [IntegerRange(from_value=int(spec.low if spec.low is not None else -(2 ** 63)),
                                                to_value=int(spec.high if spec.high is not None else 2 ** 63 - 1),
                                                step=1)]
            ros_default = list(default) if isinstance(default, tuple) else default
            if kind in ("float[]", "str[]") and not ros_default:  # an empty list has no ROS type: give it
                from rclpy.parameter import Parameter
                ros_default = Parameter.Type.DOUBLE_ARRAY if kind == "float[]" else Parameter.Type.STRING_ARRAY
                d.dynamic_typing = False  # (rclpy refuses a type together with dynamic typing)
            try:
                p = node.declare_parameter(name, ros_default, d)
            except Exception as exc:  # rclpy's InvalidParameterValueException and type errors
                raise ParameterError(name, str(exc).splitlines()[0]) from None
            values[name] = default if p.value is None else p.value
    return _split(values, classes, f"node {node.get_name()}")


def yaml_section(node_name: str, *instances) -> dict:
    """`{node_name: {ros__parameters: {...}}}` of instances (for writing a parameter file)."""
    merged = {}
    for inst in instances:
        merged.update(inst.to_dict())
    return {node_name: {"ros__parameters": merged}}
