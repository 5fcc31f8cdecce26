"""The former nested definitions of the hot messages, as bags recorded before the flat messages
store them (their ``message_definition`` text): the layouts `convert` still reads (its
``*_from_msg`` readers of ImuFrame.imus, SegmentKinematics.poses/twists/accelerations,
LinkWrenches.wrenches and HumanState.base_pose). Tests build such bags from them."""

FORMER_DEFINITIONS = {
    "exo_msgs/msg/ImuFrame": "std_msgs/Header header\nuint32 sample_counter\nstring[] sensor_names\n"
                             "string[] link_names\nsensor_msgs/Imu[] imus\n",
    "exo_msgs/msg/SegmentKinematics": "std_msgs/Header header\nuint32 sample_counter\nstring[] segment_names\n"
                                      "geometry_msgs/Pose[] poses\ngeometry_msgs/Twist[] twists\n"
                                      "geometry_msgs/Accel[] accelerations\ngeometry_msgs/Point center_of_mass\n",
    "exo_msgs/msg/LinkWrench": "string link_name\nstring frame\ngeometry_msgs/Point application_point\n"
                               "geometry_msgs/Wrench wrench\nfloat64[36] covariance\n",
    "exo_msgs/msg/LinkWrenches": "std_msgs/Header header\nstring source\nexo_msgs/LinkWrench[] wrenches\n",
    "exo_msgs/msg/HumanState": "std_msgs/Header header\nstring base_link\ngeometry_msgs/Pose base_pose\n"
                               "geometry_msgs/Twist base_twist\ngeometry_msgs/Accel base_acceleration\n"
                               "string[] joint_names\nfloat64[] position\nfloat64[] velocity\nfloat64[] acceleration\n"
                               "float64 filter_delay\n",
}
