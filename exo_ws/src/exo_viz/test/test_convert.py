"""The markers: the directly written CDR decodes (rclpy and the Jazzy definition of rosbags) to the
same MarkerArray as the message builder; sphere markers carry the effort colours and values."""
from __future__ import annotations

import numpy as np
import pytest

from exo_bag.typestore import exo_typestore
from exo_estimation.model.human_model import HumanModel
from exo_viz import convert as V
from exo_viz.scene.effort import SphereStyle, joint_groups, spheres
from exo_viz.scene.forces import wrench_arrows
from exo_viz.scene.link_frames import LinkTree


@pytest.fixture(scope="module")
def parts():
    hm = HumanModel.from_urdf("exoSubject01")
    poses = LinkTree(hm).compute([0, 0, 1.0], [0, 0, 0, 1], np.zeros(hm.n_joints), hm.joint_names)
    groups = joint_groups(hm)
    sp = spheres(groups, np.linspace(0, 45, len(groups)), SphereStyle())
    sup = wrench_arrows(poses, ["RightUpperArm", "LeftUpperArm"], [np.r_[0, 0, 40.0, 0, 0, 0], np.r_[0, 0, 38.0, 0, 0, 0]],
                        ["link", "link"], [[0, -0.18, 0], [0, 0.18, 0]])
    ext = wrench_arrows(poses, ["LeftFoot"], [np.r_[1.0, 2.0, 300.0, 0, 0, 0]], ["world"], scale=0.001)
    target = {"position": np.array([0.3, -0.2, 1.9]), "radius": 0.05, "start_point": np.array([0.5, -0.2, 1.6]), "id": 4}
    return sp, sup, ext, target


def _same(a, b):
    assert len(a.markers) == len(b.markers)
    for x, y in zip(a.markers, b.markers):
        assert (x.ns, x.id, x.type, x.action, x.header.frame_id, x.text, x.frame_locked) == \
               (y.ns, y.id, y.type, y.action, y.header.frame_id, y.text, y.frame_locked)
        assert (x.header.stamp.sec, x.header.stamp.nanosec) == (y.header.stamp.sec, y.header.stamp.nanosec)
        for f in ("x", "y", "z"):
            assert getattr(x.pose.position, f) == getattr(y.pose.position, f)
            assert getattr(x.scale, f) == getattr(y.scale, f)
        for f in ("r", "g", "b", "a"):
            assert getattr(x.color, f) == pytest.approx(getattr(y.color, f), abs=1e-7)  # float32
        assert x.pose.orientation.w == y.pose.orientation.w
        assert [(p.x, p.y, p.z) for p in x.points] == [(p.x, p.y, p.z) for p in y.points]


def test_cdr_equals_the_message_builder(parts):
    from builtin_interfaces.msg import Time
    from rclpy.serialization import deserialize_message
    from visualization_msgs.msg import MarkerArray

    sp, sup, ext, target = parts
    stamp, st2 = Time(sec=7, nanosec=125), Time(sec=7, nanosec=100)
    ref = V.marker_array_to_msg(stamp, sp, sup, ext, target, spheres_stamp=st2)
    data = V.marker_array_cdr(V.marker_specs(stamp, sp, sup, ext, target, spheres_stamp=st2))
    _same(deserialize_message(data, MarkerArray), ref)
    _same(exo_typestore().deserialize_cdr(data, "visualization_msgs/msg/MarkerArray"), ref)
    kinds = [(m.ns, m.type) for m in ref.markers]
    assert kinds[0] == ("", V.SPHERE) and ref.markers[0].action == V.DELETEALL
    assert kinds.count(("effort", V.SPHERE)) == 22 and kinds.count(("support", V.ARROW)) == 2
    assert kinds.count(("external", V.ARROW)) == 1 and ("target", V.CYLINDER) in kinds
    # the rosbags kit builds the same message (bag tools)
    from exo_estimation.convert import rosbags_kit
    _same(V.marker_array_to_msg(stamp, sp, sup, ext, target, spheres_stamp=st2, kit=rosbags_kit(exo_typestore())), ref)


def test_sphere_markers_carry_the_effort(parts):
    from builtin_interfaces.msg import Time

    sp = parts[0]
    ref = V.marker_array_to_msg(Time(sec=1), sp)
    for k, m in enumerate(m for m in ref.markers if m.ns == "effort"):
        assert m.header.frame_id == sp.links[k] and m.frame_locked
        assert m.scale.x == pytest.approx(2 * sp.radius[k])
        assert (m.color.r, m.color.g) == pytest.approx(tuple(sp.rgb[k][:2]), abs=1e-7)
        assert m.text == f"{sp.names[k]} {sp.value[k]:.2f} N m"
