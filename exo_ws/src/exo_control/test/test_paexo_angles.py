"""ZXY re-parametrization of the URDF shoulder rotation (seed 003 eq. 13-16)."""
import numpy as np
import pinocchio as pin
import pytest
from scipy.spatial.transform import Rotation

from exo_control.errors import StateError
from exo_control.paexo import angles as A
from exo_estimation import optional_data
from exo_estimation.model.resolve import project_subjects, project_urdf

_IIT = optional_data.human_models_dir()
URDFS = [str(project_urdf(n)) for n in project_subjects()] + [
    pytest.param(str(_IIT / f"humanSubject{k:02d}_48dof.urdf") if _IIT else "", marks=pytest.mark.iit_models,
                 id=f"humanSubject{k:02d}") for k in range(1, 9)]


def _random_rotations(n, seed=0):
    return Rotation.random(n, random_state=seed).as_matrix()


def test_eq15_matches_product_of_elementary_rotations_and_scipy():
    rng = np.random.default_rng(1)
    for _ in range(200):
        u = rng.uniform(-np.pi, np.pi, 3)
        expected = A.rot_z(u[2]) @ A.rot_x(u[0]) @ A.rot_y(u[1])
        np.testing.assert_allclose(A.zxy_matrix_eq15(u), expected, atol=1e-15)
        # scipy intrinsic 'ZXY' = Rz Rx Ry (independent implementation)
        ref = Rotation.from_euler("ZXY", [u[2], u[0], u[1]]).as_matrix()
        np.testing.assert_allclose(A.zxy_matrix_eq15(u), ref, atol=1e-14)


def test_round_trip_random_rotations():
    worst = 0.0
    for R in _random_rotations(2000):
        up = A.zxy_angles(R)
        assert -np.pi / 2 <= up[0] <= np.pi / 2
        worst = max(worst, np.abs(A.zxy_matrix_eq15(up) - R).max())
    assert worst <= 1e-9, worst


@pytest.mark.parametrize("delta", [1e-2, 1e-5, 1e-6, 3e-7, 1e-8, 1e-10, 1e-12, 1e-13, 1e-15, 0.0])
@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_round_trip_near_gimbal_lock(delta, sign):
    rng = np.random.default_rng(int(delta * 1e15) % 1000)
    for _ in range(50):
        ux = sign * (np.pi / 2 - delta)
        uy, uz = rng.uniform(-np.pi, np.pi, 2)
        R = A.zxy_rotation([ux, uy, uz])
        up = A.zxy_angles(R)
        assert np.abs(A.zxy_rotation(up) - R).max() <= 1e-9
        assert abs(up[0] - ux) <= 1e-7  # elevation well defined even at the lock


def test_exact_lock_uses_documented_convention():
    up = A.zxy_angles(A.rot_x(np.pi / 2) @ A.rot_y(0.3))
    np.testing.assert_allclose(up, [np.pi / 2, 0.3, 0.0], atol=1e-12)
    # arm straight down at exact lock: only u'_y + u'_z is defined; u'_z = 0 by convention
    R = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
    assert A.zxy_angles(R)[2] == 0.0


def test_angle_round_trip_away_from_lock():
    rng = np.random.default_rng(3)
    for _ in range(500):
        up = np.array([rng.uniform(-1.5, 1.5), rng.uniform(-3.1, 3.1), rng.uniform(-3.1, 3.1)])
        np.testing.assert_allclose(A.zxy_angles(A.zxy_matrix_eq15(up)), up, atol=1e-12)


@pytest.mark.parametrize("urdf", URDFS)
def test_urdf_shoulder_chain_is_rx_ry_rz(urdf):
    """Pinocchio on the human models: UpperArm in Shoulder = Rx(u_x) Ry(u_y) Rz(u_z), eq. 13."""
    m = pin.buildModelFromUrdf(urdf, pin.JointModelFreeFlyer())
    d = m.createData()
    rng = np.random.default_rng(7)
    q = pin.randomConfiguration(m, -np.ones(m.nq), np.ones(m.nq))
    q[3:7] = pin.Quaternion(pin.SE3.Random().rotation).coeffs()
    for side, S in (("right", "Right"), ("left", "Left")):
        u = rng.uniform(-1.5, 1.5, 3)
        for name, v in zip((f"j{S}Shoulder_rotx", f"j{S}Shoulder_roty", f"j{S}Shoulder_rotz"), u):
            q[m.joints[m.getJointId(name)].idx_q] = v
        pin.framesForwardKinematics(m, d, q)
        R_sh = d.oMf[m.getBodyId(f"{S}Shoulder")].rotation
        R_ua = d.oMf[m.getBodyId(f"{S}UpperArm")].rotation
        np.testing.assert_allclose(R_sh.T @ R_ua, A.urdf_shoulder_rotation(u), atol=1e-12)


def test_elevation_angle_postures():
    """beta = 0 arm lowered, 90 deg horizontal (abducted or flexed), 180 deg overhead."""
    # right arm: T-pose (q = 0) is horizontal, rotx = +pi/2 lowers it, -pi/2 raises it
    assert A.elevation_angle(A.zxy_from_urdf([0, 0, 0]), "right") == pytest.approx(np.pi / 2, abs=1e-12)
    assert A.elevation_angle(A.zxy_from_urdf([np.pi / 2, 0, 0]), "right") == pytest.approx(0.0, abs=1e-9)
    assert A.elevation_angle(A.zxy_from_urdf([-np.pi / 2, 0, 0]), "right") == pytest.approx(np.pi, abs=1e-9)
    assert A.elevation_angle(A.zxy_from_urdf([0, 0, np.pi / 2]), "right") == pytest.approx(np.pi / 2, abs=1e-12)
    assert A.elevation_angle(A.zxy_from_urdf([-np.pi / 2, 0, 0]), "left") == pytest.approx(0.0, abs=1e-9)
    # 30 deg above horizontal in the sagittal plane, with an axial rotation: beta = 120 deg
    R = A.rot_z(np.pi / 2) @ A.rot_x(-np.pi / 6) @ A.rot_y(0.4)
    up = A.zxy_angles(R)
    assert A.elevation_angle(up, "right") == pytest.approx(np.deg2rad(120), abs=1e-12)
    # beta is the angle between the arm and the shoulder's downward vertical (independent check)
    for R in _random_rotations(100, seed=5):
        up = A.zxy_angles(R)
        for side, axis in (("right", [0, -1, 0]), ("left", [0, 1, 0])):
            d = R @ np.array(axis, float)
            assert A.elevation_angle(up, side) == pytest.approx(np.arccos(-d[2]), abs=1e-7)
            np.testing.assert_allclose(A.arm_direction(up, side), d, atol=1e-12)


def test_elevation_direction_is_perpendicular_and_raises_the_arm():
    for R in _random_rotations(100, seed=9):
        up = A.zxy_angles(R)
        e = A.elevation_direction(up)
        for side in ("right", "left"):
            d = A.arm_direction(up, side)
            assert abs(e @ d) < 1e-12 and abs(np.linalg.norm(e) - 1) < 1e-12
            # in the vertical plane of d: e, d and z are coplanar
            assert abs(np.linalg.det(np.column_stack([e, d, [0, 0, 1]]))) < 1e-9
            # finite-difference check: moving along e increases beta
            b0 = np.arccos(-d[2])
            d2 = d + 1e-6 * e
            assert np.arccos(-d2[2] / np.linalg.norm(d2)) > b0 or b0 > np.pi - 1e-5


def test_bad_input_names_the_field():
    with pytest.raises(StateError, match="u:"):
        A.urdf_shoulder_rotation([0.0, np.nan, 0.0])
    with pytest.raises(StateError, match="R:.*rotation"):
        A.zxy_angles(np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(StateError, match="side"):
        A.elevation_angle([0, 0, 0], "middle")
