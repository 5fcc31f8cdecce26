"""Prepare an IIT-style human URDF (reference or generated) for MuJoCo (`mujoco.MjSpec`).

MuJoCo's URDF import (a) refuses moving bodies whose mass or inertia is below mjMINVAL (the
massless `_f1/_f2` intermediate links, the massless `*HandCOM` / `*FootSole` frames), (b) welds
the root link (`Pelvis`) to the world and, with `fusestatic`, merges it into the world body,
(c) ignores the iDynTree `<sensor>` tags. `to_mujoco_spec` fixes the three:
- bodies with mass < `min_mass` get `min_mass` (kg) and a diagonal inertia `min_inertia`
  (kg m^2); the defaults (1e-9 kg, 1e-12 kg m^2) change the total mass by < 1e-7 relative for
  26 such bodies and a 20 kg subject, and do not affect the joint-space mass matrix noticeably
  (every joint also carries its distal subtree);
- `fusestatic` is turned off (every URDF link stays a body, fixed frames included) and the
  pelvis gets a free joint (qpos[0:7] = position, quaternion w x y z, MuJoCo order);
- each IMU `<sensor type="accelerometer">` becomes a site `<link>_imu` at the tag's pose, and
  (if `imu_sensors`) an MuJoCo `accelerometer` `<link>_imu_acc` and `gyro` `<link>_imu_gyro`
  on it (both in the site frame: proper acceleration R^T (p_ddot - g), angular velocity);
- unless `self_collisions`, the body's geoms get `conaffinity = 0` (contype stays 1): the
  simple shapes of neighbouring links overlap at the joints (pelvis/thigh, T8/shoulders) and
  would collide with each other, while contacts with a default floor (contype = conaffinity
  = 1) still happen.
The 48 hinge joints keep their URDF names, axes and limits.
"""
from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np

from exo_estimation.errors import ModelError

BASE_BODY = "Pelvis"
FREE_JOINT = "Pelvis_free"


def _imu_tags(root: ET.Element) -> list[tuple[str, str, np.ndarray, np.ndarray]]:
    """(site name, link, xyz, rpy) of each accelerometer tag (its gyroscope twin shares the pose)."""
    out = []
    for s in root.iter("sensor"):
        if s.get("type") != "accelerometer":
            continue
        parent, origin = s.find("parent"), s.find("origin")
        if parent is None or parent.get("link") is None:
            raise ModelError(f"sensor '{s.get('name')}': no <parent link=...>")
        xyz = np.array([float(v) for v in (origin.get("xyz", "0 0 0") if origin is not None else "0 0 0").split()])
        rpy = np.array([float(v) for v in (origin.get("rpy", "0 0 0") if origin is not None else "0 0 0").split()])
        if xyz.shape != (3,) or rpy.shape != (3,):
            raise ModelError(f"sensor '{s.get('name')}': origin needs 3 xyz and 3 rpy values")
        name = s.get("name", "")
        base = name[: -len("_accelerometer")] if name.endswith("_accelerometer") else parent.get("link")
        out.append((base + "_imu", parent.get("link"), xyz, rpy))
    return out


def _rpy_to_quat_wxyz(rpy: np.ndarray) -> np.ndarray:
    """URDF rpy (fixed-axis x, then y, then z: R = Rz(yaw) Ry(pitch) Rx(roll)) to w x y z."""
    r, p, y = rpy / 2.0
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    return np.array([cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
                     cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy])


def to_mujoco_spec(urdf_text: str, free_base: bool = True, min_mass: float = 1e-9,
                   min_inertia: float = 1e-12, imu_sensors: bool = True,
                   self_collisions: bool = False):
    """A `mujoco.MjSpec` of the URDF prepared as in the module docstring (compile it with
    `spec.compile()`). Raises ModelError if the text is not a URDF MuJoCo can read or has no
    `Pelvis` link, or if `min_mass` / `min_inertia` is not positive."""
    import mujoco

    for pname, v in (("min_mass", min_mass), ("min_inertia", min_inertia)):
        if not np.isfinite(v) or v <= 0.0:
            raise ModelError(f"{pname} must be positive, got {v!r}")
    try:
        root = ET.fromstring(urdf_text)
    except ET.ParseError as exc:
        raise ModelError(f"urdf_text: invalid XML: {exc}") from exc
    imus = _imu_tags(root)
    try:
        spec = mujoco.MjSpec.from_string(urdf_text)
    except Exception as exc:  # mujoco raises ValueError on a bad model
        raise ModelError(f"urdf_text: MuJoCo cannot parse the URDF: {exc}") from exc
    spec.compiler.fusestatic = False
    bodies = {b.name: b for b in spec.bodies}
    if BASE_BODY not in bodies:
        raise ModelError(f"urdf_text: no '{BASE_BODY}' link")
    for b in spec.bodies:
        if b.name == "world":
            continue
        if b.mass < min_mass:
            b.mass = min_mass
            b.fullinertia = [np.nan, 0, 0, 0, 0, 0]
            b.inertia = [min_inertia] * 3
            b.explicitinertial = True
    if not self_collisions:
        for g in spec.geoms:
            g.conaffinity = 0
    if free_base:
        bodies[BASE_BODY].add_freejoint(name=FREE_JOINT)
    for site, link, xyz, rpy in imus:
        if link not in bodies:
            raise ModelError(f"sensor '{site}' is on unknown link '{link}'")
        bodies[link].add_site(name=site, pos=xyz, quat=_rpy_to_quat_wxyz(rpy))
        if imu_sensors:
            spec.add_sensor(name=site + "_acc", type=mujoco.mjtSensor.mjSENS_ACCELEROMETER,
                            objtype=mujoco.mjtObj.mjOBJ_SITE, objname=site)
            spec.add_sensor(name=site + "_gyro", type=mujoco.mjtSensor.mjSENS_GYRO,
                            objtype=mujoco.mjtObj.mjOBJ_SITE, objname=site)
    return spec


def to_mujoco_model(urdf_text: str, **kwargs):
    """`to_mujoco_spec(urdf_text, **kwargs).compile()` (a `mujoco.MjModel`)."""
    spec = to_mujoco_spec(urdf_text, **kwargs)
    try:
        return spec.compile()
    except Exception as exc:
        raise ModelError(f"urdf_text: MuJoCo cannot compile the model: {exc}") from exc
