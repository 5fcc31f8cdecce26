"""Exoskeleton models by name (the ``exo_model`` parameter): ``paexo``, ``pam``, ``sees``, ``cam``.

    model = create_exo_model("pam", human_model)                       # the seed's defaults
    model = create_exo_model("pam", human_model, {"pressure_kpa": 586}) # overrides by field name
    params = params_for("sees", {"sides": ["right"]})                  # the dataclass alone

Device modules are imported on first use (the registry imports nothing heavy at start-up).
"""
from __future__ import annotations

import dataclasses
import importlib
from typing import Mapping

from ..errors import ExoParameterError, UnknownExoModel
from .params import flat, params_from_mapping

_BUILTIN = {
    "paexo": "exo_control.paexo.model:PaexoModel",
    "pam": "exo_control.pam.model:PamModel",
    "sees": "exo_control.sees.model:SeesModel",
    "cam": "exo_control.cam.model:CamModel",
}
_ALIASES = {"PAEXO": "paexo", "PAM": "pam", "SEES": "sees", "CAM": "cam"}
_loaded: dict[str, type] = {}


def exo_model_names() -> tuple:
    """The registered model names."""
    return tuple(_BUILTIN)


def exo_model_class(name: str) -> type:
    """The ``ExoModel`` subclass registered as ``name`` (UnknownExoModel otherwise)."""
    key = _ALIASES.get(name, name)
    if key not in _BUILTIN:
        raise UnknownExoModel(name, _BUILTIN)
    if key not in _loaded:
        module, cls = _BUILTIN[key].split(":")
        _loaded[key] = getattr(importlib.import_module(module), cls)
    return _loaded[key]


def default_params(name: str):
    """The parameters dataclass of ``name`` with its defaults (the seed's device)."""
    return exo_model_class(name).Params()


def params_for(name: str, overrides: Mapping | None = None, prefix: str = ""):
    """Parameters of ``name``: defaults with ``overrides`` (field -> value; lists become tuples)."""
    return params_from_mapping(exo_model_class(name).Params, dict(overrides or {}), prefix)


def parameter_defaults(name: str) -> dict:
    """``{field: default}`` of a model's parameters as ROS 2 parameter values (what a node
    declares): tuples as lists, lists of points flattened (``params_for`` takes them back)."""
    p = default_params(name)
    return {f.name: flat(getattr(p, f.name)) for f in dataclasses.fields(exo_model_class(name).Params)}


def create_exo_model(name: str, human, params=None):
    """An ``ExoModel`` on ``human`` (HumanModel or pin.Model); ``params``: None (defaults), the
    model's dataclass, or a mapping of overrides."""
    cls = exo_model_class(name)
    if params is None or isinstance(params, cls.Params):
        return cls(human, params)
    if isinstance(params, Mapping):
        return cls(human, params_from_mapping(cls.Params, params))
    raise ExoParameterError("params", f"expected None, a mapping or {cls.Params.__name__}, got {type(params).__name__}")
