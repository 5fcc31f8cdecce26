"""The anthropometric 48-DoF URDF generator against the IIT reference models (optional data), Winter's table
(values typed here from Winter 2009 Table 4.1, not imported), solid-body formulas and seed
000's shoulder gravity torque (§1.1.2 eq. 1.8: 10.01 / 16.45 / 22.90 N m, 1.70 m / 70 kg)."""
import math
import os
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin
import pytest

from exo_estimation.errors import ModelError
from exo_estimation.model import HumanModel
from exo_estimation.model.anthropometric import (box_inertia, body_spec, cylinder_inertia,
                                                 generate_human_model, generate_urdf,
                                                 sphere_inertia, write_urdf)
from exo_estimation import optional_data

_IIT = optional_data.human_models_dir()
REF01 = os.path.join(str(_IIT), "humanSubject01_48dof.urdf") if _IIT else ""
G = 9.81
SHOE_FRAMES = {f"{f}_{s}_ft" for f in ("LeftFoot", "RightFoot") for s in ("front", "rear")}


@pytest.fixture(scope="module")
def ref():
    return HumanModel.from_urdf(REF01)


@pytest.fixture(scope="module")
def gen170():
    return generate_human_model(1.70, 70.0)


def _link_mass(h, link):
    return h.model.inertias[h.link_joint_id(link)].mass


# ------------------------------------------------------------------ structure = reference
@pytest.mark.iit_models
def test_joint_names_order_axes_limits_equal_reference(ref, gen170):
    assert gen170.n_joints == 48 and gen170.nv == 54
    assert gen170.joint_names == ref.joint_names
    for i in range(2, ref.model.njoints):
        assert gen170.model.joints[i].shortname() == ref.model.joints[i].shortname(), ref.model.names[i]
    np.testing.assert_allclose(gen170.joint_lower_limits(), ref.joint_lower_limits(), atol=1e-12)
    np.testing.assert_allclose(gen170.joint_upper_limits(), ref.joint_upper_limits(), atol=1e-12)


@pytest.mark.iit_models
def test_links_frames_and_imus_equal_reference(ref, gen170):
    assert set(gen170.link_names) - set(ref.link_names) == {"LeftFootSole", "RightFootSole"} | SHOE_FRAMES
    assert set(ref.link_names) <= set(gen170.link_names)
    assert len(gen170.imus) == 17
    assert sorted(i.link for i in gen170.imus) == sorted(i.link for i in ref.imus)
    root = ET.fromstring(generate_urdf(1.7, 70.0))
    sensors = [(s.get("name"), s.get("type")) for s in root.iter("sensor")]
    assert len(sensors) == 34 and {t for _, t in sensors} == {"accelerometer", "gyroscope"}
    # massless intermediate links exactly as in the reference
    ref_massless = {l.get("name") for l in ET.parse(REF01).getroot().findall("link")
                    if float(l.find("inertial/mass").get("value")) == 0.0}
    gen_massless = {l.get("name") for l in root.findall("link") if float(l.find("inertial/mass").get("value")) == 0.0}
    assert gen_massless - ref_massless == {"LeftFootSole", "RightFootSole", "LeftHandCOM", "RightHandCOM"} | SHOE_FRAMES
    assert ref_massless <= gen_massless


def test_sole_and_hand_frames_merged_into_their_bodies(gen170):
    for side in ("Left", "Right"):
        assert gen170.link_joint_id(side + "FootSole") == gen170.link_joint_id(side + "Foot")
        assert gen170.link_joint_id(side + "HandCOM") == gen170.link_joint_id(side + "Hand")
        # hand CoM frame at the hand CoM
        np.testing.assert_allclose(gen170.joint_H_link(side + "HandCOM").translation,
                                   gen170.model.inertias[gen170.link_joint_id(side + "Hand")].lever, atol=1e-15)


def test_standing_height_and_sole_plane(gen170):
    """T-pose: sole below the ankle at Winter's 0.039 H, head top at H (Winter heights sum)."""
    m, d = gen170.model, gen170.create_data()
    pin.framesForwardKinematics(m, d, pin.neutral(m))
    z = lambda link: d.oMf[gen170.link_frame_id(link)].translation[2]  # noqa: E731
    sole = z("LeftFootSole")
    assert z("RightFootSole") == pytest.approx(sole, abs=1e-12)
    assert z("LeftFoot") - sole == pytest.approx(0.039 * 1.70, abs=1e-12)
    head_top = z("Head") + 0.130 * 1.70                      # sphere diameter 0.130 H
    assert head_top - sole == pytest.approx(1.70, abs=1e-9)
    assert z("Pelvis") - sole == pytest.approx(0.530 * 1.70, abs=1e-9)  # hip height
    assert z("RightUpperArm") - sole == pytest.approx(0.818 * 1.70, abs=1e-9)  # shoulder height


def test_shoe_sensor_frames_under_forefoot_and_heel():
    """The four shoe F/T frames: in the shoe sole 0.02 m below the foot's sole plane, front under
    the forefoot, rear under the heel, axes of the foot; ShoeGeometry.from_model reads them and,
    for a 1.68 m subject, they are within 1 cm of the ingestion's default table (IIT feet)."""
    from exo_estimation.ingest.shoes import DEFAULT_XYZ, ShoeGeometry

    gen = generate_human_model(1.68, 62.2)
    geo = ShoeGeometry.from_model(gen)
    assert geo is not None and len(geo.poses) == 4
    sole = gen.joint_H_link("LeftFootSole").translation[2] - gen.joint_H_link("LeftFoot").translation[2]
    for (foot, sensor), pose in geo.poses.items():
        np.testing.assert_allclose(pose.R, np.eye(3), atol=1e-15)
        assert pose.p[2] == pytest.approx(sole - 0.02, abs=1e-12)
        assert pose.p[1] == 0.0
        np.testing.assert_allclose(pose.p, DEFAULT_XYZ[sensor], atol=0.01)
    assert geo.pose("LeftFoot", "front").p[0] > 0.05 > 0.0 > geo.pose("LeftFoot", "rear").p[0]
    assert ShoeGeometry.from_model(pin.buildSampleModelHumanoid()) is None


# ------------------------------------------------------------------ masses and inertias
@pytest.mark.parametrize("h,m", [(1.70, 70.0), (1.0, 20.0), (2.5, 200.0), (1.83, 91.3)])
def test_total_mass_exact(h, m):
    assert generate_human_model(h, m).total_mass == pytest.approx(m, rel=1e-14)


WINTER_FRACTIONS = {  # Winter 2009 Table 4.1 (segment mass / body mass)
    ("RightHand",): 0.006, ("LeftHand",): 0.006, ("RightForeArm",): 0.016, ("LeftForeArm",): 0.016,
    ("RightUpperArm",): 0.028, ("LeftUpperArm",): 0.028, ("RightFoot", "RightToe"): 0.0145,
    ("LeftFoot", "LeftToe"): 0.0145, ("RightLowerLeg",): 0.0465, ("LeftLowerLeg",): 0.0465,
    ("RightUpperLeg",): 0.100, ("LeftUpperLeg",): 0.100, ("Neck", "Head"): 0.081,
    ("T12", "T8", "RightShoulder", "LeftShoulder"): 0.216, ("L5", "L3"): 0.139, ("Pelvis",): 0.142,
}


def test_segment_mass_fractions_match_winter(gen170):
    assert sum(WINTER_FRACTIONS.values()) == pytest.approx(1.0, abs=1e-12)
    for links, frac in WINTER_FRACTIONS.items():
        assert sum(_link_mass(gen170, l) for l in links) / 70.0 == pytest.approx(frac, rel=1e-12), links


def test_solid_inertia_formulas():
    np.testing.assert_allclose(box_inertia(2.0, (1.0, 2.0, 3.0)), [13 / 6, 10 / 6, 5 / 6])
    np.testing.assert_allclose(cylinder_inertia(3.0, 0.1, 0.5, "y"),
                               [3 * (0.03 + 0.25) / 12, 0.015, 3 * (0.03 + 0.25) / 12])
    np.testing.assert_allclose(sphere_inertia(5.0, 0.2), [0.08] * 3)


def _geometry(urdf, link):
    el = next(l for l in ET.fromstring(urdf).findall("link") if l.get("name") == link)
    g = el.find("collision/geometry")[0]
    return g.tag, {k: [float(x) for x in v.split()] for k, v in g.attrib.items()}


@pytest.mark.parametrize("link", ["RightUpperArm", "LeftUpperLeg", "Pelvis", "RightHand", "Head", "Neck"])
def test_model_inertia_is_the_homogeneous_solid_of_its_urdf_shape(link):
    """Pinocchio's rotational inertia about the CoM vs the analytic formula of the URDF shape."""
    urdf = generate_urdf(1.7, 70.0)
    h = HumanModel.from_urdf_string(urdf)
    inertia = h.model.inertias[h.link_joint_id(link)]
    m = inertia.mass
    kind, a = _geometry(urdf, link)
    if kind == "box":
        x, y, z = a["size"]
        expect = np.diag([y * y + z * z, x * x + z * z, x * x + y * y]) * m / 12
    elif kind == "cylinder":
        r, L = a["radius"][0], a["length"][0]
        perp, ax = m * (3 * r * r + L * L) / 12, m * r * r / 2
        expect = np.diag([perp, ax, perp]) if link.endswith(("Arm", "Hand")) else np.diag([perp, perp, ax])
    else:
        expect = np.eye(3) * 0.4 * m * a["radius"][0] ** 2
    np.testing.assert_allclose(inertia.inertia, expect, rtol=1e-12, atol=1e-15)


def test_limb_radius_from_winter_density(gen170):
    """Cylinder volume x Winter density = Winter mass (upper arm 1.07, thigh 1.05 g/cm^3)."""
    spec = body_spec(1.70, 70.0)
    for link, rho, frac in (("RightUpperArm", 1070.0, 0.028), ("LeftUpperLeg", 1050.0, 0.100)):
        r, L = spec.links[link].shape.size
        assert rho * math.pi * r * r * L == pytest.approx(frac * 70.0, rel=1e-12)


# ------------------------------------------------------------------ round trip through a file
def test_write_read_same_pinocchio_model(tmp_path):
    lengths = {"UpperArm": 0.33, "Foot": 0.27}
    path = write_urdf(tmp_path / "subject.urdf", 1.77, 81.0, segment_lengths=lengths, name="s1")
    back = HumanModel.from_urdf(path)
    direct = generate_human_model(1.77, 81.0, segment_lengths=lengths)
    spec = body_spec(1.77, 81.0, lengths)
    a, b = back.model, direct.model
    assert a.names.tolist() == b.names.tolist() and a.nq == b.nq
    for i in range(a.njoints):
        assert a.inertias[i].isApprox(b.inertias[i], 1e-14)
        assert a.jointPlacements[i].isApprox(b.jointPlacements[i], 1e-14)
    assert [f.name for f in a.frames] == [f.name for f in b.frames]
    for fa, fb in zip(a.frames, b.frames):
        assert fa.parentJoint == fb.parentJoint and fa.placement.isApprox(fb.placement, 1e-14)
    for ia, ib in zip(back.imus, direct.imus):
        assert ia.name == ib.name and ia.link_H_sensor.isApprox(ib.link_H_sensor, 1e-12)
    for name, ls in spec.links.items():
        assert _link_mass(back, name) == pytest.approx(ls.mass, rel=1e-14), name
    # the given lengths are used
    elbow = a.jointPlacements[a.getJointId("jRightElbow_roty")].translation
    np.testing.assert_allclose(elbow, [0.0, -0.33, 0.0], atol=1e-15)
    assert back.total_mass == pytest.approx(81.0, rel=1e-14)


def test_imus_on_the_segment_surface():
    urdf = generate_urdf(1.75, 75.0)
    h = HumanModel.from_urdf_string(urdf)
    spec = body_spec(1.75, 75.0)
    for imu in h.imus:
        p = imu.link_H_sensor.translation
        s = spec.links[imu.link].shape
        c = p - np.array(s.center)
        if s.kind == "sphere":
            assert np.linalg.norm(c) == pytest.approx(s.size[0], rel=1e-12), imu.name
        elif s.kind == "cylinder":
            k = "xyz".index(s.axis)
            radial = np.delete(c, k)
            assert np.linalg.norm(radial) == pytest.approx(s.size[0], rel=1e-12), imu.name
            assert abs(c[k]) <= s.size[1] / 2
        else:
            half = np.array(s.size) / 2
            assert np.all(np.abs(c) <= half + 1e-12), imu.name
            assert np.any(np.isclose(np.abs(c), half, rtol=1e-12)), imu.name
        # sensor z axis = outward normal: points away from the shape centre
        assert imu.link_H_sensor.rotation[:, 2] @ c > 0, imu.name


# ------------------------------------------------------------------ seed 000 shoulder torque
def _seed000_eq18(H, M, hand_kg):
    """Seed 000 eq. 1.8 at theta1 = 90 deg, theta2 = 0, Winter (Table 4.1, Fig. 4.1) typed here."""
    L1, L2, Lh = 0.186 * H, 0.146 * H, 0.108 * H
    m1, m2, m3 = 0.028 * M, 0.016 * M, 0.006 * M
    b1, b2, b3 = 0.436 * L1, 0.430 * L2, 0.506 * Lh
    return G * (m1 * b1 + m2 * (L1 + b2) + (m3 + hand_kg) * (L1 + L2 + b3))


def _shoulder_torque(h, hand_kg):
    """|tau| of the three right-shoulder joints, static, arm flexed 90 deg forward (rotz = 90 deg
    turns the T-pose arm from -y to +x), elbow extended, `hand_kg` point mass at RightHandCOM."""
    m = h.model.copy()
    fid = m.getFrameId("RightHandCOM")
    f = m.frames[fid]
    m.inertias[f.parentJoint] = m.inertias[f.parentJoint] + pin.Inertia(hand_kg, f.placement.translation, np.zeros((3, 3)))
    q = pin.neutral(m)
    q[7 + h.joint_indices(["jRightShoulder_rotz"])[0]] = math.pi / 2
    tau = pin.rnea(m, m.createData(), q, np.zeros(m.nv), np.zeros(m.nv))
    idx = 6 + h.joint_indices(["jRightShoulder_rotx", "jRightShoulder_roty", "jRightShoulder_rotz"])
    d = m.createData()
    pin.framesForwardKinematics(m, d, q)
    hand = d.oMf[fid].translation - d.oMf[m.getFrameId("RightUpperArm")].translation
    assert abs(hand[2]) < 1e-12 and hand[0] > 0.5   # the arm is horizontal, forward
    return float(np.linalg.norm(tau[idx]))


@pytest.mark.parametrize("hand_kg,seed", [(0.0, 10.01), (1.0, 16.45), (2.0, 22.90)])
def test_shoulder_gravity_torque_seed000(gen170, hand_kg, seed):
    tau = _shoulder_torque(gen170, hand_kg)
    assert tau == pytest.approx(seed, abs=0.006)          # the seed prints 2 decimals
    assert tau == pytest.approx(_seed000_eq18(1.70, 70.0, hand_kg), rel=1e-9)


# ------------------------------------------------------------------ subject 01 vs reference
@pytest.mark.iit_models
def test_subject01_lengths_and_masses_close_to_reference(ref):
    gen = generate_human_model(1.68, 62.2)
    span = lambda h, j: np.linalg.norm(h.model.jointPlacements[h.model.getJointId(j)].translation)  # noqa: E731
    # limb and spine lengths within 20 % (Winter's proportions vs the IIT subject's own)
    for j in ("jRightElbow_roty", "jRightWrist_rotx", "jRightKnee_roty", "jRightAnkle_rotx",
              "jT1C7_rotx", "jC1Head_rotx", "jL5S1_rotx", "jL4L3_rotx", "jL1T12_rotx"):
        assert span(gen, j) == pytest.approx(span(ref, j), rel=0.20), j
    trunk = lambda h: sum(span(h, j) for j in ("jL5S1_rotx", "jL4L3_rotx", "jL1T12_rotx", "jT9T8_rotx", "jT1C7_rotx"))  # noqa: E731
    assert trunk(gen) == pytest.approx(trunk(ref), rel=0.02)
    groups = {  # (links, relative tolerance)
        "trunk": (("Pelvis", "L5", "L3", "T12", "T8", "RightShoulder", "LeftShoulder"), 0.05),
        "right arm": (("RightUpperArm", "RightForeArm", "RightHand"), 0.15),
        "left leg": (("LeftUpperLeg", "LeftLowerLeg", "LeftFoot", "LeftToe"), 0.15),
        "right hand": (("RightHand",), 0.02),
        "right foot": (("RightFoot", "RightToe"), 0.05),
    }
    for gname, (links, tol) in groups.items():
        a = sum(_link_mass(ref, l) for l in links)
        b = sum(_link_mass(gen, l) for l in links)
        assert b == pytest.approx(a, rel=tol), gname
    # known difference: the IIT models give head + neck 4.8 % of the body mass, Winter 8.1 %
    hn_ref = (_link_mass(ref, "Neck") + _link_mass(ref, "Head")) / 62.2
    assert hn_ref == pytest.approx(0.048, abs=0.001)
    assert gen.total_mass == pytest.approx(ref.total_mass, abs=0.01)


# ------------------------------------------------------------------ bad input
@pytest.mark.parametrize("kwargs,word", [
    (dict(height_m=0.99, mass_kg=70), "height_m"), (dict(height_m=2.51, mass_kg=70), "height_m"),
    (dict(height_m=float("nan"), mass_kg=70), "height_m"), (dict(height_m="tall", mass_kg=70), "height_m"),
    (dict(height_m=1.7, mass_kg=19.9), "mass_kg"), (dict(height_m=1.7, mass_kg=201), "mass_kg"),
    (dict(height_m=1.7, mass_kg=70, segment_lengths={"UpperArm": -0.3}), "UpperArm"),
    (dict(height_m=1.7, mass_kg=70, segment_lengths={"UpperArm": 0.0}), "UpperArm"),
    (dict(height_m=1.7, mass_kg=70, segment_lengths={"Forearm": 0.25}), "Forearm"),
    (dict(height_m=1.7, mass_kg=70, segment_lengths={"Foot": float("inf")}), "Foot"),
    (dict(height_m=1.7, mass_kg=70, name="a<b"), "name"),
])
def test_bad_parameters_raise_model_error_naming_them(kwargs, word):
    with pytest.raises(ModelError, match=word):
        generate_urdf(**kwargs)


def test_write_to_bad_path_raises_model_error(tmp_path):
    with pytest.raises(ModelError, match="path"):
        write_urdf(tmp_path / "no" / "such" / "dir.urdf", 1.7, 70.0)
