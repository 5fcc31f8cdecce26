"""W-EXOS transmission (seed 001 §4.4.2.1 eq. 4.1-4.5, §4.4.2.2)."""
import numpy as np
import pytest

from exo_control.errors import WexosParameterError
from exo_control.wexos.transmission import Transmission

T = Transmission()


def test_k_m_matches_printed_eq_4_1():
    k1, k2, t1, t2, t3 = 14.0, 6.6, 8.6, 5.3, 1.0
    printed = np.array([[1 / (k1 * t1), 0, 0], [0, 1 / (2 * k2 * t2), 1 / (2 * k2 * t2 * t3)],
                        [0, 1 / (2 * k2 * t2), -1 / (2 * k2 * t2 * t3)]])
    assert np.allclose(T.k_m, printed)


def test_direction_motor_to_joint():
    # one full J1 revolution needs k1 * tau1 = 120.4 motor-1 revolutions
    assert T.motor_from_joint_angles([2 * np.pi, 0, 0])[0] == pytest.approx(2 * np.pi * 14 * 8.6)
    # concordant motors 2, 3 -> J2 only; discordant -> J3 only (Fig. 4.5)
    assert np.allclose(T.joint_from_motor_angles([0, 1, 1])[[0, 2]], 0)
    assert np.allclose(T.joint_from_motor_angles([0, 1, -1])[[0, 1]], 0)
    q = np.array([0.3, -0.2, 0.5])
    assert np.allclose(T.joint_from_motor_angles(T.motor_from_joint_angles(q)), q)


def test_torque_power_balance_and_currents():
    tau = np.array([1.0, 0.5, -0.3])
    qd = np.array([0.2, -0.4, 0.7])
    tm = T.motor_from_joint_torques(tau)
    assert tau @ qd == pytest.approx(tm @ T.motor_from_joint_angles(qd))
    assert np.allclose(T.joint_from_motor_torques(tm), tau)
    assert np.allclose(T.motor_torques_from_currents(T.currents_from_motor_torques(tm)), tm)


def test_continuous_torque_capacity_seed_numbers():
    cap = T.joint_torque_capacity()
    assert cap[0] == pytest.approx(0.053 * 14 * 8.6) and round(cap[0], 2) == 6.38
    assert cap[1] == pytest.approx(2 * 0.032 * 6.6 * 5.3) and round(cap[1], 2) == 2.24
    assert cap[2] == pytest.approx(2.23872)


def test_bad_ratio_named():
    with pytest.raises(WexosParameterError, match="tau2"):
        Transmission(tau2=0.0)
