# Estimated joint torques with their posterior variances (seed 003 eq. 8: tau = S^T f).
# Published by torque_estimator (also as sensor_msgs/JointState effort).

std_msgs/Header header                   # stamp of the estimated frame (the human state's stamp)
string[] joint_names
float64[] torque                         # N m, about each joint axis (positive along the axis)
float64[] variance                       # (N m)^2, posterior variance of each torque
string[] body_area                       # per joint: torso, left_arm, right_arm, left_leg, right_leg
string mode                              # "sot" (task 1 + task 2) or "task2"
string session                           # "NE" or "WE" (seed 003 eq. 11-12)
