# A set of named external wrenches for one instant: shoe wrenches (per foot and per sensor),
# exoskeleton support forces, or the estimator's external wrench estimates. K wrenches; one
# name and frame each; values as flat arrays, wrench k at [6k:6k+6], [3k:3k+3], [36k:36k+36].

std_msgs/Header header
string source                            # "shoes", "shoe_sensors", "paexo", "estimate", "ground_truth"
string[] link_names                      # model link of each wrench, e.g. "LeftFoot", "RightUpperArm" (K)
string[] frames                          # per wrench: "link" = link axes, "world" = world axes, both about
                                         # the link origin; or a sensor frame name (source "shoe_sensors")
float64[] wrenches                       # 6 K: force (N) x, y, z then torque (N m) x, y, z
float64[] application_points             # 3 K or empty, m, link frame: point of application of pure
                                         # forces (informative; the wrench is always about the origin)
float64[] covariances                    # 36 K or empty (unknown): row-major 6x6 [force; torque],
                                         # N^2 / (N m)^2
