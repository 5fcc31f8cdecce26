"""Checks for the device parameter dataclasses, and building one from a flat mapping (a node's
parameters, a YAML file): every error is an ``ExoParameterError`` naming the parameter."""
from __future__ import annotations

import dataclasses
import math
from typing import Mapping

import numpy as np

from ..errors import ExoParameterError


def finite(name: str, value, lo: float | None = None, hi: float | None = None, lo_open: bool = False) -> float:
    """``value`` as a float, finite and within ``[lo, hi]`` (``(lo, hi]`` with ``lo_open``)."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ExoParameterError(name, f"must be a number, got {value!r}") from None
    if not math.isfinite(v):
        raise ExoParameterError(name, f"must be finite, got {v}")
    if lo is not None and (v < lo or (lo_open and v == lo)):
        raise ExoParameterError(name, f"must be {'>' if lo_open else '>='} {lo}, got {v}")
    if hi is not None and v > hi:
        raise ExoParameterError(name, f"must be <= {hi}, got {v}")
    return v


def vec3(name: str, value) -> tuple:
    """``value`` as a tuple of 3 finite floats (m)."""
    a = np.asarray(value, dtype=float) if _numeric(value) else None
    if a is None or a.shape != (3,) or not np.all(np.isfinite(a)):
        raise ExoParameterError(name, f"must be 3 finite numbers, got {value!r}")
    return tuple(float(x) for x in a)


def points3(name: str, value) -> tuple:
    """A tuple of 3-D points (m) from nested ``((x, y, z), ...)`` or flat ``(x, y, z, x, ...)``
    (ROS 2 parameters have no nested arrays)."""
    vals = tuple(value)
    if vals and not isinstance(vals[0], (tuple, list, np.ndarray)):
        if len(vals) % 3:
            raise ExoParameterError(name, f"a flat list of points needs 3k numbers, got {len(vals)}")
        vals = tuple(vals[i:i + 3] for i in range(0, len(vals), 3))
    return tuple(vec3(name, p) for p in vals)


def flat(value):
    """A parameter value as a ROS 2 parameter: nested tuples of numbers flattened into a list,
    tuples into lists, scalars unchanged."""
    if isinstance(value, (tuple, list)):
        if value and isinstance(value[0], (tuple, list)):
            return [float(x) for p in value for x in p]
        return list(value)
    return value


def sides(name: str, value) -> tuple:
    """A non-empty subset of ("right", "left"), order kept, no repeats."""
    vals = (value,) if isinstance(value, str) else tuple(value)
    if not vals or any(v not in ("right", "left") for v in vals) or len(set(vals)) != len(vals):
        raise ExoParameterError(name, f"must be 'right', 'left' or both, got {value!r}")
    return vals


def choice(name: str, value, options) -> str:
    if value not in options:
        raise ExoParameterError(name, f"must be one of {', '.join(map(repr, options))}, got {value!r}")
    return value


def _numeric(value) -> bool:
    try:
        np.asarray(value, dtype=float)
        return True
    except (TypeError, ValueError):
        return False


def params_from_mapping(cls, mapping: Mapping, prefix: str = ""):
    """An instance of the parameter dataclass ``cls`` from ``{field: value}``.

    Unknown keys raise ``ExoParameterError`` (named ``prefix + key``); lists become tuples (ROS
    parameters and YAML give lists); absent fields keep their defaults; the dataclass's own
    checks name the bad field.
    """
    names = {f.name for f in dataclasses.fields(cls)}
    kwargs = {}
    for key, value in mapping.items():
        if key not in names:
            raise ExoParameterError(prefix + str(key), f"not a parameter of {cls.__name__} "
                                                        f"(known: {', '.join(sorted(names))})")
        kwargs[key] = _tuples(value)
    try:
        return cls(**kwargs)
    except ExoParameterError as exc:
        if prefix and not exc.parameter.startswith(prefix):
            raise ExoParameterError(prefix + exc.parameter, str(exc).split(": ", 1)[-1]) from None
        raise


def _tuples(value):
    if isinstance(value, list):
        return tuple(_tuples(v) for v in value)
    return value
