"""PAEXO as an ``ExoModel`` (registry name ``paexo``): the existing support model unchanged.

Wraps ``forces.paexo_forces`` (seed 003 §II-E, §IV-A/B: ZXY shoulder angles eq. 13-16, support
table or default model, pure bracelet forces, hip belt with the balancing couple by default):
the wrenches, covariances and numbers are exactly those of ``paexo_injection``
(docs/models/paexo.md). The device weight ``device_mass`` acts at the belt point, as there.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..exo_model.base import ExoModel
from ..exo_model.loads import DeviceWeight, ExoLoads, SupportWrench
from ..exo_model.params import finite, vec3
from .forces import DEFAULT_BELT_POINT, DEFAULT_BRACELET, LINKS, PaexoConfig, bracelet_lever, paexo_forces
from .support_model import DEFAULT_ARM_COM_DISTANCE, DEFAULT_ARM_MASS, DefaultSupportModel
from .support_table import load_force_table


@dataclass(frozen=True)
class PaexoParams:
    """PAEXO settings (the ``paexo_injection`` parameters; lengths m, mass kg, variances N^2, (N m)^2).

    ``table_right_csv`` / ``table_left_csv``: per-subject force tables ("" = default model);
    ``belt_torque_variance`` < 0 = the default ``force_variance * 0.5^2``.
    """

    support_level: float = 1.0
    device_mass: float = 0.0
    force_variance: float = 4.0
    belt_couple: bool = True
    belt_torque_variance: float = -1.0
    bracelet_right: tuple = DEFAULT_BRACELET["right"]
    bracelet_left: tuple = DEFAULT_BRACELET["left"]
    belt_point: tuple = DEFAULT_BELT_POINT
    table_right_csv: str = ""
    table_left_csv: str = ""
    default_arm_mass: float = DEFAULT_ARM_MASS
    default_arm_com_distance: float = DEFAULT_ARM_COM_DISTANCE

    def __post_init__(self) -> None:
        finite("support_level", self.support_level, 0.0)
        finite("device_mass", self.device_mass, 0.0)
        finite("force_variance", self.force_variance, 0.0)
        finite("belt_torque_variance", self.belt_torque_variance)
        finite("default_arm_mass", self.default_arm_mass, 0.0, lo_open=True)
        finite("default_arm_com_distance", self.default_arm_com_distance, 0.0, lo_open=True)
        for name in ("bracelet_right", "bracelet_left", "belt_point"):
            object.__setattr__(self, name, vec3(name, getattr(self, name)))
        object.__setattr__(self, "belt_couple", bool(self.belt_couple))

    def config(self) -> PaexoConfig:
        """The ``forces.PaexoConfig`` of these settings (tables loaded, default models built)."""
        sources = {}
        for side, path, point in (("right", self.table_right_csv, self.bracelet_right),
                                  ("left", self.table_left_csv, self.bracelet_left)):
            sources[side] = (load_force_table(path, side) if path else
                             DefaultSupportModel(lever=bracelet_lever(point, side), arm_mass=self.default_arm_mass,
                                                 arm_com_distance=self.default_arm_com_distance))
        return PaexoConfig(support_level=self.support_level, bracelet_right=self.bracelet_right,
                           bracelet_left=self.bracelet_left, belt_point=self.belt_point,
                           device_mass=self.device_mass, force_variance=self.force_variance,
                           belt_couple=self.belt_couple,
                           belt_torque_variance=None if self.belt_torque_variance < 0 else self.belt_torque_variance,
                           source_right=sources["right"], source_left=sources["left"])


class PaexoModel(ExoModel):
    """PAEXO support on RightUpperArm, LeftUpperArm and Pelvis (see module docstring)."""

    name = "paexo"
    Params = PaexoParams

    def __init__(self, human, params: PaexoParams | None = None, config: PaexoConfig | None = None):
        self._given_config = config
        super().__init__(human, params)

    def _setup(self) -> None:
        """``config``: the given ``PaexoConfig`` (e.g. a node's), else the one of ``params``."""
        self.config = self._given_config if self._given_config is not None else self.params.config()

    @property
    def links(self) -> tuple:
        return (LINKS["right"], LINKS["left"], LINKS["hip"])

    def _loads(self, kin) -> ExoLoads:
        placements = {link: kin.placement(link) for link in self.links}
        out = paexo_forces(kin.shoulder_angles("right"), kin.shoulder_angles("left"), placements, self.config)
        wrenches = tuple(
            SupportWrench(lf.link, np.asarray(lf.point, float), lf.force, lf.moment, lf.force_world, lf.moment_world,
                          kin.point_world(lf.link, lf.point), lf.covariance(self.config.force_variance))
            for lf in out.links)
        belt = kin.point_world(LINKS["hip"], self.config.belt_point)
        channels = {"f_rsrf": out.f_rsrf, "f_rslf": out.f_rslf, "f_rhf": out.f_rhf,
                    "beta_right": out.beta_right, "beta_left": out.beta_left, "support_level": out.support_level}
        for side in ("right", "left"):
            for axis, v in zip("xyz", getattr(out, f"u_prime_{side}")):
                channels[f"u_prime_{side}_{axis}"] = float(v)
        return ExoLoads(self.name, wrenches, DeviceWeight(self.config.device_mass, belt), channels, out.clamped, out)
