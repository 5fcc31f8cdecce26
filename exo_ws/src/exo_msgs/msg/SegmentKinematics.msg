# Segment (link) kinematics of the MVN body model for one frame, as streamed by Xsens MVN or
# computed by the simulation. S segments; names once; values as flat arrays, segment i at
# [3i:3i+3] or [4i:4i+4]. All quantities are in the WORLD frame (z up, origin at the MVN/lab origin):
#   position              segment origin, m
#   orientation           segment orientation (segment -> world), unit quaternion x, y, z, w
#   linear_velocity       velocity of the segment origin, m/s, world axes
#   angular_velocity      angular velocity, rad/s, world axes
#   linear_acceleration   classical (free, gravity NOT included) acceleration of the origin, m/s^2
#   angular_acceleration  angular acceleration, rad/s^2, world axes
# The velocity and acceleration arrays are empty when the source does not provide them (e.g. a
# pose-only stream); each is either empty or 3 S long.

std_msgs/Header header
uint32 sample_counter                    # source sample counter
string[] segment_names                   # MVN segment names, e.g. "Pelvis", "RightUpperArm" (S)
float64[] position                       # 3 S, m
float64[] orientation                    # 4 S, x, y, z, w
float64[] linear_velocity                # 3 S or empty, m/s
float64[] angular_velocity               # 3 S or empty, rad/s
float64[] linear_acceleration            # 3 S or empty, m/s^2
float64[] angular_acceleration           # 3 S or empty, rad/s^2
geometry_msgs/Point center_of_mass       # whole-body centre of mass, m, world (NaN if unknown)
