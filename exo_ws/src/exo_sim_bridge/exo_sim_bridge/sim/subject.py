"""The simulated subject: a 48-DoF human model in MuJoCo with the suit's sensors.

Built from a URDF (default: the project's subject ``exoSubject01``, ``exo_description``; any
path, ``package://`` URI or subject name of ``exo_estimation.model.resolve``) or from
anthropometrics (``exo_estimation.model.anthropometric.generate_urdf``), loaded
in MuJoCo through ``MjSpec`` (see ``mujoco_prep``), with:

- the 17 Xsens IMUs (seed 003 §III-A): one site per URDF ``<sensor>`` pose (``link_H_sensor``)
  carrying a MuJoCo ``accelerometer`` (proper acceleration, m/s^2, site frame), ``gyro`` (rad/s,
  site frame) and ``framequat`` (site orientation in the world, wxyz in MuJoCo);
- the four shoe F/T sensor sites, poses in the foot frames: the model's ``<foot>_<sensor>_ft``
  frames when it has them, else the ingestion's default table (``shoe_layout``);
- the hand-held tool of seed 003 §III (0.66 kg power drill): a welded body ``Tool`` in
  ``RightHand`` (a point mass at the grip; the tool tip at ``tool_length`` from the grip along the
  hand's long axis, wrist -> hand centre of mass). MuJoCo's dynamics include it, the estimator
  receives it as a known payload (case key ``payload_*``).

The Pinocchio model of the same URDF (``HumanModel``) is kept alongside for the kinematic
solver of the prescribed motion and for the consistency tests; all dynamics truth comes from
MuJoCo.
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Sequence

import mujoco
import numpy as np
import pinocchio as pin

from exo_estimation.errors import ModelError
from exo_estimation.model.resolve import DEFAULT_SUBJECT, resolve_urdf
from exo_estimation.model import HumanModel
from exo_sim_bridge.errors import SimModelError, SimParameterError
from exo_sim_bridge.sim.mujoco_prep import spec_from_urdf
from exo_sim_bridge.sim.shoe_layout import ShoeSensor, shoe_sensors_of

DEFAULT_URDF = DEFAULT_SUBJECT
TOOL_MASS = 0.66  # kg, seed 003 §III (power drill)
TOOL_LENGTH = 0.20  # m, grip to tip (not given in the seed: a parameter)
TOOL_HAND = "RightHand"
EXO_LINKS = ("RightUpperArm", "LeftUpperArm", "Pelvis")  # PAEXO attachments, seed 003 §II-E (the default;
#                                                            any model's links: sim.exo_loads.links_of)


@dataclass(frozen=True)
class Tool:
    """The hand-held tool: point mass ``mass`` (kg) at ``com`` and tip ``tip`` (m, hand frame)."""

    link: str
    mass: float
    length: float
    grip: np.ndarray
    axis: np.ndarray

    @property
    def com(self) -> np.ndarray:
        return self.grip

    @property
    def tip(self) -> np.ndarray:
        return self.grip + self.length * self.axis


def _quat_wxyz(R: np.ndarray) -> np.ndarray:
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(R, dtype=float).reshape(9))
    return q


class SimSubject:
    """A human subject in MuJoCo plus its Pinocchio twin (``human``). Immutable after build."""

    def __init__(self, human: HumanModel, *, tool_mass: float = TOOL_MASS,
                 tool_length: float = TOOL_LENGTH,
                 shoe_sensors: Sequence[ShoeSensor] | None = None) -> None:
        if not np.isfinite(tool_mass) or tool_mass < 0.0:
            raise SimParameterError("tool_mass", f"must be >= 0 kg, got {tool_mass}")
        if not np.isfinite(tool_length) or tool_length < 0.0 or tool_length > 1.0:
            raise SimParameterError("tool_length", f"must be in [0, 1] m, got {tool_length}")
        self.human = human
        self.shoe_sensors = tuple(shoe_sensors) if shoe_sensors is not None else shoe_sensors_of(human)
        for s in self.shoe_sensors:
            if s.foot not in human.link_names:
                raise SimParameterError("shoe_sensors", f"sensor '{s.name}' on unknown link '{s.foot}'")
        self.tool = self._make_tool(tool_mass, tool_length)
        spec = spec_from_urdf(human.urdf_text, human.base_link)
        self._add_tool(spec)
        self._add_imus(spec)
        self._add_shoes(spec)
        try:
            self.mj_model = spec.compile()
        except Exception as exc:  # noqa: BLE001
            raise SimModelError(f"MuJoCo cannot compile the subject: {exc}") from exc
        m = self.mj_model
        if m.nv != human.nv:
            raise SimModelError(f"MuJoCo has {m.nv} DoF, Pinocchio {human.nv}")
        self.joint_names = human.joint_names
        self.qpos_adr = np.array([m.joint(j).qposadr[0] for j in self.joint_names], dtype=int)
        self.dof_adr = np.array([m.joint(j).dofadr[0] for j in self.joint_names], dtype=int)
        self.base_body = m.body(human.base_link).id
        self.imu_names = tuple(i.name for i in human.imus)
        self.imu_links = tuple(i.link for i in human.imus)
        self.imu_sensor_adr = {
            kind: np.array([m.sensor(f"{n}_{kind}").adr[0] for n in self.imu_names], dtype=int)
            for kind in ("acc", "gyro", "quat")
        }
        self.shoe_site = np.array([m.site(f"shoe_{s.name}").id for s in self.shoe_sensors], dtype=int)

    # ----------------------------------------------------------------- construction
    @classmethod
    def from_urdf(cls, path: str | os.PathLike | None = None, models_dir: str | None = None, **kw) -> "SimSubject":
        """Subject of a URDF (default: the project's ``exoSubject01``); `path` may be a file,
        a ``package://`` URI or a subject name (``model.resolve``, `models_dir` for third-party ones)."""
        try:
            path = resolve_urdf(DEFAULT_URDF if path is None else path, models_dir)
        except ModelError as exc:
            raise SimParameterError("urdf", str(exc)) from None
        return cls(HumanModel.from_urdf(path), **kw)

    @classmethod
    def from_anthropometrics(cls, height: float, mass: float, **kw) -> "SimSubject":
        """Subject generated from height (m) and mass (kg) (seed 003 §II-F, Winter tables)."""
        if not np.isfinite(height) or not 1.0 <= height <= 2.5:
            raise SimParameterError("height", f"must be in [1.0, 2.5] m, got {height}")
        if not np.isfinite(mass) or mass <= 0.0:
            raise SimParameterError("mass", f"must be > 0 kg, got {mass}")
        try:
            from exo_estimation.model.anthropometric import generate_urdf  # type: ignore
        except ImportError as exc:
            raise SimModelError("the URDF generator (exo_estimation.model.anthropometric) is "
                                "not available: use from_urdf") from exc
        return cls(HumanModel.from_urdf_string(generate_urdf(height, mass)), **kw)

    def _make_tool(self, mass: float, length: float) -> Tool:
        h = self.human
        jid = h.link_joint_id(TOOL_HAND)
        link_H_joint = h.joint_H_link(TOOL_HAND).inverse()
        grip = link_H_joint.act(np.array(h.model.inertias[jid].lever))
        norm = np.linalg.norm(grip)
        if norm < 1e-6:
            raise SimModelError(f"{TOOL_HAND}: centre of mass at the wrist, no hand axis")
        return Tool(TOOL_HAND, float(mass), float(length), grip, grip / norm)

    # ----------------------------------------------------------------- spec editing
    def _add_tool(self, spec: mujoco.MjSpec) -> None:
        hand = spec.body(TOOL_HAND)
        if self.tool.mass > 0.0:
            body = hand.add_body(name="Tool", pos=self.tool.com)
            body.mass = self.tool.mass
            body.ipos = [0.0, 0.0, 0.0]  # explicit: the default would not be the body origin
            body.iquat = [1.0, 0.0, 0.0, 0.0]
            body.inertia = [1e-12, 1e-12, 1e-12]  # point mass (MuJoCo needs > 0)
            body.explicitinertial = True
        hand.add_site(name="tool_tip", pos=self.tool.tip)

    def _add_imus(self, spec: mujoco.MjSpec) -> None:
        for imu in self.human.imus:
            body = spec.body(imu.link)
            H = imu.link_H_sensor
            if spec.site(imu.name) is None:  # mujoco_compat may have placed it already
                body.add_site(name=imu.name, pos=np.array(H.translation), quat=_quat_wxyz(H.rotation))
            for kind, stype in (("acc", mujoco.mjtSensor.mjSENS_ACCELEROMETER),
                                ("gyro", mujoco.mjtSensor.mjSENS_GYRO),
                                ("quat", mujoco.mjtSensor.mjSENS_FRAMEQUAT)):
                spec.add_sensor(name=f"{imu.name}_{kind}", type=stype,
                                objtype=mujoco.mjtObj.mjOBJ_SITE, objname=imu.name)

    def _add_shoes(self, spec: mujoco.MjSpec) -> None:
        for s in self.shoe_sensors:
            spec.body(s.foot).add_site(name=f"shoe_{s.name}", pos=s.position,
                                       quat=_quat_wxyz(s.rotation))

    # ----------------------------------------------------------------- helpers
    def new_data(self) -> mujoco.MjData:
        return mujoco.MjData(self.mj_model)

    def body_id(self, link: str) -> int:
        bid = mujoco.mj_name2id(self.mj_model, mujoco.mjtObj.mjOBJ_BODY, link)
        if bid < 0:
            raise SimParameterError("link", f"unknown link '{link}'")
        return int(bid)

    def link_point(self, link: str, name: str) -> np.ndarray:
        """Named points of links in the link frame: ``com`` (URDF centre of mass), ``origin``."""
        if name == "origin":
            return np.zeros(3)
        if name == "com":
            h = self.human
            jid = h.link_joint_id(link)
            return h.joint_H_link(link).inverse().act(np.array(h.model.inertias[jid].lever))
        raise SimParameterError("point", f"unknown point name '{name}'")

    def mass(self) -> float:
        """Total mass simulated (body + tool), kg."""
        return float(self.human.total_mass + self.tool.mass)


def se3_to_matrix(M: pin.SE3) -> np.ndarray:
    return np.asarray(M.homogeneous)
