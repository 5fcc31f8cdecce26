# Floating-base state of the human model (seed 003 §II-B): q = (base pose, s), nu = (base twist, s_dot).
# Published by human_state, consumed by torque_estimator and paexo_injection.

std_msgs/Header header
string base_link                         # floating-base link, "Pelvis"
geometry_msgs/Pose base_pose             # base origin (m) and orientation in the world (z up)
geometry_msgs/Twist base_twist           # base velocity in BASE coordinates (Pinocchio LOCAL):
                                         #   linear = velocity of the base origin, m/s; angular, rad/s
geometry_msgs/Accel base_acceleration    # time derivative of base_twist (BASE coordinates), m/s^2, rad/s^2
string[] joint_names                     # model joint names (e.g. "jRightShoulder_rotx")
float64[] position                       # rad, one per joint name
float64[] velocity                       # rad/s
float64[] acceleration                   # rad/s^2
float64 filter_delay                     # s: delay of the acceleration filter (0 for zero-phase/offline)
