# PAEXO passive exoskeleton support for one frame (seed 003 §II-E, §IV-A/B, Fig. 5-6).
# Published by paexo_injection; the estimator in WE mode takes `wrenches` as measurements.

std_msgs/Header header
float64 f_rsrf                           # N, right upper-arm support force magnitude (F_RSRF)
float64 f_rslf                           # N, left upper-arm support force magnitude (F_RSLF)
float64 f_rhf                            # N, hip-belt reaction force magnitude (F_RHF)
float64 beta_right                       # rad, right arm elevation angle used for the look-up
float64 beta_left                        # rad, left arm elevation angle used for the look-up
float64[3] u_prime_right                 # rad, ZXY angles [u'x, u'y, u'z] of the right shoulder (eq. 14-16)
float64[3] u_prime_left                  # rad, ZXY angles of the left shoulder
bool clamped                             # true when beta fell outside the force table (values clamped)
float64 support_level                    # dimensionless support setting (lever arm; 1 = nominal)
exo_msgs/LinkWrenches wrenches           # on RightUpperArm, LeftUpperArm, Pelvis (source "paexo")
