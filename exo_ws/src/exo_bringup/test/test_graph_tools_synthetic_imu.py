"""The demo's synthetic IMU motion: the analytic readings against finite differences and the rest case."""
import numpy as np
import pytest

from exo_bringup.graph_tools.synthetic_imu import GRAVITY, SUIT_LINKS, synthetic_imu_sample


def yaw_of(q):
    return 2.0 * np.arctan2(q[:, 2], q[:, 3])


def test_at_rest_reads_plus_g_along_sensor_z():
    s = synthetic_imu_sample(1.234, yaw_amplitude_rad=0.0, bob_amplitude_m=0.0)
    assert s.proper_acceleration.shape == (17, 3)
    np.testing.assert_array_equal(s.proper_acceleration, np.tile([0.0, 0.0, 9.81], (17, 1)))
    np.testing.assert_array_equal(s.orientation, np.tile([0.0, 0.0, 0.0, 1.0], (17, 1)))
    np.testing.assert_array_equal(s.angular_velocity, np.zeros((17, 3)))


def test_readings_match_finite_differences_of_the_motion():
    f, amp, bob, t, h = 0.7, 0.4, 0.08, 0.9, 1e-4
    s = synthetic_imu_sample(t, frequency_hz=f, yaw_amplitude_rad=amp, bob_amplitude_m=bob)
    np.testing.assert_allclose(np.linalg.norm(s.orientation, axis=1), 1.0, atol=1e-15)
    # angular velocity: d(yaw)/dt of the orientation quaternion, about the sensor z axis
    before = synthetic_imu_sample(t - h, frequency_hz=f, yaw_amplitude_rad=amp, bob_amplitude_m=bob)
    after = synthetic_imu_sample(t + h, frequency_hz=f, yaw_amplitude_rad=amp, bob_amplitude_m=bob)
    yaw_rate = (yaw_of(after.orientation) - yaw_of(before.orientation)) / (2 * h)
    np.testing.assert_allclose(s.angular_velocity[:, 2], yaw_rate, rtol=1e-6, atol=1e-9)
    # proper acceleration: 9.81 + z_ddot, with z(t) = bob sin(w t + phi_k) differentiated numerically
    phi = 2 * np.pi * np.arange(17) / 17
    z = lambda tt: bob * np.sin(2 * np.pi * f * tt + phi)  # noqa: E731
    z_ddot = (z(t + h) - 2 * z(t) + z(t - h)) / h**2
    np.testing.assert_allclose(s.proper_acceleration[:, 2], GRAVITY + z_ddot, atol=1e-5)
    np.testing.assert_array_equal(s.proper_acceleration[:, :2], 0.0)


def test_suit_has_17_distinct_links_and_bad_count_raises():
    assert len(SUIT_LINKS) == 17 == len(set(SUIT_LINKS))
    with pytest.raises(ValueError, match="n_sensors must be >= 1"):
        synthetic_imu_sample(0.0, n_sensors=0)
