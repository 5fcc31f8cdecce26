"""Estimator parameters: every covariance of the MAP (seed 003 §II-C, Fig. 1), one schema.

Defaults are those of the peer implementation (IIT human-dynamics-estimation) for the same model
family. Variances are per scalar component: accelerometer (m/s^2)^2, joint acceleration
(rad/s^2)^2, wrenches [N^2 x3, (N m)^2 x3].

Each field carries its unit, range and description (`exo_runtime.parameters.param`): the
torque_estimator node declares exactly these parameters (with ROS parameter descriptors), and
`exo reestimate --params` / `exo estimate --params` read the same names from the node's section
of a ROS 2 parameter file (`from_yaml`). The known payloads are the node's flat `payload_links`,
`payload_masses`, `payload_points` (`TorqueEstimatorParams`); in this core class they are the
`payloads` tuple. A file in the older form (keys under `estimator:`, `payloads:` as a list of
{link, mass, point}) is still read.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np
from exo_runtime.parameters import ParameterError, ParamsBase, param, read_ros_yaml, specs

from exo_estimation.errors import MeasurementError

FOOT_FT_COV = (0.059, 0.059, 0.036, 2.25e-3, 2.25e-3, 5.6e-4)
_TINY = 1e-300  # variances must be > 0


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
class EstimatorParams(ParamsBase):
    prior_mean: float = param(1e-4, "prior mean of every dynamic variable (seed 003 eq. 8, mu_d)")
    prior_cov: float = param(1e4, "prior variance of every dynamic variable (Sigma_d)", low=_TINY)
    model_cov: float = param(1e-4, "variance of the Newton-Euler model equations (Sigma_D)", low=_TINY)
    accelerometer_cov: float = param(1.1e-3, "accelerometer variance per axis", unit="(m/s^2)^2", low=_TINY)
    joint_acc_cov: float = param(6.66e-6, "joint acceleration variance", unit="(rad/s^2)^2", low=_TINY)
    unmeasured_wrench_cov: float = param(1e-6, "variance of the zero external wrench of an unmeasured link",
                                         unit="N^2, (N m)^2", low=_TINY)
    foot_ft_cov: tuple[float, ...] = param(FOOT_FT_COV, "shoe wrench variances fx, fy, fz, tx, ty, tz",
                                           unit="N^2, (N m)^2", low=_TINY)
    # PAEXO pure forces (N^2 per force axis); the moment about the attachment point is exactly 0
    # (pure-force assumption, seed 003 §IV-B), given a small torque variance.
    exo_force_cov: float = param(1e-2, "exoskeleton force variance per axis", unit="N^2", low=_TINY)
    exo_torque_cov: float = param(1e-6, "exoskeleton torque variance per axis", unit="(N m)^2", low=_TINY)
    payload_cov: float = param(1e-4, "variance of the known payload wrench", unit="N^2, (N m)^2", low=_TINY)
    # Task 1 (seed 003 eq. 9-10): centroidal constraint variance and the prior of the unknown
    # wrenches; the unknown wrench estimate enters Task 2 with `task1_wrench_cov`.
    centroidal_cov: float = param(1e-8, "variance of the centroidal-momentum constraint (Task 1, eq. 10)", low=_TINY)
    unknown_wrench_prior_cov: float = param(1e4, "prior variance of the unknown external wrenches (Task 1)",
                                            low=_TINY)
    task1_wrench_cov: float = param(1e-4, "variance with which Task 1's wrench estimates enter Task 2", low=_TINY)
    # candidate links of unmeasured wrenches (hands); one that is measured or holds a payload is
    # known. More than one unknown 6-D wrench raises NotIdentifiable.
    unknown_wrench_links: tuple[str, ...] = param(("LeftHand", "RightHand"),
                                                  "links whose external wrench Task 1 estimates (no sensor)",
                                                  kind="str[]")
    gravity: tuple[float, ...] = param((0.0, 0.0, -9.81), "gravity in the world frame", unit="m/s^2")
    # the core form of the known payloads (the node's flat payload_* parameters build it)
    payloads: tuple[Payload, ...] = (Payload("RightHand", 0.66, (0.0, 0.0, 0.0)),)

    def __post_init__(self) -> None:
        try:
            super().__post_init__()
        except ParameterError as exc:
            raise MeasurementError(exc.name, str(exc)) from None
        if len(self.foot_ft_cov) != 6:
            raise MeasurementError("foot_ft_cov", f"needs 6 finite positive variances, got {self.foot_ft_cov!r}")
        if len(self.gravity) != 3:
            raise MeasurementError("gravity", f"needs 3 finite values, got {self.gravity!r}")
        pay = tuple(_payload(k, p) for k, p in enumerate(self.payloads))
        object.__setattr__(self, "payloads", pay)
        for k, p in enumerate(pay):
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
        """Parameters from a dict: the node's parameter names (payloads as payload_links /
        payload_masses / payload_points) or the older `payloads:` list. Unknown keys raise
        MeasurementError naming the key."""
        data = dict(data)
        names = {n for n, _, _ in specs(cls)}
        flat = {k: data.pop(k) for k in ("payload_links", "payload_masses", "payload_points") if k in data}
        kw: dict[str, Any] = {}
        for key, value in data.items():
            if key == "payloads":
                kw[key] = tuple(_payload(k, p) for k, p in enumerate(value or ()))
            elif key not in names:
                raise MeasurementError(key, f"unknown estimator parameter (known: {sorted(names | {'payloads'})})")
            else:
                kw[key] = value
        if flat:
            kw["payloads"] = payloads_from_flat(flat.get("payload_links", ()), flat.get("payload_masses", ()),
                                                flat.get("payload_points", ()))
        return cls(**kw)

    @classmethod
    def from_yaml(cls, path: str, node_name: str = "torque_estimator") -> "EstimatorParams":
        """Parameters of a YAML file (a path or a `package://` URI): the node's section of a ROS 2
        parameter file (node-only parameters such as topics are ignored here), or the older form
        with the keys under `estimator:` (or at the top level)."""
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
        if any(isinstance(v, Mapping) and "ros__parameters" in v for v in data.values()):
            try:
                section = read_ros_yaml(path, node_name)
            except ParameterError as exc:
                raise MeasurementError("params", str(exc)) from None
            names = {n for n, _, _ in specs(cls)} | {"payload_links", "payload_masses", "payload_points"}
            return cls.from_mapping({k: v for k, v in section.items() if k in names})
        if "estimator" in data:
            data = data["estimator"]
        return cls.from_mapping(data)

    def to_mapping(self) -> dict[str, Any]:
        """The node's parameter names and values (a torque_estimator `ros__parameters` body)."""
        out = self.to_dict()
        out["payload_links"] = [p.link for p in self.payloads]
        out["payload_masses"] = [float(p.mass) for p in self.payloads]
        out["payload_points"] = [float(x) for p in self.payloads for x in p.point]
        return out


def payloads_from_flat(links, masses, points) -> tuple[Payload, ...]:
    """Payloads of the node's flat parameters: K links, K masses (kg; 0 = none), 3 K point
    coordinates (m, link frame). MeasurementError naming the parameter on a length mismatch."""
    links, masses, points = tuple(links), tuple(float(m) for m in masses), tuple(float(x) for x in points)
    if len(masses) != len(links):
        raise MeasurementError("payload_masses", f"{len(masses)} masses for {len(links)} payload_links")
    if len(points) != 3 * len(links):
        raise MeasurementError("payload_points", f"{len(points)} values for {len(links)} payload_links (3 each)")
    return tuple(Payload(str(l), m, points[3 * k:3 * k + 3]) for k, (l, m) in enumerate(zip(links, masses))
                 if m > 0)


def _payload(k: int, p: Any) -> Payload:
    if isinstance(p, Payload):
        return Payload(p.link, float(p.mass), tuple(float(x) for x in p.point))
    try:
        return Payload(link=str(p["link"]), mass=float(p["mass"]),
                       point=tuple(float(x) for x in p.get("point", (0.0, 0.0, 0.0))))
    except (KeyError, TypeError, ValueError, AttributeError) as exc:
        raise MeasurementError(f"payloads[{k}]", f"needs link, mass, point: {exc}") from None
