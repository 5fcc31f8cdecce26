"""Seed 002 cam exoskeleton: shoulder rhythm (eq. 2.2-2.6, Table 2.1), the spatial cam law
(Ch. 4, Table 4.1), the pulley-cable variant (§6.3, Table 6.9, Fig. 6.28), the device on the human."""

import numpy as np
import pytest

from exo_control.cam.arm_gravity import gravity_torque
from exo_control.cam.cam_law import CamDesign
from exo_control.cam.pulley_cable import PulleyCable, recovery
from exo_control.cam.rhythm import cgh_position, rhythm_angles
from exo_control.exo_model import create_exo_model
from exo_control.exo_model.arm import arm_frame
from exo_estimation.model.human_model import HumanModel
from arm_postures import arms_flexed

THETA = (0.0, 30.0, 80.0, 140.0, 180.0)


def test_rhythm_angles_at_the_table_points_and_the_closure_invariant():
    """Seed 002 Table 2.1 with its Delta alpha / Delta eta columns as the thesis's code assigns them
    (Delta alpha = 0, 4, 15, 15, 24; Delta eta = 0, 26, 65, 90, 121 deg at theta1 = 0, 30, 80, 140,
    180) and eq. 2.4-2.6 (99, 143, 118 deg): alpha + beta + eta - 360 = theta1 at every elevation.
    The printed assignment closes the chain too, but with a clavicle angle seed 000 rules out."""
    a, b, e = rhythm_angles(THETA)
    np.testing.assert_allclose(a, [99, 103, 114, 114, 123])
    np.testing.assert_allclose(b, [143, 143, 143, 178, 178])
    np.testing.assert_allclose(e, [118, 144, 183, 208, 239])
    t = np.linspace(0, 180, 361)
    np.testing.assert_allclose(np.sum(rhythm_angles(t), axis=0) - 360.0, t, atol=1e-12)
    printed_alpha = 99 + np.array([0, 26, 65, 90, 121])      # the columns as printed
    printed_eta = 118 + np.array([0, 4, 15, 15, 24])
    assert np.abs(printed_alpha + b + printed_eta - 360 - np.array(THETA)).max() == 0  # the sum holds...
    # ...but the clavicle angle then runs far outside seed 000's eq. 1.2 (alpha <= 123 deg)
    assert printed_alpha.max() > 200


def test_rhythm_is_seed_000_eq_1_2_1_3():
    """Seed 000 eq. 1.2-1.3: alpha = 0.13 t + 99 (0-30), 0.22 t + 96.4 (30-80), 114 (80-140),
    0.225 t + 82.5 (140-180); beta = 143 (0-80), 0.58 t + 96.4 (80-140), 178 (140-180) deg."""
    for t in np.linspace(0, 180, 37):
        alpha = (0.13 * t + 99 if t <= 30 else 0.22 * t + 96.4 if t <= 80 else 114.0 if t <= 140 else 0.225 * t + 82.5)
        beta = 143.0 if t <= 80 else 0.58 * t + 96.4 if t <= 140 else 178.0
        a, b, _ = rhythm_angles(t)
        assert float(a) == pytest.approx(alpha, abs=0.11) and float(b) == pytest.approx(beta, abs=0.6)


def test_glenohumeral_centre_moves_11_cm_up_and_2_cm_sideways():
    """Seed 000 §1.1.2 (the same model, eq. 1.1): for a 1.70 m subject the SJC rises about 11 cm
    over 0-180 deg and moves about 2 cm horizontally, mainly above 130 deg."""
    t = np.arange(0.0, 181.0)
    x, y = cgh_position(t, 1.70)
    assert 0.105 < y.max() - y.min() < 0.12
    assert 0.015 < x.max() - x.min() < 0.025
    assert abs(x[180] - x[130]) > 0.7 * abs(x[180] - x[0])


def test_cam_riser_polynomial_is_table_4_1():
    """Seed 002 eq. 4.22-4.23, Table 4.1: C7..C0 = 0.0005, -0.0013, 0.0054, 0.0256, 0.0253, 1.0069,
    0.3745, 0.0000 (mm, theta1 in rad), from the code's riser law over 0-120 deg."""
    C = CamDesign().riser_polynomial()
    np.testing.assert_allclose(C, [0.0005, -0.0013, 0.0054, 0.0256, 0.0253, 1.0069, 0.3745, 0.0], atol=5e-5)


def test_cam_torques_and_the_thesis_statements():
    """Seed 002 §4.2 and Ch. 7: the storage torque exceeds the release torque (friction added,
    eq. 4.29-4.30 vs 4.27-4.28); recovery "up to 98 %" (at the lowered arm); in the first 20 deg the
    residual torque stays below 3 N m."""
    c = CamDesign()
    t = c.grid()
    assert np.all(c.torque(t, "storage") > c.torque(t, "frictionless"))
    assert np.all(c.torque(t, "frictionless") >= c.torque(t, "release"))
    assert 98.0 <= float(c.recovery(0.0)) <= 99.0
    first = t[t <= 20.0]
    resid = gravity_torque(first, margin_nm=3.0) - c.torque(first)
    assert np.abs(resid).max() < 3.0
    # springs: 4 x 18.01 N/mm from 9.04 to 3.2 mm (Table 4.2, code)
    assert float(c.spring_force(0.0)) == pytest.approx(72.04 * 9.04) and float(c.spring_force(120.0)) == pytest.approx(72.04 * 3.2)


def test_cam_wedge_law_does_not_conserve_the_spring_energy():
    """The thesis's wedge torques deliver several times the energy its springs release over 0-120
    deg (a known inconsistency of the design law, kept and documented)."""
    work, released = CamDesign().energy_balance()
    assert released == pytest.approx(0.5 * 72.04e3 * (9.04e-3**2 - 3.2e-3**2))
    assert work > 4 * released


@pytest.mark.parametrize("c,seed_cm", [(0.20, 4.1), (0.25, 4.2), (0.30, 4.3)])
def test_pulley_cable_length_variation_is_table_6_9(c, seed_cm):
    """Seed 002 Table 6.9: cable length variation 4.1 / 4.2 / 4.3 cm for c = 20 / 25 / 30 cm."""
    assert PulleyCable(c=c).cable_variation() * 100 == pytest.approx(seed_cm, abs=0.1)


def test_pulley_cable_recovery_curve():
    """Seed 002 §6.3 (Fig. 6.28, 210 mm Shadow Robot muscle): the torque is compensated "from 90 %
    to 75 % between about 90 and 115 degrees" and down to "50 %" at the end of the range (125 deg)."""
    th, r = recovery()
    at = lambda deg: float(r[np.argmin(np.abs(th - deg))])  # noqa: E731
    assert at(90.0) == pytest.approx(90.0, abs=1.5)
    assert at(115.0) == pytest.approx(75.0, abs=1.5)
    assert at(125.0) == pytest.approx(50.0, abs=3.0)


@pytest.fixture(scope="module")
def human():
    return HumanModel.from_urdf("exoSubject01")


def test_device_applies_the_cam_torque_about_the_shoulder(human):
    model = create_exo_model("cam", human)
    design = CamDesign()
    for deg in (30.0, 90.0, 115.0, 150.0):
        out = model.loads_at(arms_flexed(human, deg))
        arm = arm_frame(model.kin, "right")
        w = out.wrench("RightUpperArm")
        moment = np.cross(w.point_world - arm.gh, w.force_world) @ arm.axis
        assert moment == pytest.approx(float(design.torque(min(deg, 120.0))), rel=1e-9)
        assert out.clamped == (deg > 120.0)
        assert out.channels["cgh_rise_right"] == pytest.approx(cgh_position(deg)[1] - cgh_position(0.0)[1])
