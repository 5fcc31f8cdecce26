"""Cross-process test of the exo_injection node (exo_model pam, sees): the published LinkWrenches
are the model's (docs/models/exo-interface.md), their net wrench on the human is the device's
weight at its centre of mass (equilibrium, recomputed here from the message alone), a bad state is
an ERROR diagnostic naming the field, an unknown model stops the node naming `exo_model`."""
import os
import subprocess
import time

import numpy as np
import pytest
from graph_helpers import executable, human_state_msg, stop_process

from exo_estimation import convert
from exo_estimation.model.resolve import project_urdf

URDF = str(project_urdf("exoSubject02"))

pytestmark = pytest.mark.graph


def _posture(model):
    import pinocchio as pin

    q = pin.neutral(model)
    q[:3] = [0.1, 0.2, 1.0]
    q[3:7] = pin.Quaternion(pin.utils.rpyToMatrix(0.05, -0.1, 0.7)).coeffs()
    for name, v in (("jRightShoulder_rotz", 1.2), ("jLeftShoulder_rotz", -1.0), ("jRightShoulder_rotx", 0.3),
                    ("jRightElbow_roty", 0.6), ("jLeftElbow_roty", -0.4), ("jT9T8_roty", 0.1)):
        q[model.joints[model.getJointId(name)].idx_q] = v
    return q


@pytest.mark.parametrize("exo_model, n_links, pressure", [("pam", 4, 500.0), ("sees", 5, None)])
def test_exo_injection_node_publishes_the_model(exo_model, n_links, pressure):
    import pinocchio as pin
    import rclpy
    from diagnostic_msgs.msg import DiagnosticArray
    from exo_msgs.msg import HumanState, LinkWrenches
    from rclpy.qos import QoSProfile, ReliabilityPolicy

    from exo_control.exo_model.injection import ExoInjectionCore
    from exo_estimation.model import HumanModel

    human = HumanModel.from_urdf(URDF)
    model = human.model
    overrides = {"pressure_kpa": pressure} if pressure else {}
    core = ExoInjectionCore(exo_model, human, overrides)
    q = _posture(model)
    args = [executable("exo_control", "exo_injection"), "--ros-args", "-p", f"exo_model:={exo_model}",
            "-p", f"urdf_path:={URDF}",
            "-p", "diagnostic_period_s:=0.0"]
    if pressure:
        args += ["-p", f"pressure_kpa:={pressure}"]
    proc = subprocess.Popen(args, env=os.environ.copy(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    rclpy.init()
    node = rclpy.create_node(f"test_exo_injection_{exo_model}")
    got, diags = [], []
    try:
        node.create_subscription(LinkWrenches, "exo/wrenches", got.append, 10)
        node.create_subscription(DiagnosticArray, "/diagnostics", diags.append, 10)
        pub = node.create_publisher(HumanState, "human_state", QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE))
        good, bad = human_state_msg(model, q, 7), human_state_msg(model, q, 8)
        bad.position[bad.joint_names.index("jRightShoulder_roty")] = float("nan")
        deadline = time.monotonic() + 30.0
        while time.monotonic() < deadline and not (got and diags):
            pub.publish(good)
            pub.publish(bad)
            rclpy.spin_once(node, timeout_sec=0.1)
            assert proc.poll() is None, proc.stdout.read()
        assert got, "no LinkWrenches received"
        assert all(m.header.stamp.sec == 7 for m in got), "the NaN frame must not be published"
        errors = [s for d in diags for s in d.status if s.level == s.ERROR]
        assert errors and errors[0].values[0].value == "position[jRightShoulder_roty]"
        m = got[0]
        names, W, frames = convert.link_wrench_arrays_from_msg(m)
        assert m.source == exo_model and len(names) == n_links and set(frames) == {"link"}
        expected = core.model.loads_at(q)
        assert names == expected.links
        np.testing.assert_allclose(W, expected.wrenches_link, atol=1e-9)
        np.testing.assert_allclose(convert.link_wrench_covariances_from_msg(m), expected.covariances, atol=1e-9)
        np.testing.assert_allclose(convert.arr(m.application_points, 3), expected.points, atol=1e-12)
        # equilibrium from the message alone: the net wrench on the human = the weight at the CoM
        data = model.createData()
        pin.framesForwardKinematics(model, data, q)
        o = expected.weight.com_world
        F, M = np.zeros(3), np.zeros(3)
        for name, w in zip(names, W):
            X = data.oMf[model.getFrameId(name)]
            f = X.rotation @ w[:3]
            F += f
            M += X.rotation @ w[3:] + np.cross(X.translation - o, f)
        assert expected.weight.mass > 0.5
        np.testing.assert_allclose(F, [0.0, 0.0, -9.81 * expected.weight.mass], atol=1e-6)
        np.testing.assert_allclose(M, 0.0, atol=1e-6)
        assert np.linalg.norm(W[:2, :3]) > 5.0, "the arms must be supported in this posture"
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
        stop_process(proc)
    assert proc.returncode in (0, -15), f"node exit code {proc.returncode}"


def test_exo_injection_unknown_model_stops_naming_the_parameter():
    out = subprocess.run([executable("exo_control", "exo_injection"), "--ros-args", "-p", "exo_model:=hal", "-p",
                          f"urdf_path:={URDF}"], env=os.environ.copy(), capture_output=True, text=True, timeout=60)
    assert out.returncode == 2
    assert "exo_model" in out.stderr and "pam" in out.stderr
