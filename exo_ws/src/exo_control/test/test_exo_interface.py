"""The exoskeleton model interface: registry, parameters, the PAEXO adapter, and for every
device the contract (equilibrium recomputed from the published link wrenches, covariance, state
vs configuration, errors naming the field)."""
import math

import numpy as np
import pinocchio as pin
import pytest

from exo_control.errors import ExoParameterError, StateError, UnknownExoModel
from exo_control.exo_model import HumanState, create_exo_model, default_params, exo_model_names, params_for
from exo_control.exo_model.registry import parameter_defaults
from exo_control.paexo import kinematics as K
from exo_control.paexo.forces import PaexoConfig, paexo_forces
from exo_control.paexo.model import PaexoModel, PaexoParams
from exo_estimation.model.human_model import HumanModel

NAMES = ("paexo", "pam", "sees", "cam")


@pytest.fixture(scope="module")
def human():
    return HumanModel.from_urdf("exoSubject02")


def _random_q(m, seed, spread=0.8):
    rng = np.random.default_rng(seed)
    q = pin.neutral(m)
    q[:3] = rng.normal(size=3)
    q[3:7] = pin.Quaternion(pin.SE3.Random().rotation).coeffs()
    q[7:] = rng.uniform(-spread, spread, m.nq - 7)
    return q


def test_registry_names_defaults_and_errors(human):
    assert exo_model_names() == NAMES
    for name in NAMES:
        model = create_exo_model(name, human)
        assert model.name == name and isinstance(model.params, type(default_params(name)))
        assert set(parameter_defaults(name)) == {f for f in model.params.__dataclass_fields__}
    assert create_exo_model("PAM", human).name == "pam"            # alias
    with pytest.raises(UnknownExoModel, match="known: cam, paexo, pam, sees"):
        create_exo_model("hal", human)
    with pytest.raises(ExoParameterError) as e:
        params_for("pam", {"presure_kpa": 400})
    assert e.value.parameter == "presure_kpa"
    with pytest.raises(ExoParameterError) as e:
        params_for("pam", {"pressure_kpa": 900})                    # above the DMSP-10's 8 bar
    assert e.value.parameter == "pressure_kpa"
    with pytest.raises(ExoParameterError) as e:
        params_for("sees", {"springs": "rubber"})
    assert e.value.parameter == "springs"
    with pytest.raises(ExoParameterError) as e:
        params_for("cam", {"anchor_shares": [0.7, 0.7]})
    assert e.value.parameter == "anchor_links"
    # lists from ROS parameters / YAML become tuples; points may come flat (no nested ROS arrays)
    p = params_for("paexo", {"bracelet_right": [0.0, -0.2, 0.0], "device_mass": 1.8})
    assert p.bracelet_right == (0.0, -0.2, 0.0) and p.device_mass == 1.8
    for name in NAMES:
        ros = parameter_defaults(name)
        assert all(not isinstance(v, tuple) and not (isinstance(v, list) and v and isinstance(v[0], list))
                   for v in ros.values())
        assert params_for(name, ros) == default_params(name)          # the ROS form round-trips
    p = params_for("pam", {"anchor_links": ["Pelvis"], "anchor_points": [-0.1, 0.0, 0.05], "anchor_shares": [1.0]})
    assert p.anchor_points == ((-0.1, 0.0, 0.05),)


def test_paexo_adapter_is_paexo_forces_unchanged(human):
    m = human.model
    cfg = PaexoConfig(device_mass=1.8, force_variance=0.01)
    model = PaexoModel(human, PaexoParams(device_mass=1.8, force_variance=0.01))
    d = m.createData()
    for seed in range(10):
        q = _random_q(m, seed)
        ref = paexo_forces(K.shoulder_angles(m, q, "right"), K.shoulder_angles(m, q, "left"),
                           K.paexo_link_placements(m, d, q), cfg)
        out = model.loads_at(q)
        assert out.links == tuple(lf.link for lf in ref.links)
        for w, lf in zip(out.wrenches, ref.links):
            np.testing.assert_array_equal(w.wrench, lf.wrench)
            np.testing.assert_array_equal(w.covariance, lf.covariance(cfg.force_variance))
        assert out.channels["f_rsrf"] == ref.f_rsrf and out.channels["beta_left"] == ref.beta_left
        assert out.detail.f_rhf == ref.f_rhf


def _net_from_link_wrenches(out, model, o):
    """Net world wrench about o recomputed from the 6-D link wrenches and Pinocchio placements."""
    F, M = np.zeros(3), np.zeros(3)
    for link, w in zip(out.links, out.wrenches_link):
        X = model.kin.placement(link)
        f, tau = X.rotation @ w[:3], X.rotation @ w[3:]     # about the link origin, world axes
        F += f
        M += tau + np.cross(X.translation - o, f)
    return F, M


@pytest.mark.parametrize("name", NAMES)
def test_every_device_is_in_equilibrium_with_its_weight(human, name):
    overrides = {"device_mass": 2.0} if name != "sees" else {"chassis_mass": 2.0}
    model = create_exo_model(name, human, overrides)
    for seed in range(8):
        out = model.loads_at(_random_q(human.model, seed))
        o = np.array([0.3, -0.2, 1.0])
        F, M = _net_from_link_wrenches(out, model, o)
        W = out.weight.force
        assert out.weight.mass >= 2.0
        np.testing.assert_allclose(F, W, atol=1e-9)          # net support = the device's weight
        np.testing.assert_allclose(M, np.cross(out.weight.com_world - o, W), atol=1e-9)
        dF, dM = out.imbalance(o)
        assert np.abs(dF).max() < 1e-9 and np.abs(dM).max() < 1e-9


def test_paexo_without_belt_couple_reports_the_neglected_couple(human):
    model = create_exo_model("paexo", human, {"belt_couple": False})
    q = pin.neutral(human.model)                             # T-pose: both arms at beta = 90 deg
    out = model.loads_at(q)
    F, M = out.imbalance()
    assert np.abs(F).max() < 1e-9                            # seed 003's pure forces balance in force
    assert np.linalg.norm(M) > 5.0                           # but not in moment (N m)


@pytest.mark.parametrize("name", NAMES)
def test_state_and_configuration_give_the_same_loads(human, name):
    model = create_exo_model(name, human)
    q = _random_q(human.model, 3, 0.5)
    state = HumanState.from_configuration(human.model, q)
    a, b = model.loads(state), model.loads_at(q)
    np.testing.assert_allclose(a.wrenches_link, b.wrenches_link, atol=1e-12)
    # a state in another joint order, with only the joints the model needs
    idx = [state.joint_names.index(j) for j in reversed(model.required_joints)]
    sub = HumanState([state.joint_names[i] for i in idx], state.positions[idx], state.base_position,
                     state.base_quat_xyzw)
    np.testing.assert_allclose(model.loads(sub).wrenches_link, b.wrenches_link, atol=1e-12)
    with pytest.raises(StateError) as e:
        model.loads(HumanState(sub.joint_names[1:], sub.positions[1:], sub.base_position, sub.base_quat_xyzw))
    assert sub.joint_names[0] in e.value.field
    bad = sub.positions.copy()
    bad[0] = math.nan
    with pytest.raises(StateError):
        model.loads(HumanState(sub.joint_names, bad, sub.base_position, sub.base_quat_xyzw))


@pytest.mark.parametrize("name", NAMES)
def test_covariances_and_array_shapes(human, name):
    out = create_exo_model(name, human).loads_at(_random_q(human.model, 5, 0.5))
    n = len(out.links)
    assert out.wrenches_link.shape == (n, 6) and out.covariances.shape == (n, 6, 6)
    assert out.forces_world.shape == out.points.shape == out.moments_world.shape == (n, 3)
    for w in out.wrenches:
        C = w.covariance
        np.testing.assert_allclose(C, C.T, atol=1e-15)
        assert np.linalg.eigvalsh(C).min() > -1e-12
        # the force block is the isotropic force variance; the torque block grows with |p|
        f_var = C[0, 0]
        np.testing.assert_allclose(np.diag(C[:3, :3]), f_var)
        assert np.trace(C[3:, 3:]) >= f_var * 2 * (w.point @ w.point) - 1e-12
