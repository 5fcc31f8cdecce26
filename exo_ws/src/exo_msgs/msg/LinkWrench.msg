# An external wrench acting on one model link, measured or estimated.

string link_name                         # model link, e.g. "LeftFoot", "RightUpperArm"
string frame                             # "link": wrench in link axes about the link origin;
                                         # "world": world axes about the link origin
geometry_msgs/Point application_point    # m, link frame: point of application for pure forces
                                         # (informative; the wrench is always about the link origin)
geometry_msgs/Wrench wrench              # force N, torque N m
float64[36] covariance                   # row-major 6x6 covariance [force; torque], N^2 / (N m)^2; zeros if unknown
