"""Link transforms against an independent evaluation of the URDF chain (origins and axes composed
by hand, no Pinocchio), and the published tree against the model's forward kinematics to 1e-9."""
from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest

from exo_estimation.model.human_model import HumanModel
from exo_viz.errors import StateError
from exo_viz.scene.link_frames import LinkTree, compose_world, quaternion_xyzw, quaternions_xyzw


@pytest.fixture(scope="module")
def hm():
    return HumanModel.from_urdf("exoSubject01")


def _rpy(r, p, y):
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    Ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    Rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def _axis_angle(axis, a):
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(a) * K + (1 - np.cos(a)) * K @ K


def _quat_to_R(q):
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def _by_hand(urdf_text, base_p, base_q, q_by_joint):
    """world_H_link of every link from the URDF text: parent * origin(xyz, rpy) * rot(axis, q)."""
    root = ET.fromstring(urdf_text)
    world = {"Pelvis": (_quat_to_R(base_q), np.asarray(base_p, float))}
    joints = root.findall("joint")
    while len(world) < len(joints) + 1:
        for j in joints:
            parent, child = j.find("parent").get("link"), j.find("child").get("link")
            if child in world or parent not in world:
                continue
            o = j.find("origin")
            xyz = np.array([float(v) for v in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()])
            rpy = [float(v) for v in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()]
            R0 = _rpy(*rpy)
            if j.get("type") in ("revolute", "continuous"):
                ax = j.find("axis")
                axis = [float(v) for v in (ax.get("xyz") if ax is not None else "1 0 0").split()]
                R0 = R0 @ _axis_angle(axis, q_by_joint.get(j.get("name"), 0.0))
            Rp, tp = world[parent]
            world[child] = (Rp @ R0, tp + Rp @ xyz)
    return world


def test_links_match_an_independent_urdf_evaluation(hm):
    rng = np.random.default_rng(3)
    tree = LinkTree(hm)
    for _ in range(3):
        s = rng.uniform(-0.6, 0.6, hm.n_joints)
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        p = rng.normal(size=3)
        poses = tree.compute(p, q, s, hm.joint_names)
        ref = _by_hand(hm.urdf_text, p, q, dict(zip(hm.joint_names, s)))
        assert set(ref) == set(poses.links)
        for k, link in enumerate(poses.links):
            R, t = ref[link]
            np.testing.assert_allclose(poses.position[k], t, atol=1e-9, err_msg=link)
            np.testing.assert_allclose(poses.rotation[k], R, atol=1e-9, err_msg=link)


def test_tree_composes_back_to_the_forward_kinematics(hm):
    tree = LinkTree(hm)
    rng = np.random.default_rng(7)
    s = rng.uniform(-1.0, 1.0, hm.n_joints)
    names = list(hm.joint_names)[::-1]  # any joint order, by name
    poses = tree.compute([0.1, -0.2, 0.95], [0.0, 0.0, np.sin(0.3), np.cos(0.3)], s[::-1], names)
    assert poses.edges[0].parent == "world" and poses.edges[0].child == "Pelvis"
    assert len(poses.edges) == len(poses.links)  # one edge per link: a tree rooted at world
    world = compose_world(poses)
    for k, link in enumerate(poses.links):
        R, t = world[link]
        assert np.max(np.abs(t - poses.position[k])) < 1e-9
        assert np.max(np.abs(R - poses.rotation[k])) < 1e-9
    assert np.all(poses.edge_quaternion[:, 3] >= 0)
    np.testing.assert_allclose(np.linalg.norm(poses.edge_quaternion, axis=1), 1.0, atol=1e-12)


def test_bad_states_name_the_field(hm):
    tree = LinkTree(hm)
    with pytest.raises(StateError, match="base_orientation"):
        tree.compute([0, 0, 1], [0, 0, 0, 0], np.zeros(hm.n_joints), hm.joint_names)
    with pytest.raises(StateError, match="joint_names"):
        tree.compute([0, 0, 1], [0, 0, 0, 1], [0.0], ["jNoSuchJoint"])
    with pytest.raises(StateError, match="position"):
        tree.compute([0, 0, 1], [0, 0, 0, 1], np.full(hm.n_joints, np.nan), hm.joint_names)


def test_quaternion_has_non_negative_w():
    R = _axis_angle([0, 0, 1], 3.0)
    q = quaternion_xyzw(R)
    assert q[3] >= 0
    np.testing.assert_allclose(_quat_to_R(q), R, atol=1e-12)


def test_vectorized_quaternions_near_every_branch():
    rng = np.random.default_rng(11)
    Rs = [_axis_angle(rng.normal(size=3), a) for a in (0.0, 1e-9, 0.7, np.pi - 1e-9, np.pi, 2.5)]
    Rs += [_axis_angle(ax, np.pi) for ax in ([1, 0, 0], [0, 1, 0], [0, 0, 1])]
    q = quaternions_xyzw(np.array(Rs))
    for R, qk in zip(Rs, q):
        np.testing.assert_allclose(_quat_to_R(qk), R, atol=1e-12)
        assert qk[3] >= 0
        np.testing.assert_allclose(np.abs(qk), np.abs(quaternion_xyzw(R)), atol=1e-12)
