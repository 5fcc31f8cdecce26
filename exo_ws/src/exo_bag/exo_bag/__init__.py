"""rosbag2 bags without ROS: typestore, writer, reader (MCAP, SQLite3, any rosbag2 writer), recovery, info.

    from exo_bag import BagReader, BagWriter, exo_typestore
    for m in BagReader(path).messages(["xsens/imu_frame"]):   # m.topic, m.timestamp (ns), m.data (CDR)
        frame = m.decode()                                      # rosbags object
    with BagWriter(out, custom_data=reader.custom_data) as w:
        w.write_message("joint_torques", stamp_ns, exo_typestore().types["exo_msgs/msg/JointTorques"](...))
"""
from .reader import BagMessage, BagReader  # noqa: F401
from .recover import recover_bag  # noqa: F401
from .typestore import exo_typestore  # noqa: F401
from .writer import BagWriter  # noqa: F401
