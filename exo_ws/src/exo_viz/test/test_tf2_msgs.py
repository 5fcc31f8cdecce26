"""The project's tf2_msgs is the standard type: the RIHS01 hashes rosidl computed when building it
equal those of ROS 2 Jazzy's definitions (rosbags' Jazzy store, independent of this build), and a
/tf message serialized by rclpy decodes with the Jazzy definition."""
from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
import pytest

from exo_bag.typestore import exo_typestore, message_definition


def _share(pkg: str) -> Path:
    for prefix in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep):
        p = Path(prefix) / "share" / pkg
        if (p / "package.xml").exists():
            return p
    pytest.fail(f"{pkg} is not installed (tools/setup.sh builds it)")


@pytest.mark.parametrize("name", ["TFMessage", "TF2Error"])
def test_type_hash_is_jazzys(name):
    built = json.loads((_share("tf2_msgs") / "msg" / f"{name}.json").read_text())
    ours = {h["type_name"]: h["hash_string"] for h in built["type_hashes"]}[f"tf2_msgs/msg/{name}"]
    _, jazzy = message_definition(exo_typestore(), f"tf2_msgs/msg/{name}")
    assert ours == jazzy


def test_tf_message_decodes_with_the_jazzy_definition():
    from rclpy.serialization import serialize_message

    from exo_estimation.model.human_model import HumanModel
    from exo_viz.convert import tf_message_to_msg
    from exo_viz.scene.link_frames import LinkTree

    hm = HumanModel.from_urdf("exoSubject01")
    poses = LinkTree(hm).compute([0.1, 0.2, 1.0], [0, 0, 0, 1], np.linspace(-0.5, 0.5, hm.n_joints), hm.joint_names,
                                 t=12.25)
    msg = tf_message_to_msg(poses)
    back = exo_typestore().deserialize_cdr(bytes(serialize_message(msg)), "tf2_msgs/msg/TFMessage")
    assert len(back.transforms) == len(poses.edges) == 57
    t = back.transforms[5]
    assert (t.header.frame_id, t.child_frame_id) == (poses.edges[5].parent, poses.edges[5].child)
    assert t.header.stamp.sec == 12 and t.header.stamp.nanosec == 250_000_000
    np.testing.assert_array_equal([t.transform.translation.x, t.transform.translation.y, t.transform.translation.z],
                                  poses.edge_translation[5])


def test_the_direct_encoder_gives_the_same_message():
    from rclpy.serialization import deserialize_message
    from tf2_msgs.msg import TFMessage

    from exo_estimation.model.human_model import HumanModel
    from exo_viz.convert import TfEncoder, tf_message_to_msg
    from exo_viz.scene.link_frames import LinkTree

    hm = HumanModel.from_urdf("exoSubject01")
    rng = np.random.default_rng(5)
    poses = LinkTree(hm).compute(rng.normal(size=3), [0.1, 0.2, 0.3, 0.927], rng.uniform(-1, 1, hm.n_joints),
                                 hm.joint_names, t=3.5)
    data = TfEncoder(poses.edges).encode(poses, 3, 500_000_000)
    ref = tf_message_to_msg(poses)
    for back in (deserialize_message(data, TFMessage), exo_typestore().deserialize_cdr(data, "tf2_msgs/msg/TFMessage")):
        assert len(back.transforms) == len(ref.transforms)
        for a, b in zip(back.transforms, ref.transforms):
            assert (a.header.frame_id, a.child_frame_id) == (b.header.frame_id, b.child_frame_id)
            assert (a.header.stamp.sec, a.header.stamp.nanosec) == (3, 500_000_000)
            for f in ("x", "y", "z"):
                assert getattr(a.transform.translation, f) == getattr(b.transform.translation, f)
            for f in ("x", "y", "z", "w"):
                assert getattr(a.transform.rotation, f) == getattr(b.transform.rotation, f)
