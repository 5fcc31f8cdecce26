# W-EXOS command computed by wexos_assistance (seed 001 §4.5.2.4, eq. 4.9-4.11).

uint8 MODE_OFF=0                         # zero torque
uint8 MODE_TRANSPARENT=1                 # middle layer only: g(q) + tau_f + tau_r
uint8 MODE_ASSIST=2                      # middle layer + proportional assistance on J1, J2
uint8 MODE_POSITION=3                    # position control u = Kp e + Kv e_dot (tests)

std_msgs/Header header
uint8 mode
float64[3] joint_torque                  # N m, total commanded joint torque (after safety limits)
float64[3] assistive_torque              # N m, high-layer part tau_A (J3 always 0)
float64[3] motor_torque                  # N m at the motor shafts
float64[3] motor_current                 # A
float64 e_j1                             # deg, heading error to the target in the game plane
float64 e_j2                             # game units, vertical distance target - aircraft
string[] faults                          # active safety faults, e.g. "J2_upper_limit", "stale_joint_state"
