"""MuJoCo truth vs Pinocchio inverse dynamics on the same prescribed motion.

Independent truth: MuJoCo's mj_inverse (simulation) against Pinocchio's RNEA with the same
external forces (feet, left-hand support, exo forces, the tool as a point mass -m (a_p - g)).
"""
import numpy as np
import pinocchio as pin
import pytest

from exo_sim_bridge.sim.mj_state import mj_force_to_pin, pin_to_mj
from exo_sim_bridge.sim.overhead_motion import BuiltinSequence, OverheadMotion
from exo_sim_bridge.sim.subject import EXO_LINKS, SimSubject
from exo_sim_bridge.sim.task_geometry import build_task_geometry
from exo_sim_bridge.sim.truth import FEET, AppliedLoads, TruthComputer

G = np.array([0.0, 0.0, -9.81])
EXO_F = np.array([[5.0, -3.0, 30.0], [-4.0, 2.0, 25.0], [1.0, 1.0, -55.0]])
EXO_P = np.array([[0.0, -0.18, 0.0], [0.0, 0.18, 0.0], [-0.09, 0.0, 0.06]])


@pytest.fixture(scope="module")
def sim():
    subject = SimSubject.from_urdf()
    geo = build_task_geometry(subject, start_angle_deg=45.0)
    motion = OverheadMotion(subject, geo, BuiltinSequence(geo, n_trials=1))
    frames = motion.run(50)  # the first 0.8 s: pause, then the fast reach
    return subject, geo, frames


def _rnea_with_loads(subject, geo, q, v, a, loads, truth):
    h = subject.human
    m = pin.Model(h.model)
    hand = h.link_frame_id("RightHand")
    tool_f = m.addFrame(pin.Frame("tool", m.frames[hand].parentJoint, hand,
                                  m.frames[hand].placement * pin.SE3(np.eye(3), subject.tool.com),
                                  pin.FrameType.OP_FRAME))
    d = m.createData()
    pin.forwardKinematics(m, d, q, v, a)
    pin.updateFramePlacements(m, d)
    fext = [pin.Force.Zero() for _ in range(m.njoints)]

    def add(link, F, M, p_world):
        jid = h.link_joint_id(link)
        fext[jid] += d.oMi[jid].actInv(pin.Force(F, M + np.cross(p_world, F)))

    def world(link, p):
        return d.oMf[h.link_frame_id(link)].act(p)

    add("LeftHand", loads.left_hand_force, np.zeros(3), world("LeftHand", loads.left_hand_point))
    for k, link in enumerate(EXO_LINKS):
        M = np.zeros(3) if loads.exo_moments is None else loads.exo_moments[k]
        add(link, loads.exo_forces[k], M, world(link, loads.exo_points[k]))
    for k, link in enumerate(FEET):
        add(link, truth.foot_wrenches_world[k, :3], truth.foot_wrenches_world[k, 3:],
            d.oMf[h.link_frame_id(link)].translation)
    a_tool = pin.getFrameClassicalAcceleration(m, d, tool_f, pin.LOCAL_WORLD_ALIGNED).linear
    add("RightHand", -subject.tool.mass * (a_tool - G), np.zeros(3), d.oMf[tool_f].translation)
    return pin.rnea(m, d, q, v, a, fext)


def test_mujoco_and_pinocchio_inverse_dynamics_agree_on_the_motion(sim):
    subject, geo, frames = sim
    tc = TruthComputer(subject)
    worst_rel, worst_base = 0.0, 0.0
    for f in frames[::7]:
        loads = AppliedLoads(np.array([2.0, -1.0, 15.0]), geo.left_hand_link_point, EXO_F, EXO_P)
        tr = tc.compute(f.q, f.v, f.a, loads)
        tau = _rnea_with_loads(subject, geo, f.q, f.v, f.a, loads, tr)
        worst_rel = max(worst_rel, np.abs(tau[6:] - tr.tau).max() / np.abs(tr.tau).max())
        worst_base = max(worst_base, np.abs(tau[:6]).max())
    print(f"MuJoCo vs Pinocchio joint torques: max relative difference {worst_rel:.2e}; "
          f"Pinocchio base residual with the feet split {worst_base:.2e} N")
    assert worst_rel < 1e-6
    # the split satisfies Pinocchio's floating-base rows too (1e-9 kg massless-link fill: < 1e-6 N)
    assert worst_base < 1e-5


def test_paexo_wrenches_mujoco_and_pinocchio_agree_and_the_device_is_balanced(sim):
    """WE: the PAEXO wrenches (arm forces, belt force + equilibrium couple, 1.8 kg on the belt)
    applied in MuJoCo (point and rotational Jacobians) and in Pinocchio's RNEA give the same
    torques; the device's net wrench is its weight at the belt, so the feet carry exactly that
    much more than without it (force and moment about the belt point)."""
    pytest.importorskip("exo_control.paexo.forces")
    from exo_sim_bridge.sim.exo_loads import paexo_source, unpack

    subject, geo, frames = sim
    exo = paexo_source(subject, device_mass=1.8)
    tc = TruthComputer(subject)
    worst_rel, worst_base, worst_bal, peak_couple = 0.0, 0.0, 0.0, 0.0
    for f in frames[::7]:
        F, P, M = unpack(exo(f.t, f.q))
        peak_couple = max(peak_couple, float(np.linalg.norm(M[2])))
        lh = np.array([2.0, -1.0, 15.0])
        loads = AppliedLoads(lh, geo.left_hand_link_point, F, P, M)
        tr = tc.compute(f.q, f.v, f.a, loads)
        tau = _rnea_with_loads(subject, geo, f.q, f.v, f.a, loads, tr)
        worst_rel = max(worst_rel, np.abs(tau[6:] - tr.tau).max() / np.abs(tr.tau).max())
        worst_base = max(worst_base, np.abs(tau[:6]).max())
        ne = tc.compute(f.q, f.v, f.a, AppliedLoads(lh, geo.left_hand_link_point))
        # feet (world, about the world origin) with the device minus without = minus its weight
        h = subject.human
        d = h.model.createData()
        pin.framesForwardKinematics(h.model, d, f.q)
        belt = d.oMf[h.link_frame_id("Pelvis")].act(P[2])

        def about_belt(t):
            w = np.zeros(6)
            for k, link in enumerate(FEET):
                o = d.oMf[h.link_frame_id(link)].translation
                w[:3] += t.foot_wrenches_world[k, :3]
                w[3:] += t.foot_wrenches_world[k, 3:] + np.cross(o - belt, t.foot_wrenches_world[k, :3])
            return w

        diff = about_belt(tr) - about_belt(ne)
        worst_bal = max(worst_bal, float(np.abs(diff - np.r_[-1.8 * G, np.zeros(3)]).max()))
    print(f"PAEXO: MuJoCo vs Pinocchio max relative difference {worst_rel:.2e}, base residual {worst_base:.2e}; "
          f"belt couple up to {peak_couple:.2f} N m; feet change minus the device weight {worst_bal:.2e}")
    assert peak_couple > 1.0  # the belt couple is really applied
    assert worst_rel < 1e-6 and worst_base < 1e-5
    assert worst_bal < 1e-6


def test_pure_inverse_dynamics_agree_on_random_states():
    subject = SimSubject.from_urdf(tool_mass=0.0)
    m = subject.human.model
    d = m.createData()
    md = subject.new_data()
    rng = np.random.default_rng(3)
    import mujoco
    for _ in range(3):
        q = pin.randomConfiguration(m, -np.ones(m.nq), np.ones(m.nq))
        v, a = rng.normal(size=m.nv), rng.normal(size=m.nv)
        md.qpos[:], md.qvel[:], md.qacc[:] = pin_to_mj(subject, q, v, a)
        mujoco.mj_inverse(subject.mj_model, md)
        tm = mj_force_to_pin(subject, q, md.qfrc_inverse)
        tp = pin.rnea(m, d, q, v, a)
        assert np.abs(tm - tp).max() / np.abs(tp).max() < 1e-6


def test_static_feet_carry_the_weight_minus_the_hand_support(sim):
    subject, geo, frames = sim
    tc = TruthComputer(subject)
    q = frames[0].q
    zero = np.zeros(subject.human.nv)
    tr = tc.compute(q, zero, zero, AppliedLoads(np.array([0.0, 0.0, 15.0]), geo.left_hand_link_point))
    total = tr.foot_wrenches_world[:, 2].sum()
    assert total == pytest.approx(subject.mass() * 9.81 - 15.0, abs=1e-6)
    assert np.abs(tr.foot_wrenches_world[:, :2].sum(axis=0)).max() < 1e-8
    assert np.abs(tr.base_residual).max() < 1e-8


def test_centre_of_mass_acceleration_is_the_external_force_balance(sim):
    """MuJoCo-side COM acceleration (sum of forces / m + g) vs Pinocchio's kinematic COM (+ tool)."""
    subject, geo, frames = sim
    tc = TruthComputer(subject)
    h = subject.human
    m = pin.Model(h.model)
    hand = h.link_frame_id("RightHand")
    tool_f = m.addFrame(pin.Frame("tool", m.frames[hand].parentJoint, hand,
                                  m.frames[hand].placement * pin.SE3(np.eye(3), subject.tool.com),
                                  pin.FrameType.OP_FRAME))
    d = m.createData()
    mh, mt = h.total_mass, subject.tool.mass
    for f in frames[::10]:
        tr = tc.compute(f.q, f.v, f.a, AppliedLoads(np.array([0, 0, 15.0]), geo.left_hand_link_point, EXO_F, EXO_P))
        pin.centerOfMass(m, d, f.q, f.v, f.a)
        pin.forwardKinematics(m, d, f.q, f.v, f.a)
        pin.updateFramePlacements(m, d)
        p_t = d.oMf[tool_f].translation
        v_t = pin.getFrameVelocity(m, d, tool_f, pin.LOCAL_WORLD_ALIGNED).linear
        a_t = pin.getFrameClassicalAcceleration(m, d, tool_f, pin.LOCAL_WORLD_ALIGNED).linear
        for k, (ch, xt) in enumerate(((d.com[0], p_t), (d.vcom[0], v_t), (d.acom[0], a_t))):
            np.testing.assert_allclose(tr.com[k], (mh * ch + mt * xt) / (mh + mt), atol=1e-7)
