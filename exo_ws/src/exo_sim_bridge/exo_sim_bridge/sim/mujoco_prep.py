"""Preparation of an IIT human URDF for MuJoCo's ``MjSpec``.

MuJoCo refuses moving bodies with zero mass (the massless intermediate links ``*_f1``, ``*_f2``
of the IIT models that chain the 1-DoF joints of a 3-DoF anatomical joint: "mass and inertia of
moving bodies must be larger than mjMINVAL"), and attaches the URDF root to the world. This
module uses ``exo_estimation.model.mujoco_compat.to_mujoco_spec`` when present (it does the
first two points and adds the IMU sites) and otherwise its own private preparation:

- gives every link with mass below ``NEGLIGIBLE_MASS`` that mass (1e-9 kg) and a diagonal inertia
  ``NEGLIGIBLE_INERTIA`` (1e-12 kg m^2): the torque error this introduces is < 1e-7 N m;
- keeps fixed links as bodies (``fusestatic="false"``), discards visuals, keeps the URDF inertia
  as given (``balanceinertia="false"``, ``inertiafromgeom="false"``);
- adds a free joint at the base link (``Pelvis``), removes joint damping / armature / friction
  (the URDF ``<dynamics damping=0.1>`` would otherwise enter ``qfrc_passive`` and be subtracted
  by ``mj_inverse``) and disables contacts and constraints (joint limits): the motion is
  prescribed, every external force is applied explicitly.
"""
from __future__ import annotations

import xml.etree.ElementTree as ET

import mujoco
import numpy as np

from exo_sim_bridge.errors import SimModelError

NEGLIGIBLE_MASS = 1e-9  # kg
NEGLIGIBLE_INERTIA = 1e-12  # kg m^2
GRAVITY = (0.0, 0.0, -9.81)  # m/s^2, docs/conventions.md


def prepare_urdf_text(urdf_text: str) -> str:
    """URDF text with negligible masses for massless links and a ``<mujoco><compiler>`` block."""
    try:
        root = ET.fromstring(urdf_text)
    except ET.ParseError as exc:
        raise SimModelError(f"urdf: invalid XML: {exc}") from exc
    for link in root.iter("link"):
        inertial = link.find("inertial")
        if inertial is None:
            inertial = ET.SubElement(link, "inertial")
            ET.SubElement(inertial, "origin", xyz="0 0 0", rpy="0 0 0")
        mass = inertial.find("mass")
        if mass is None:
            mass = ET.SubElement(inertial, "mass", value="0")
        if float(mass.get("value", "0")) < NEGLIGIBLE_MASS:
            mass.set("value", repr(NEGLIGIBLE_MASS))
            inertia = inertial.find("inertia")
            if inertia is None:
                inertia = ET.SubElement(inertial, "inertia")
            for k in ("ixx", "iyy", "izz"):
                inertia.set(k, repr(NEGLIGIBLE_INERTIA))
            for k in ("ixy", "ixz", "iyz"):
                inertia.set(k, "0")
    for old in root.findall("mujoco"):
        root.remove(old)
    mj = ET.Element("mujoco")
    ET.SubElement(mj, "compiler", discardvisual="true", fusestatic="false",
                  balanceinertia="false", inertiafromgeom="false")
    root.insert(0, mj)
    return ET.tostring(root, encoding="unicode")


def spec_from_urdf(urdf_text: str, base_link: str = "Pelvis") -> mujoco.MjSpec:
    """An ``MjSpec`` of the subject: free joint at ``base_link``, no passive forces/constraints."""
    try:
        from exo_estimation.model.mujoco_compat import to_mujoco_spec  # type: ignore
    except ImportError:
        to_mujoco_spec = None
    try:
        if to_mujoco_spec is not None:
            spec = to_mujoco_spec(urdf_text, imu_sensors=False)
        else:
            spec = mujoco.MjSpec.from_string(prepare_urdf_text(urdf_text))
    except SimModelError:
        raise
    except Exception as exc:  # noqa: BLE001 - MuJoCo raises plain ValueError
        raise SimModelError(f"urdf: MuJoCo cannot parse the model: {exc}") from exc
    base = spec.body(base_link)
    if base is None:
        raise SimModelError(f"urdf: base link '{base_link}' not found")
    has_free = any(j.type == mujoco.mjtJoint.mjJNT_FREE for j in base.joints)
    if not has_free:
        base.add_freejoint()
    for j in spec.joints:
        j.damping = np.zeros(3)  # MuJoCo 4: polynomial coefficients
        j.stiffness = np.zeros(3)
        j.armature = 0.0
        j.frictionloss = 0.0
    spec.option.gravity = GRAVITY
    spec.option.disableflags |= (mujoco.mjtDisableBit.mjDSBL_CONSTRAINT
                                 | mujoco.mjtDisableBit.mjDSBL_CONTACT
                                 | mujoco.mjtDisableBit.mjDSBL_DAMPER
                                 | mujoco.mjtDisableBit.mjDSBL_SPRING
                                 | mujoco.mjtDisableBit.mjDSBL_FRICTIONLOSS
                                 | mujoco.mjtDisableBit.mjDSBL_LIMIT)
    return spec
