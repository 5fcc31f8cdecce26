# Joint effort of one frame (seed 003 §V, eq. 18-19): Euclidean norms of joint-torque vectors.

std_msgs/Header header
float64 whole_body                       # N m, ||tau|| over all joints
string[] area_names                      # torso, left_arm, right_arm, left_leg, right_leg
float64[] area_effort                    # N m, ||tau|| over the joints of each area
string[] group_names                     # sensor groups of the eq. 17 tuning metric (accelerometers, shoes, exo, ...)
float64[] relative_error                 # eq. 17: ||meas - estim|| / ||meas|| per group (dimensionless)
