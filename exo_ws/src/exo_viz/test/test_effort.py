"""Effort spheres: joint grouping, effort norms, the green-to-red map (seed 003 Fig. 11) and the
NE reference of the change mode."""
from __future__ import annotations

import numpy as np
import pytest

from exo_estimation.model.human_model import HumanModel
from exo_runtime.parameters import ParameterError
from exo_viz.scene.effort import EffortMap, SphereStyle, green_to_red, joint_groups, spheres
from exo_viz.scene.reference import reference_from_series


@pytest.fixture(scope="module")
def hm():
    return HumanModel.from_urdf("exoSubject01")


def test_22_anatomical_joints_on_their_child_links(hm):
    groups = joint_groups(hm)
    names = [g.name for g in groups]
    assert len(groups) == 22
    assert sum(len(g.dofs) for g in groups) == hm.n_joints == 48
    sh = groups[names.index("jRightShoulder")]
    assert sh.dofs == ("jRightShoulder_rotx", "jRightShoulder_roty", "jRightShoulder_rotz")
    assert sh.link == "RightUpperArm" and sh.area == "right_arm"
    assert groups[names.index("jRightKnee")].link == "RightLowerLeg"
    assert groups[names.index("jL5S1")].link == "L5"


def test_effort_is_the_norm_of_the_joint_dofs(hm):
    em = EffortMap(joint_groups(hm))
    tau = np.zeros(hm.n_joints)
    names = list(hm.joint_names)
    tau[names.index("jRightShoulder_rotx")] = 3.0
    tau[names.index("jRightShoulder_rotz")] = -4.0
    tau[names.index("jRightElbow_roty")] = -2.0
    e = dict(zip(em.names, em.efforts(names[::-1], tau[::-1])))  # by name, any order
    assert e["jRightShoulder"] == pytest.approx(5.0)
    assert e["jRightElbow"] == pytest.approx(2.0)
    assert e["jLeftShoulder"] == 0.0


def test_colour_map_green_yellow_red():
    np.testing.assert_allclose(green_to_red(0.0), [0, 1, 0])
    np.testing.assert_allclose(green_to_red(0.5), [1, 1, 0])
    np.testing.assert_allclose(green_to_red(1.0), [1, 0, 0])
    np.testing.assert_allclose(green_to_red(7.0), [1, 0, 0])  # clipped
    c = np.linspace(0, 1, 50)
    rgb = green_to_red(c)
    assert np.all(np.diff(rgb[:, 0]) >= 0) and np.all(np.diff(rgb[:, 1]) <= 0)  # red rises, green falls


def test_effort_and_change_spheres(hm):
    groups = joint_groups(hm)
    G = len(groups)
    e = np.linspace(0, 60, G)
    st = SphereStyle("effort", effort_full_scale=40.0, radius_min=0.02, radius_max=0.06)
    sp = spheres(groups, e, st)
    assert sp.rgb.shape == (G, 3)
    # higher effort -> redder and bigger; full scale and above is pure red at max size
    assert np.all(np.diff(sp.radius) >= 0) and np.all(np.diff(sp.rgb[:, 1]) <= 0)
    np.testing.assert_allclose(sp.rgb[-1], [1, 0, 0])
    assert sp.radius[-1] == pytest.approx(0.06) and sp.radius[0] == pytest.approx(0.02)
    np.testing.assert_allclose(sp.rgb[0], [0, 1, 0])
    ref = e + np.where(np.arange(G) % 2 == 0, 10.0, -10.0)  # even joints: 10 N m less than NE
    ch = spheres(groups, e, SphereStyle("change", change_full_scale=10.0), reference=ref)
    np.testing.assert_allclose(ch.value, e - ref)
    np.testing.assert_allclose(ch.rgb[0::2], np.tile([0, 1, 0], (len(ch.rgb[0::2]), 1)), atol=1e-12)  # reduction: green
    np.testing.assert_allclose(ch.rgb[1::2], np.tile([1, 0, 0], (len(ch.rgb[1::2]), 1)), atol=1e-12)  # increase: red
    same = spheres(groups, e, SphereStyle("change"), reference=e)
    np.testing.assert_allclose(same.rgb, np.tile([1, 1, 0], (G, 1)))  # no change: yellow, smallest
    with pytest.raises(ParameterError, match="reference_bag"):
        spheres(groups, e, SphereStyle("change"))
    with pytest.raises(ParameterError, match="sphere_mode"):
        SphereStyle("bright")


def test_ne_reference_per_block(hm):
    em = EffortMap(joint_groups(hm))
    names = list(hm.joint_names)
    k = names.index("jRightShoulder_roty")
    g = em.names.index("jRightShoulder")
    stamps = np.arange(8) * 10**9
    tau = np.zeros((8, hm.n_joints))
    tau[:, k] = [99, 2, 4, 6, 8, 10, 99, 99]     # frames 0, 6, 7 are outside any block
    # status: idle at 0 s; block 1 (REACH) at 1 s; block 2 (HOLD) at 4 s; BREAK at 6 s
    ref = reference_from_series(em, stamps, names, tau, np.array([0, 1, 4, 6]) * 10**9, [0, 1, 2, 2],
                                [0, 2, 3, 4], ["NE"] * 4)
    assert ref.for_block(1)[g] == pytest.approx(4.0)      # mean |tau| of 2, 4, 6
    assert ref.for_block(2)[g] == pytest.approx(9.0)      # 8, 10
    assert ref.overall[g] == pytest.approx(6.0)           # all active frames
    assert ref.for_block(5)[g] == pytest.approx(6.0)      # a block NE did not have: the overall mean
