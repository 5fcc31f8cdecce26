"""Estimator parameters: every covariance of the MAP (seed 003 §II-C, Fig. 1).

Defaults are those of the peer implementation (IIT human-dynamics-estimation) for the same model
family. Variances are per scalar component: accelerometer (m/s^2)^2, joint acceleration
(rad/s^2)^2, wrenches [N^2 x3, (N m)^2 x3]. Load overrides from YAML with `EstimatorParams.from_yaml`
(the file may hold the keys at top level or under `estimator:`; ROS-style
`torque_estimator: ros__parameters:` is accepted too).
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np

from exo_estimation.errors import MeasurementError

FOOT_FT_COV = (0.059, 0.059, 0.036, 2.25e-3, 2.25e-3, 5.6e-4)


@dataclass(frozen=True)
class Payload:
    """A known point-mass payload rigidly held by `link` (the 0.66 kg tool, seed 003 §III).

    `point` is its centre of mass in the link frame (m). Its wrench on the link is
    `-m (a_point - g)` at the point (see `payload.payload_wrench`).
    """

    link: str
    mass: float
    point: tuple[float, float, float]


@dataclass(frozen=True)
class EstimatorParams:
    prior_mean: float = 1e-4
    prior_cov: float = 1e4
    model_cov: float = 1e-4
    accelerometer_cov: float = 1.1e-3
    joint_acc_cov: float = 6.66e-6
    unmeasured_wrench_cov: float = 1e-6
    foot_ft_cov: tuple[float, ...] = FOOT_FT_COV
    # PAEXO pure forces (N^2 per force axis); the moment about the attachment point is exactly 0
    # (pure-force assumption, seed 003 §IV-B), given a small torque variance.
    exo_force_cov: float = 1e-2
    exo_torque_cov: float = 1e-6
    # known payload wrench (computed from the kinematics), per component
    payload_cov: float = 1e-4
    # Task 1 (seed 003 eq. 9-10): centroidal constraint variance and the prior of the unknown
    # wrenches; the unknown wrench estimate enters Task 2 with `task1_wrench_cov`.
    centroidal_cov: float = 1e-8
    unknown_wrench_prior_cov: float = 1e4
    task1_wrench_cov: float = 1e-4
    # candidate links of unmeasured wrenches (hands); one that is measured or holds a payload is
    # known. More than one unknown 6-D wrench raises NotIdentifiable.
    unknown_wrench_links: tuple[str, ...] = ("LeftHand", "RightHand")
    payloads: tuple[Payload, ...] = (Payload("RightHand", 0.66, (0.0, 0.0, 0.0)),)
    gravity: tuple[float, float, float] = (0.0, 0.0, -9.81)

    def __post_init__(self) -> None:
        for f in ("prior_cov", "model_cov", "accelerometer_cov", "joint_acc_cov",
                  "unmeasured_wrench_cov", "exo_force_cov", "exo_torque_cov", "payload_cov",
                  "centroidal_cov", "unknown_wrench_prior_cov", "task1_wrench_cov"):
            v = getattr(self, f)
            if not (isinstance(v, (int, float)) and np.isfinite(v) and v > 0):
                raise MeasurementError(f, f"covariance must be a finite positive number, got {v!r}")
        if not np.isfinite(self.prior_mean):
            raise MeasurementError("prior_mean", f"must be finite, got {self.prior_mean!r}")
        ft = np.asarray(self.foot_ft_cov, dtype=float)
        if ft.shape != (6,) or not np.all(np.isfinite(ft)) or np.any(ft <= 0):
            raise MeasurementError("foot_ft_cov", f"needs 6 finite positive variances, got {self.foot_ft_cov!r}")
        g = np.asarray(self.gravity, dtype=float)
        if g.shape != (3,) or not np.all(np.isfinite(g)):
            raise MeasurementError("gravity", f"needs 3 finite values, got {self.gravity!r}")
        for k, p in enumerate(self.payloads):
            if not (np.isfinite(p.mass) and p.mass >= 0) or np.asarray(p.point).shape != (3,):
                raise MeasurementError(f"payloads[{k}]", f"bad payload {p!r}")

    # ------------------------------------------------------------------ derived arrays
    def exo_cov6(self) -> np.ndarray:
        return np.array([self.exo_force_cov] * 3 + [self.exo_torque_cov] * 3)

    def replace(self, **changes: Any) -> "EstimatorParams":
        return dataclasses.replace(self, **changes)

    # ------------------------------------------------------------------ (de)serialisation
    @classmethod
    def from_mapping(cls, data: Mapping[str, Any]) -> "EstimatorParams":
        """Parameters from a dict (unknown keys raise MeasurementError naming the key)."""
        names = {f.name for f in dataclasses.fields(cls)}
        kw: dict[str, Any] = {}
        for key, value in data.items():
            if key not in names:
                raise MeasurementError(key, f"unknown estimator parameter (known: {sorted(names)})")
            if key == "payloads":
                kw[key] = tuple(_payload(k, p) for k, p in enumerate(value or ()))
            elif key in ("foot_ft_cov", "gravity"):
                kw[key] = tuple(float(x) for x in value)
            elif key == "unknown_wrench_links":
                kw[key] = tuple(str(x) for x in value)
            else:
                try:
                    kw[key] = float(value)
                except (TypeError, ValueError):
                    raise MeasurementError(key, f"expected a number, got {value!r}") from None
        return cls(**kw)

    @classmethod
    def from_yaml(cls, path: str) -> "EstimatorParams":
        """Parameters of a YAML file (a path or a `package://` URI)."""
        import yaml

        from exo_estimation.errors import ModelError
        from exo_estimation.model.resolve import package_file

        try:
            path = str(package_file(str(path), "params_file"))
        except ModelError as exc:
            raise MeasurementError("params", str(exc)) from None
        try:
            with open(path, encoding="utf-8") as fh:
                data = yaml.safe_load(fh) or {}
        except (OSError, yaml.YAMLError) as exc:
            raise MeasurementError("params", f"cannot read parameter file '{path}': {exc}") from exc
        if not isinstance(data, Mapping):
            raise MeasurementError("params", f"'{path}' must hold a mapping")
        if "torque_estimator" in data:
            data = data["torque_estimator"].get("ros__parameters", data["torque_estimator"])
            data = data.get("estimator", data)
        elif "estimator" in data:
            data = data["estimator"]
        return cls.from_mapping(data)

    def to_mapping(self) -> dict[str, Any]:
        out = dataclasses.asdict(self)
        out["payloads"] = [{"link": p.link, "mass": p.mass, "point": list(p.point)} for p in self.payloads]
        out["foot_ft_cov"] = list(self.foot_ft_cov)
        out["gravity"] = list(self.gravity)
        out["unknown_wrench_links"] = list(self.unknown_wrench_links)
        return out


def _payload(k: int, p: Any) -> Payload:
    if isinstance(p, Payload):
        return p
    try:
        return Payload(link=str(p["link"]), mass=float(p["mass"]),
                       point=tuple(float(x) for x in p.get("point", (0.0, 0.0, 0.0))))
    except (KeyError, TypeError, ValueError) as exc:
        raise MeasurementError(f"payloads[{k}]", f"needs link, mass, point: {exc}") from None
