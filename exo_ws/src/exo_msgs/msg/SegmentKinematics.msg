# Segment (link) kinematics of the MVN body model for one frame, as streamed by Xsens MVN or
# computed by the simulation. Arrays are parallel, one entry per segment.
# All quantities are in the WORLD frame (z up, origin at the MVN/lab origin):
#   poses[i].position        segment origin, m
#   poses[i].orientation     segment orientation (segment -> world), unit quaternion
#   twists[i].linear         velocity of the segment origin, m/s, world axes
#   twists[i].angular        angular velocity, rad/s, world axes
#   accelerations[i].linear  classical (free, gravity NOT included) acceleration of the origin, m/s^2
#   accelerations[i].angular angular acceleration, rad/s^2, world axes
# Arrays may be empty when the source does not provide them (e.g. a pose-only stream).

std_msgs/Header header
uint32 sample_counter                    # source sample counter
string[] segment_names                   # MVN segment names, e.g. "Pelvis", "RightUpperArm"
geometry_msgs/Pose[] poses
geometry_msgs/Twist[] twists
geometry_msgs/Accel[] accelerations
geometry_msgs/Point center_of_mass       # whole-body centre of mass, m, world (NaN if unknown)
