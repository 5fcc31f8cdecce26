"""Seed 000 PAM exoskeleton: gravity torque (eq. 1.4-1.8), Config. A pulley (eq. 2.1-2.4), the
pressure optimum and its RMS mismatch (eq. 2.5, §2.5.1), and the device on the human."""
import math

import numpy as np
import pinocchio as pin
import pytest

from exo_control.exo_model import create_exo_model
from exo_control.exo_model.arm import arm_frame
from exo_control.pam.gravity import ArmSegments, shoulder_gravity_torque
from exo_control.pam.pressure import WORKING_RANGE, PamDesign, optimal_pressure, rms_mismatch
from exo_control.pam.pulley import PulleyGeometry
from exo_estimation.model.anthropometric import generate_human_model
from exo_estimation.model.human_model import HumanModel
from arm_postures import arms_flexed


@pytest.mark.parametrize("load,seed", [(0.0, 10.01), (1.0, 16.45), (2.0, 22.90)])
def test_gravity_torque_at_90_deg_is_the_seed_figure(load, seed):
    """Seed 000 §1.1.2 (and docs/models/human-model.md): 1.70 m / 70 kg, elbow extended, 90 deg:
    10.01 / 16.45 / 22.90 N m with 0 / 1 / 2 kg in the hand."""
    assert float(shoulder_gravity_torque(math.pi / 2, 0.0, ArmSegments.winter(1.70, 70.0), load)) == \
        pytest.approx(seed, abs=0.006)


def test_gravity_torque_equals_the_generated_models_inverse_dynamics():
    """Eq. 1.4-1.8 at any flexion and elbow angle equal the static RNEA torque of the generated
    1.70 m / 70 kg model (an independent multibody computation on the same Winter tables)."""
    h = generate_human_model(1.70, 70.0)
    m = h.model
    d = m.createData()
    jz, je = (7 + h.joint_indices([j])[0] for j in ("jRightShoulder_rotz", "jRightElbow_rotz"))
    vz = 6 + h.joint_indices(["jRightShoulder_rotz"])[0]
    rx = 7 + h.joint_indices(["jRightShoulder_rotx"])[0]
    for t1, t2 in ((90, 0), (60, 30), (120, 45), (135, 90), (100, 10)):
        q = pin.neutral(m)
        q[rx] = math.pi / 2           # arm hanging down: flexion is then rotz about the lateral axis
        q[jz] = math.radians(t1)
        q[je] = math.radians(t2)       # elbow flexion, in the same sagittal plane
        tau = pin.rnea(m, d, q, np.zeros(m.nv), np.zeros(m.nv))
        pin.framesForwardKinematics(m, d, q)
        gh, elbow = (d.oMf[m.getFrameId(l)].translation for l in ("RightUpperArm", "RightForeArm"))
        L1 = np.linalg.norm(elbow - gh)
        assert elbow[2] - gh[2] == pytest.approx(-L1 * math.cos(math.radians(t1)), abs=1e-12)  # flexed by t1
        assert elbow[0] - gh[0] == pytest.approx(L1 * math.sin(math.radians(t1)), abs=1e-12)   # forward
        seed = float(shoulder_gravity_torque(math.radians(t1), math.radians(t2), ArmSegments.winter(1.70, 70.0)))
        assert abs(tau[vz]) == pytest.approx(seed, rel=1e-9), (t1, t2)


def test_heron_lever_is_the_cable_line_distance():
    """Eq. 2.3-2.4 (Heron) equal the distance from SJC to the cable line computed from the points,
    and the contraction is k_i at the reference 90 deg and grows with flexion (the cable shortens)."""
    g = PulleyGeometry()
    for t in WORKING_RANGE:
        assert float(g.lever(t)) == pytest.approx(g.signed_lever(t), rel=1e-9)
        P, B = g.points(t)
        assert np.linalg.norm(P - B) == pytest.approx(float(g.cable_length(t)), rel=1e-12)
    k = PamDesign().contraction(WORKING_RANGE)
    assert k[0] == 0.0 and np.all(np.diff(k) > 0)
    assert g.signed_lever(math.radians(60)) < 0 < g.signed_lever(math.radians(75))  # turns at alpha - beta


@pytest.mark.parametrize("load,p_seed,e_seed", [(0.0, None, 0.53), (1.0, None, 1.74), (2.0, None, 3.22)])
def test_optimum_pressure_and_rms_mismatch_are_the_seeds(load, p_seed, e_seed):
    """Seed 000 §2.5.1: with DMSP-10, k_i = 0 %, alpha = 85 deg, a = 0.11 m, L0 = 0.35 m (and
    l = 0.25 m, r_b = 0.06 m, §2.2) the pressure is about 4.2 bar unloaded and the RMS mismatch
    over 90-135 deg is 0.53 / 1.74 / 3.22 N m with 0 / 1 / 2 kg in the hand."""
    p, e = optimal_pressure(PamDesign(), load)
    assert e == pytest.approx(e_seed, abs=0.005)
    if load == 0.0:
        assert round(p / 100.0, 1) == 4.2
    assert 0.0 < p <= 800.0
    # a true minimum: 5 kPa either side is worse
    d = PamDesign()
    assert rms_mismatch(d, p - 5, load) > e and rms_mismatch(d, p + 5, load) > e


def test_the_optimum_needs_more_pressure_with_load_and_loses_accuracy():
    """Seed 000 §2.5.1: the device adapts through the pressure, but the mismatch grows with the load."""
    ps, es = zip(*(optimal_pressure(PamDesign(), L) for L in (0.0, 1.0, 2.0)))
    assert ps[0] < ps[1] < ps[2] <= 800.0 and es[0] < es[1] < es[2]


@pytest.fixture(scope="module")
def human():
    return HumanModel.from_urdf("exoSubject01")


def test_device_on_the_human_gives_the_seed_torque_about_the_shoulder(human):
    """At flexion theta1 the bracelet force's moment about the shoulder centre, about the elevation
    axis, is F(p, k) r (eq. 1.9 x eq. 2.3), computed here from the published wrench."""
    model = create_exo_model("pam", human)
    design = PamDesign()
    for deg in (90.0, 110.0, 135.0):
        q = arms_flexed(human, deg)
        out = model.loads_at(q)
        arm = arm_frame(model.kin, "right")
        assert arm.beta == pytest.approx(math.radians(deg), abs=1e-9)
        w = out.wrench("RightUpperArm")
        moment = np.cross(w.point_world - arm.gh, w.force_world) @ arm.axis
        expected = float(design.support_torque(math.radians(deg), 420.0))
        assert moment == pytest.approx(expected, rel=1e-9)
        assert out.channels["torque_right"] == pytest.approx(expected, rel=1e-9)
        assert w.link == "RightUpperArm" and abs(np.linalg.norm(w.point) - np.hypot(0.25, 0.06)) < 1e-12
