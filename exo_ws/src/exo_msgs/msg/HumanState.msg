# Floating-base state of the human model (seed 003 §II-B): q = (base pose, s), nu = (base twist, s_dot).
# Published by human_state, consumed by torque_estimator, paexo_injection and game_targets. Flat
# arrays only (no nested geometry messages): rclpy builds and reads it in a few tens of microseconds.

std_msgs/Header header
string base_link                         # floating-base link, "Pelvis"
float64[3] base_position                 # m, base origin in the world (z up)
float64[4] base_orientation              # base orientation in the world, unit quaternion x, y, z, w
float64[6] base_twist                    # [linear; angular] base velocity in BASE coordinates (Pinocchio
                                         # LOCAL): velocity of the base origin m/s, angular velocity rad/s
float64[6] base_acceleration             # time derivative of base_twist (BASE coordinates), m/s^2, rad/s^2
string[] joint_names                     # model joint names (e.g. "jRightShoulder_rotx")
float64[] position                       # rad, one per joint name
float64[] velocity                       # rad/s
float64[] acceleration                   # rad/s^2
float64 filter_delay                     # s: delay of the acceleration filter (0 for zero-phase/offline)
