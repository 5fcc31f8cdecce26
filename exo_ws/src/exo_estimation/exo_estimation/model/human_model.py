"""`HumanModel`: the immutable human multibody model (seed 003 §II-B, §II-F), built once.

A floating-base Pinocchio model (`pin.JointModelFreeFlyer` at `Pelvis`, the base link) of an
IIT-style 48-DoF human URDF, plus what Pinocchio does not parse: the IMU `<sensor>` tags
(iDynTree convention: one `accelerometer` and one `gyroscope` per instrumented link, same pose),
the body area of each joint and name look-ups. Mutable per-call workspaces (`pin.Data`) are
created with `create_data()` (Pinocchio's model/data split).

Conventions (docs/conventions.md): Pinocchio configuration `q = [p_base (3), quat_base xyzw (4),
s (n)]`, velocity `v = [v_base (3), omega_base (3), s_dot (n)]` with the base twist in base
coordinates (Pinocchio LOCAL). Joint arrays outside this module may use any order: map them with
`joint_indices(names)`.
"""
from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from typing import Iterable, Sequence

import numpy as np
import pinocchio as pin

from exo_estimation.errors import ModelError, UnknownNameError
from exo_estimation.model.body_areas import BODY_AREAS, body_area_of_joint
from exo_estimation.model.resolve import resolve_urdf

BASE_LINK = "Pelvis"
FOOT_LINKS = ("LeftFoot", "RightFoot")


@dataclass(frozen=True)
class ImuPlacement:
    """One IMU of the suit: `name` (e.g. `RightUpperArm_imu`), carried by `link`.

    `link_H_sensor` is the sensor frame in the link frame (pin.SE3); `frame_id` the Pinocchio
    frame of the link, `joint_id` the Pinocchio joint (body) that moves it, and `joint_H_sensor`
    the sensor frame in that joint's frame (link placement composed with the sensor placement).
    """

    name: str
    link: str
    link_H_sensor: pin.SE3
    frame_id: int
    joint_id: int
    joint_H_sensor: pin.SE3


def _origin_to_se3(elem: ET.Element | None) -> pin.SE3:
    if elem is None:
        return pin.SE3.Identity()
    xyz = np.array([float(x) for x in elem.get("xyz", "0 0 0").split()])
    rpy = np.array([float(x) for x in elem.get("rpy", "0 0 0").split()])
    if xyz.shape != (3,) or rpy.shape != (3,):
        raise ModelError(f"sensor origin must have 3 xyz and 3 rpy values, got {elem.attrib}")
    return pin.SE3(pin.rpy.rpyToMatrix(*rpy), xyz)


@dataclass
class HumanModel:
    """The human model. Build it with `from_urdf(path)` or `from_urdf_string(text)`."""

    model: pin.Model
    urdf_text: str
    urdf_path: str | None
    imus: tuple[ImuPlacement, ...]
    base_link: str = BASE_LINK
    joint_names: tuple[str, ...] = field(init=False)
    body_area: dict[str, str] = field(init=False)

    def __post_init__(self) -> None:
        m = self.model
        if m.njoints < 2 or m.joints[1].shortname() != "JointModelFreeFlyer":
            raise ModelError("the model must have a free-flyer root joint (floating base)")
        self.joint_names = tuple(m.names[i] for i in range(2, m.njoints))
        for i in range(2, m.njoints):
            if m.joints[i].nv != 1:
                raise ModelError(f"joint '{m.names[i]}' has {m.joints[i].nv} DoF: only 1-DoF joints are supported")
        self.body_area = {j: body_area_of_joint(j) for j in self.joint_names}
        self._joint_index = {j: k for k, j in enumerate(self.joint_names)}
        self._link_frames = {
            f.name: fid for fid, f in enumerate(m.frames) if f.type == pin.FrameType.BODY
        }
        if self.base_link not in self._link_frames:
            raise ModelError(f"base link '{self.base_link}' not in the model")

    # ----------------------------------------------------------------- construction
    @classmethod
    def from_urdf(cls, path: str | os.PathLike, models_dir: str | os.PathLike | None = None) -> "HumanModel":
        """Load a URDF file (the eight IIT reference models, or one written by the generator).

        `path` may also be a `package://` URI or a subject name (`exoSubject01`, or a third-party
        model of the `models_dir` folder such as `humanSubject01`: see `model.resolve`).
        """
        path = os.fspath(resolve_urdf(path, models_dir))
        try:
            with open(path, encoding="utf-8") as fh:
                text = fh.read()
        except OSError as exc:
            raise ModelError(f"cannot read URDF '{path}': {exc}") from exc
        return cls.from_urdf_string(text, path=path)

    @classmethod
    def from_urdf_string(cls, text: str, path: str | None = None) -> "HumanModel":
        where = path or "<urdf string>"
        try:
            model = pin.buildModelFromXML(text, pin.JointModelFreeFlyer())
        except Exception as exc:  # pinocchio raises ValueError/RuntimeError on bad XML
            raise ModelError(f"{where}: Pinocchio cannot parse the URDF: {exc}") from exc
        try:
            root = ET.fromstring(text)
        except ET.ParseError as exc:
            raise ModelError(f"{where}: invalid XML: {exc}") from exc
        root_link = model.frames[model.getFrameId(model.names[1])] if model.njoints > 1 else None
        base = BASE_LINK
        if root_link is not None:
            # the link attached to the free flyer is the base link (Pelvis in the IIT models)
            bodies = [f.name for f in model.frames if f.type == pin.FrameType.BODY and f.parentJoint == 1]
            if bodies:
                base = bodies[0]
        imus = _parse_imus(root, model, where)
        return cls(model=model, urdf_text=text, urdf_path=path, imus=imus, base_link=base)

    def create_data(self) -> pin.Data:
        return self.model.createData()

    # ----------------------------------------------------------------- sizes and names
    @property
    def n_joints(self) -> int:
        return len(self.joint_names)

    @property
    def nq(self) -> int:
        return self.model.nq

    @property
    def nv(self) -> int:
        return self.model.nv

    @property
    def total_mass(self) -> float:
        return float(sum(inertia.mass for inertia in self.model.inertias))

    @property
    def link_names(self) -> tuple[str, ...]:
        return tuple(self._link_frames)

    @property
    def body_areas(self) -> tuple[str, ...]:
        return BODY_AREAS

    def joint_lower_limits(self) -> np.ndarray:
        return np.array(self.model.lowerPositionLimit[7:], dtype=float)

    def joint_upper_limits(self) -> np.ndarray:
        return np.array(self.model.upperPositionLimit[7:], dtype=float)

    def joint_indices(self, names: Iterable[str]) -> np.ndarray:
        """Indices (0..n-1, model order) of the named joints; raises UnknownNameError naming one."""
        out = []
        for n in names:
            n = str(n)
            if n not in self._joint_index:
                raise UnknownNameError(f"unknown joint '{n}' (model has {self.n_joints} joints, e.g. {self.joint_names[0]})")
            out.append(self._joint_index[n])
        return np.asarray(out, dtype=int)

    def link_frame_id(self, link: str) -> int:
        try:
            return self._link_frames[link]
        except KeyError:
            raise UnknownNameError(f"unknown link '{link}'") from None

    def link_joint_id(self, link: str) -> int:
        """Pinocchio joint (body) index that carries `link` (fixed links are merged into bodies)."""
        return int(self.model.frames[self.link_frame_id(link)].parentJoint)

    def joint_H_link(self, link: str) -> pin.SE3:
        """Placement of the link frame in its Pinocchio joint frame."""
        return self.model.frames[self.link_frame_id(link)].placement

    def imu(self, name: str) -> ImuPlacement:
        for imu in self.imus:
            if imu.name == name or imu.link == name:
                return imu
        raise UnknownNameError(f"unknown IMU '{name}'")

    # ----------------------------------------------------------------- state packing
    def configuration(self, base_pos: Sequence[float], base_quat_xyzw: Sequence[float],
                      s: Sequence[float], joint_names: Sequence[str] | None = None) -> np.ndarray:
        """Pinocchio q from the base pose and joint positions (joints not named are 0)."""
        q = pin.neutral(self.model)
        q[:3] = base_pos
        quat = np.asarray(base_quat_xyzw, dtype=float)
        norm = np.linalg.norm(quat)
        if not np.isfinite(norm) or norm < 1e-9:
            raise ModelError(f"base quaternion {quat} is not a rotation")
        q[3:7] = quat / norm
        self._scatter(q[7:], s, joint_names)
        return q

    def velocity(self, base_twist: Sequence[float], ds: Sequence[float],
                 joint_names: Sequence[str] | None = None) -> np.ndarray:
        """Pinocchio v (or a) from the base twist [v; omega] (base coordinates) and joint rates."""
        v = np.zeros(self.nv)
        v[:6] = base_twist
        self._scatter(v[6:], ds, joint_names)
        return v

    def _scatter(self, out: np.ndarray, values: Sequence[float], joint_names: Sequence[str] | None) -> None:
        values = np.asarray(values, dtype=float)
        if joint_names is None:
            if values.shape != (self.n_joints,):
                raise ModelError(f"expected {self.n_joints} joint values, got shape {values.shape}")
            out[:] = values
        else:
            idx = self.joint_indices(joint_names)
            if values.shape != idx.shape:
                raise ModelError(f"{len(idx)} joint names but {values.shape} values")
            out[idx] = values


def _parse_imus(root: ET.Element, model: pin.Model, where: str) -> tuple[ImuPlacement, ...]:
    """IMUs from `<sensor type="accelerometer">` tags (their gyroscope twins must agree)."""
    acc: dict[str, tuple[str, pin.SE3]] = {}
    gyro: dict[str, tuple[str, pin.SE3]] = {}
    for s in root.iter("sensor"):
        stype, name = s.get("type", ""), s.get("name", "")
        parent = s.find("parent")
        if parent is None or "link" not in parent.attrib:
            raise ModelError(f"{where}: sensor '{name}' has no <parent link=...>")
        base = name
        for suffix in ("_accelerometer", "_gyro", "_gyroscope"):
            if base.endswith(suffix):
                base = base[: -len(suffix)]
        entry = (parent.get("link"), _origin_to_se3(s.find("origin")))
        if stype == "accelerometer":
            acc[base] = entry
        elif stype == "gyroscope":
            gyro[base] = entry
    frames = {f.name: fid for fid, f in enumerate(model.frames) if f.type == pin.FrameType.BODY}
    imus = []
    for base, (link, link_H_sensor) in acc.items():
        if link not in frames:
            raise ModelError(f"{where}: sensor '{base}_accelerometer' is on unknown link '{link}'")
        if base in gyro and not gyro[base][1].isApprox(link_H_sensor, 1e-9):
            raise ModelError(f"{where}: gyroscope and accelerometer '{base}' have different poses")
        fid = frames[link]
        frame = model.frames[fid]
        imus.append(ImuPlacement(name=f"{base}_imu", link=link, link_H_sensor=link_H_sensor,
                                 frame_id=fid, joint_id=int(frame.parentJoint),
                                 joint_H_sensor=frame.placement * link_H_sensor))
    return tuple(imus)
