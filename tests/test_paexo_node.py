"""Cross-process test of the paexo_injection node (seed 003 §IV-B): forces equal the core's."""
import os
import subprocess
import time

import numpy as np
from exo_estimation import convert
import pytest
from graph_helpers import executable, human_state_msg, stop_process
from exo_estimation.model.resolve import project_urdf

URDF = str(project_urdf("exoSubject02"))

pytestmark = pytest.mark.graph


def test_paexo_injection_node_matches_core():
    import pinocchio as pin
    import rclpy
    from diagnostic_msgs.msg import DiagnosticArray
    from exo_msgs.msg import HumanState, PaexoForces
    from rclpy.qos import QoSProfile, ReliabilityPolicy

    from exo_control.nodes.paexo_injection import build_config, compute_frame
    from exo_control.paexo.kinematics import PAEXO_LINKS, required_joints

    model, cfg = build_config(URDF, support_level=0.8, force_variance=9.0)
    rng = np.random.default_rng(4)
    q = pin.neutral(model)
    q[:3] = [0.1, 0.2, 1.0]
    q[3:7] = pin.Quaternion(pin.utils.rpyToMatrix(0.05, -0.1, 0.7)).coeffs()
    q[7:] = rng.uniform(-0.6, 0.6, model.nq - 7)
    q[model.joints[model.getJointId("jRightShoulder_rotz")].idx_q] = 1.4

    proc = subprocess.Popen(
        [executable("exo_control", "paexo_injection"), "--ros-args", "-p", f"urdf_path:={URDF}",
         "-p", "support_level:=0.8", "-p", "force_variance:=9.0", "-p", "diagnostic_period_s:=0.0"],
        env=os.environ.copy(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    rclpy.init()
    node = rclpy.create_node("test_paexo_node")
    got, diags = [], []
    try:
        node.create_subscription(PaexoForces, "paexo/forces", got.append, 10)
        node.create_subscription(DiagnosticArray, "/diagnostics", diags.append, 10)
        # the node subscribes reliable (deep queue, as human_state publishes): a reliable publisher
        pub = node.create_publisher(HumanState, "human_state",
                                    QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE))
        good = human_state_msg(model, q, 7)
        bad = human_state_msg(model, q, 8)
        bad.position[bad.joint_names.index("jLeftShoulder_roty")] = float("nan")
        deadline = time.monotonic() + 20.0
        while time.monotonic() < deadline and not (got and any(
                s.values[0].value == "position[jLeftShoulder_roty]" for d in diags for s in d.status)):
            pub.publish(good)
            pub.publish(bad)
            rclpy.spin_once(node, timeout_sec=0.1)
            assert proc.poll() is None, proc.stdout.read()
        assert got, "no PaexoForces received"
        assert all(m.header.stamp.sec == 7 for m in got), "the NaN frame must not be published"
        errors = [s for d in diags for s in d.status if s.level == s.ERROR]
        assert errors and "jLeftShoulder_roty" in errors[0].message
        expected = compute_frame(model, model.createData(), cfg, required_joints(model, PAEXO_LINKS), good)
        m = got[0]
        assert m.f_rsrf == pytest.approx(expected.f_rsrf, abs=1e-12) and m.f_rsrf > 1.0
        assert (m.f_rslf, m.f_rhf) == (pytest.approx(expected.f_rslf, abs=1e-12), pytest.approx(expected.f_rhf, abs=1e-12))
        assert m.beta_right == pytest.approx(expected.beta_right, abs=1e-12)
        np.testing.assert_allclose(m.u_prime_left, expected.u_prime_left, atol=1e-12)
        names, W, frames = convert.link_wrench_arrays_from_msg(m.wrenches)
        points = convert.arr(m.wrenches.application_points, 3)
        C = convert.link_wrench_covariances_from_msg(m.wrenches)
        assert m.support_level == 0.8 and names == ("RightUpperArm", "LeftUpperArm", "Pelvis")
        for k, lf in enumerate(expected.links):
            assert frames[k] == "link"
            np.testing.assert_allclose(W[k], lf.wrench, atol=1e-12)
            np.testing.assert_allclose(points[k], lf.point)
            np.testing.assert_allclose(C[k], lf.covariance(9.0), atol=1e-12)
        # weightless device (device_mass 0): the three published wrenches have a zero net wrench
        # (force and moment, about any point); the belt carries the couple (torque != p x f)
        data = model.createData()
        pin.framesForwardKinematics(model, data, q)
        F, M = np.zeros(3), np.zeros(3)
        c = np.array([0.3, -1.0, 2.0])
        for name, w in zip(names, W):
            X = data.oMf[model.getFrameId(name)]
            f = X.rotation @ w[:3]
            F += f
            M += X.rotation @ w[3:] + np.cross(X.translation - c, f)
        np.testing.assert_allclose(F, 0.0, atol=1e-9)
        np.testing.assert_allclose(M, 0.0, atol=1e-9)
        p_b, f_b, t_b = points[2], W[2][:3], W[2][3:]
        assert np.linalg.norm(t_b - np.cross(p_b, f_b)) > 0.1
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
        stop_process(proc)
    assert proc.returncode in (0, -15), f"node exit code {proc.returncode}"
