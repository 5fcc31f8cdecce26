# One synchronized frame of the inertial suit: every IMU sampled at the same instant.
# Published by xsens_ingest (and sim_human in direct mode), consumed by human_state and
# torque_estimator. N sensors; names once; values as flat arrays, sensor k at [4k:4k+4] or
# [3k:3k+3] (flat arrays: rclpy and rosbags (de)serialize them ~40x faster than 17 nested
# sensor_msgs/Imu; the measurement is in benchmarks/bench_codec.py).
# Every value is expressed in the SENSOR frame of sensor k:
#   orientation          sensor frame in the world (z up), unit quaternion x, y, z, w
#   angular_velocity     rad/s, sensor frame
#   linear_acceleration  PROPER acceleration in m/s^2, sensor frame: R^T (p_ddot - g);
#                        reads +9.81 along the sensor's up axis at rest.
# No covariances travel with the frame: the estimator weights the accelerometers with its
# `accelerometer_cov` parameter.

std_msgs/Header header            # stamp of the frame (MVN sample counter -> ROS time, see xsens_ingest)
uint32 sample_counter             # source sample counter (MVN sample counter, or simulation step)
string[] sensor_names             # e.g. "Pelvis_imu", one per sensor (N)
string[] link_names               # model link carrying each sensor, e.g. "Pelvis" (N)
float64[] orientation             # 4 N: x, y, z, w per sensor
float64[] angular_velocity        # 3 N, rad/s
float64[] linear_acceleration     # 3 N, m/s^2 (proper acceleration)
