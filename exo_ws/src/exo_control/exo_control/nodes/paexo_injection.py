"""paexo_injection: PAEXO support forces from the human state (seed 003 §II-E, §IV-A/B).

The alias of ``exo_injection`` with ``exo_model: paexo`` (``nodes/exo_injection.py``) that keeps
the former topic and message: ``paexo/forces`` (exo_msgs/PaexoForces).

Subscribes ``human_state`` (exo_msgs/HumanState). For every frame publishes ``paexo/forces``
(exo_msgs/PaexoForces: raw forces F_RSRF, F_RSLF, F_RHF in N, betas and ZXY angles in rad, and
the wrenches on RightUpperArm, LeftUpperArm (pure forces), Pelvis (belt force and, with
``belt_couple``, the couple that keeps the weightless device in equilibrium) as LinkWrench, frame
"link", about the link origin, with the application point and covariance). The core is
``exo_control.paexo.model.PaexoModel`` (``forces.paexo_forces`` unchanged).

QoS: ``human_state`` is subscribed reliable with a deep queue (``queue_depth``, 1000 by default,
matching the reliable publisher of ``exo_estimation/nodes/human_state.py``): under load a frame
is queued rather than dropped, so the estimator in session WE gets a PAEXO message for every
human state. ``paexo/forces`` is published reliable with the same depth.

A frame whose state lacks a shoulder/torso joint, has NaN/Inf or a bad base quaternion is not
published; a diagnostic (``/diagnostics``, level ERROR) names the field. A beta outside a force
table gives level WARN (values clamped). A summary diagnostic is published every
``diagnostic_period_s``.

Parameters: urdf_path (required), table_right_csv / table_left_csv ("" = default model),
support_level (1.0), force_variance (4.0 N^2), device_mass (0.0 kg), belt_couple (true: the belt
carries the device's equilibrium couple; false: seed 003's pure forces), belt_torque_variance
(-1 = force_variance * 0.25 m^2, (N m)^2), queue_depth (1000), bracelet_right
([0, -0.18, 0] m, RightUpperArm frame), bracelet_left ([0, 0.18, 0] m), belt_point
([-0.09, 0, 0.06] m, Pelvis frame), default_arm_mass (3.635 kg), default_arm_com_distance
(0.27 m), diagnostic_period_s (1.0 s).
"""
from __future__ import annotations

import sys

import numpy as np
from exo_msgs.msg import HumanState, PaexoForces
from exo_runtime.node_runner import run_node

from exo_estimation import convert
from exo_estimation.errors import ModelError
from exo_estimation.model.resolve import resolve_urdf
from exo_control.errors import ExoControlError
from exo_control.nodes.exo_injection import ExoInjection
from exo_control.paexo import kinematics as K
from exo_control.paexo.forces import (DEFAULT_BELT_POINT, DEFAULT_BRACELET, PaexoConfig,
                                      bracelet_lever, paexo_forces)
from exo_control.paexo.support_model import DEFAULT_ARM_COM_DISTANCE, DEFAULT_ARM_MASS, DefaultSupportModel
from exo_control.paexo.support_table import load_force_table

NODE_NAME = "paexo_injection"


def build_config(urdf_path: str, table_right: str = "", table_left: str = "", support_level: float = 1.0,
                 force_variance: float = 4.0, device_mass: float = 0.0,
                 bracelet_right=DEFAULT_BRACELET["right"], bracelet_left=DEFAULT_BRACELET["left"],
                 belt_point=DEFAULT_BELT_POINT, arm_mass: float = DEFAULT_ARM_MASS,
                 arm_com_distance: float = DEFAULT_ARM_COM_DISTANCE, belt_couple: bool = True,
                 belt_torque_variance: float | None = None, models_dir: str | None = None):
    """(pin.Model, PaexoConfig) from the node's parameters (shared with the graph test)."""
    import pinocchio as pin

    from exo_control.errors import ControlModelError

    if not urdf_path:
        raise ControlModelError("parameter urdf_path is empty: a 48-DoF human URDF is required")
    try:
        model = pin.buildModelFromUrdf(str(resolve_urdf(urdf_path, models_dir or None)), pin.JointModelFreeFlyer())
    except (ValueError, RuntimeError, OSError, ModelError) as exc:
        raise ControlModelError(f"urdf_path {urdf_path!r}: {exc}") from None
    sources = {}
    for side, path, point in (("right", table_right, bracelet_right), ("left", table_left, bracelet_left)):
        sources[side] = (load_force_table(path, side) if path else
                         DefaultSupportModel(lever=bracelet_lever(point, side), arm_mass=arm_mass,
                                             arm_com_distance=arm_com_distance))
    cfg = PaexoConfig(support_level=support_level, bracelet_right=tuple(bracelet_right),
                      bracelet_left=tuple(bracelet_left), belt_point=tuple(belt_point),
                      device_mass=device_mass, force_variance=force_variance, belt_couple=bool(belt_couple),
                      belt_torque_variance=belt_torque_variance,
                      source_right=sources["right"], source_left=sources["left"])
    return model, cfg


def compute_frame(model, data, cfg: PaexoConfig, required, msg: HumanState):
    """Core call for one HumanState message (StateError names a bad field)."""
    p, o = convert.base_pose_from_msg(msg)
    q = K.configuration_from_state(model, list(msg.joint_names), list(msg.position), p, o, required)
    placements = K.paexo_link_placements(model, data, q)
    return paexo_forces(K.shoulder_angles(model, q, "right"), K.shoulder_angles(model, q, "left"),
                        placements, cfg)


def to_message(result, cfg: PaexoConfig, header) -> PaexoForces:
    """exo_msgs/PaexoForces of a core result."""
    out = PaexoForces()
    out.header = header
    out.f_rsrf, out.f_rslf, out.f_rhf = result.f_rsrf, result.f_rslf, result.f_rhf
    out.beta_right, out.beta_left = result.beta_right, result.beta_left
    out.u_prime_right = [float(v) for v in result.u_prime_right]
    out.u_prime_left = [float(v) for v in result.u_prime_left]
    out.clamped = result.clamped
    out.support_level = result.support_level
    links = list(result.links)
    out.wrenches = convert.link_wrenches_to_msg(
        ([lf.link for lf in links], np.array([lf.wrench for lf in links]).reshape(-1, 6)), "paexo",
        convert.stamp_from_msg(header.stamp), frame="link",
        covariances=np.array([lf.covariance(cfg.force_variance) for lf in links]).reshape(-1, 6, 6),
        application_points=np.array([lf.point for lf in links]).reshape(-1, 3))
    out.wrenches.header = header
    return out


class PaexoInjection(ExoInjection):
    """The ``exo_injection`` node with ``exo_model`` fixed to ``paexo``, publishing
    exo_msgs/PaexoForces on ``paexo/forces`` (raw forces, betas, ZXY angles and the three link
    wrenches: ``to_message``), as before the exoskeleton model interface. Its parameters are
    PAEXO's (``PaexoParams``, the same names and defaults) plus ``urdf_path``, ``models_dir``,
    ``queue_depth``, ``diagnostic_period_s``."""

    NAME = NODE_NAME
    FIXED_MODEL = "paexo"
    CLAMPED = ("beta outside the force table: forces clamped", "beta")

    def _setup_output(self, P, qos) -> None:
        self._pub = self.create_publisher(PaexoForces, "paexo/forces", qos)

    def _publish(self, out, msg: HumanState) -> None:
        self._pub.publish(to_message(out.detail, self.core.model.config, msg.header))


def main(args: list[str] | None = None) -> int:
    return run_node(PaexoInjection, NODE_NAME, args, startup_errors=(ExoControlError,))


if __name__ == "__main__":
    sys.exit(main())
