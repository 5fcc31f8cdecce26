"""Force arrows: link-frame and world-frame wrenches, application points, the threshold."""
from __future__ import annotations

import numpy as np
import pytest

from exo_estimation.model.human_model import HumanModel
from exo_viz.errors import StateError
from exo_viz.scene.forces import wrench_arrows
from exo_viz.scene.link_frames import LinkTree


@pytest.fixture(scope="module")
def poses():
    hm = HumanModel.from_urdf("exoSubject01")
    s = np.zeros(hm.n_joints)
    s[list(hm.joint_names).index("jRightShoulder_rotx")] = -1.2
    yaw = 0.4
    return LinkTree(hm).compute([0.2, 0.1, 1.0], [0, 0, np.sin(yaw / 2), np.cos(yaw / 2)], s, hm.joint_names)


def test_link_and_world_frames(poses):
    i = poses.index("RightUpperArm")
    R, o = poses.rotation[i], poses.position[i]
    f_link = np.array([0.0, 0.0, 40.0])
    pt = np.array([0.0, -0.18, 0.0])
    a = wrench_arrows(poses, ["RightUpperArm", "RightUpperArm", "Pelvis"],
                      [np.r_[f_link, 0, 0, 0], np.r_[R @ f_link, 1, 2, 3], np.r_[0.1, 0, 0, 0, 0, 0]],
                      ["link", "world", "link"], [pt, pt, np.zeros(3)], scale=0.01)
    assert a.links == ("RightUpperArm", "RightUpperArm")   # the 0.1 N force is below the threshold
    for k in range(2):
        np.testing.assert_allclose(a.start[k], o + R @ pt, atol=1e-12)
        np.testing.assert_allclose(a.end[k] - a.start[k], 0.01 * (R @ f_link), atol=1e-12)
        np.testing.assert_allclose(a.force[k], R @ f_link, atol=1e-12)


def test_unknown_link(poses):
    with pytest.raises(StateError, match="link_names"):
        wrench_arrows(poses, ["Tail"], [np.ones(6)], ["link"])
