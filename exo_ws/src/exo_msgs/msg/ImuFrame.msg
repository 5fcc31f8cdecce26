# One synchronized frame of the inertial suit: every IMU sampled at the same instant.
# Published by xsens_ingest (and sim_human in direct mode), consumed by human_state and
# torque_estimator. Arrays are parallel: index k describes the same sensor everywhere.
#
# Each imus[k] is a standard sensor_msgs/Imu expressed in the SENSOR frame (frame_id = the
# sensor name, e.g. "RightUpperArm_imu"):
#   orientation          sensor frame in the world (z up), unit quaternion
#   angular_velocity     rad/s, sensor frame
#   linear_acceleration  PROPER acceleration in m/s^2, sensor frame: R^T (p_ddot - g);
#                        reads +9.81 along the sensor's up axis at rest.
# Covariances follow sensor_msgs/Imu (row-major 3x3, -1 in [0] = not provided).

std_msgs/Header header            # stamp of the frame (see README: MVN sample counter -> ROS time)
uint32 sample_counter             # source sample counter (MVN sample counter, or simulation step)
string[] sensor_names             # e.g. "Pelvis_imu", one per sensor
string[] link_names               # model link carrying each sensor, e.g. "Pelvis"
sensor_msgs/Imu[] imus            # one per sensor, see above
