"""W-EXOS kinematics (seed 001 §4.4.1, Fig. 4.3) and workspace."""
import numpy as np
import pytest

from exo_control.errors import OutOfDeviceRange, UnreachableOrientation
from exo_control.wexos.kinematics import WexosKinematics, joint_axes, rotation, wrist_rotation
from exo_control.wexos.workspace import covered_fraction, range_product_fraction, rom_grid

KIN = WexosKinematics()


def test_axes_follow_gamma_rotations():
    a = joint_axes()
    assert np.allclose(np.linalg.norm(a, axis=1), 1.0)
    assert np.isclose(np.degrees(np.arccos(a[0] @ a[1])), 80.0)   # 90 - gamma1
    assert np.isclose(a[1] @ a[2], 0.0)
    # a3 is x rotated by gamma2 about y' then gamma1 about x: angle to x is 15 deg
    assert np.isclose(np.degrees(np.arccos(a[2] @ [1, 0, 0])), 15.0)


@pytest.mark.parametrize("ps", [-80.0, -30.0, 25.0, 90.0])
def test_pure_ps_moves_only_j1(ps):
    q = KIN.inverse_wrist_angles(np.radians([ps, 0, 0]))
    assert np.allclose(q, np.radians([ps, 0, 0]), atol=1e-9)


@pytest.mark.parametrize("angles", [[0, -40, 0], [0, 12, 0], [0, 0, 60], [0, 0, -70]])
def test_pure_rud_or_fe_moves_all_three(angles):
    q = KIN.inverse_wrist_angles(np.radians(angles))
    assert np.all(np.abs(np.degrees(q)) > 0.05), np.degrees(q)  # coupling (Fig. 4.3b,c)
    assert np.allclose(KIN.forward(q), wrist_rotation(np.radians(angles)), atol=1e-12)


def test_fk_ik_round_trip_over_rom_grid():
    n_ok = 0
    for ang in rom_grid(n=9):
        R = wrist_rotation(ang)
        for q in KIN.inverse_solutions(R):
            assert np.abs(KIN.forward(q) - R).max() < 1e-9
            assert np.allclose(KIN.forward_wrist_angles(q), ang, atol=1e-6)
            n_ok += 1
    assert n_ok == 2 * 9 ** 3


def test_joint_round_trip_inside_ranges():
    rng = np.random.default_rng(1)
    for _ in range(200):
        q = rng.uniform(KIN.ranges.lower, KIN.ranges.upper)
        q_back = KIN.inverse(KIN.forward(q), q_ref=q)
        assert np.allclose(q_back, q, atol=1e-6)


def test_unreachable_near_j1_axis():
    # handle axis a3 turned onto the J1 axis: closer than gamma1 = 10 deg
    a3, z = joint_axes()[2], np.array([0.0, 0.0, 1.0])
    axis = np.cross(a3, z)
    R = rotation(axis / np.linalg.norm(axis), np.arccos(a3 @ z))   # R a3 = J1 axis
    assert np.allclose(R @ a3, z)
    with pytest.raises(UnreachableOrientation, match="deg from the J1 axis"):
        KIN.inverse_solutions(R)
    R8 = rotation(axis / np.linalg.norm(axis), np.arccos(a3 @ z) - np.radians(8.0))  # 8 deg < 10 deg
    with pytest.raises(UnreachableOrientation):
        KIN.inverse_solutions(R8)
    R12 = rotation(axis / np.linalg.norm(axis), np.arccos(a3 @ z) - np.radians(12.0))  # 12 deg: reachable
    assert len(KIN.inverse_solutions(R12)) == 2


def test_out_of_device_range_named():
    with pytest.raises(OutOfDeviceRange, match="device ranges"):
        KIN.inverse_wrist_angles(np.radians([170.0, 0, 0]))


def test_workspace_fractions():
    assert range_product_fraction() == pytest.approx(159.0 / 170.0)   # 93.5 %, thesis 93.3 %
    frac = covered_fraction(n=7)
    print(f"covered orientation-workspace fraction (7^3 grid): {100 * frac:.1f} %")
    assert 0.6 < frac < range_product_fraction()
