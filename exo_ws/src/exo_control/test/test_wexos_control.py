"""W-EXOS control layers and safety (seed 001 §4.5.2.4 eq. 4.8-4.11, §4.5.1 eq. 4.6)."""
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from exo_control.wexos.control import (MODE_ASSIST, MODE_OFF, MODE_POSITION, MODE_TRANSPARENT, AssistanceGains,
                                       FrictionCompensation, WexosController, assistive_torque)
from exo_control.wexos.safety import FAULT_STALE

C = WexosController()


def test_friction_law_eq_4_8():
    f = FrictionCompensation()
    # J1 below the 0.7 deg/s threshold: 0.3 N m/(deg/s); above: 0.7
    assert f.torque(np.radians([0.5, 0, 0]))[0] == pytest.approx(0.15)
    assert f.torque(np.radians([-2.0, 0, 0]))[0] == pytest.approx(-1.4)
    assert f.torque(np.radians([0, 20.0, -5.0]))[1:] == pytest.approx([0.2, -0.05])


def test_assistive_gains_and_saturation_at_2nm():
    g = AssistanceGains()
    assert assistive_torque(10.0, 5.0, g) == pytest.approx([0.16, 0.05, 0.0])
    assert assistive_torque(500.0, -900.0, g) == pytest.approx([2.0, -2.0, 0.0])
    assert assistive_torque(-125.0, 199.0, g) == pytest.approx([-2.0, 1.99, 0.0])


def test_modes_compose_layers_eq_4_11():
    q, qd = np.zeros(3), np.radians([5.0, 0, 0])
    tr = C.command(MODE_TRANSPARENT, q, qd).joint_torque
    asst = C.command(MODE_ASSIST, q, qd, e_j1_deg=20.0, e_j2=10.0)
    assert tr[0] == pytest.approx(0.7 * 5.0)
    assert asst.joint_torque == pytest.approx(tr + [0.32, 0.1, 0.0])
    assert asst.assistive_torque == pytest.approx([0.32, 0.1, 0.0])
    assert C.command(MODE_OFF, q, qd, 20.0, 10.0).joint_torque == pytest.approx(np.zeros(3))


def test_position_mode_restoring():
    out = C.command(MODE_POSITION, np.zeros(3), np.zeros(3), q_des=np.radians([1.0, 1.0, -1.0]))
    assert out.joint_torque[0] > 0 and out.joint_torque[1] > 0 and out.joint_torque[2] < 0


def test_stale_state_zero_torque_and_fault():
    for age in (0.5, None):
        out = C.command(MODE_ASSIST, np.zeros(3), np.zeros(3), 50.0, 10.0, state_age_s=age)
        assert np.all(out.joint_torque == 0) and FAULT_STALE in out.faults
    assert not C.command(MODE_ASSIST, np.zeros(3), np.zeros(3), 50.0, 10.0, state_age_s=0.05).faults


def test_range_limit_removes_outward_torque():
    hi = C.limits.ranges.upper
    out = C.command(MODE_ASSIST, [hi[0], 0, 0], np.zeros(3), e_j1_deg=50.0)   # pushes J1 further up
    assert out.joint_torque[0] == 0.0 and "J1_upper_limit" in out.faults
    back = C.command(MODE_ASSIST, [hi[0], 0, 0], np.zeros(3), e_j1_deg=-50.0)  # pulling back is kept
    assert back.joint_torque[0] == pytest.approx(-0.8)
    lo = C.limits.ranges.lower
    out = C.command(MODE_ASSIST, [0, lo[1], 0], np.zeros(3), e_j2=-100.0)
    assert out.joint_torque[1] == 0.0 and "J2_lower_limit" in out.faults


def test_nan_input_zero_torque():
    out = C.command(MODE_ASSIST, [np.nan, 0, 0], np.zeros(3), 10.0, 1.0)
    assert np.all(out.joint_torque == 0) and out.faults[0].startswith("bad_input")


finite = st.floats(-1e4, 1e4, allow_nan=False)


@settings(max_examples=300, deadline=None)
@given(mode=st.sampled_from([MODE_OFF, MODE_TRANSPARENT, MODE_ASSIST, MODE_POSITION]),
       q=st.lists(st.floats(-3.0, 3.0), min_size=3, max_size=3),
       qd=st.lists(finite, min_size=3, max_size=3), e1=finite, e2=finite,
       qdes=st.lists(st.floats(-3.0, 3.0), min_size=3, max_size=3))
def test_torque_and_motor_limits_never_exceeded(mode, q, qd, e1, e2, qdes):
    out = C.command(mode, q, qd, e1, e2, q_des=qdes)
    assert np.all(np.abs(out.joint_torque) <= np.array([6.38, 2.24, 2.24]) + 1e-9)
    assert np.all(np.abs(out.motor_torque) <= np.array([0.053, 0.032, 0.032]) * (1 + 1e-9))
    assert np.all(np.abs(out.assistive_torque) <= 2.0 + 1e-12)
