# W-EXOS wrist exoskeleton state (seed 001 Ch. 4). Joints J1 (PS axis), J2 (RUD axis rotated
# gamma1 = 10 deg about x), J3 (FE axis rotated gamma2 = 15 deg about y').

std_msgs/Header header
float64[3] joint_position                # rad, J1..J3
float64[3] joint_velocity                # rad/s
float64[3] motor_position                # rad, motor shafts (before the gearboxes)
float64[3] wrist_angles                  # rad, [PS, RUD, FE] of the wrist (forward kinematics)
float64 grasp_force                      # N, handle grip force sensor
