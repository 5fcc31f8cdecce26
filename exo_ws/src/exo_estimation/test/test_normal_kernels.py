"""The compiled solve of the velocity / acceleration normal equations against the numpy path."""
import numpy as np
import pinocchio as pin
import pytest

from exo_estimation.ingest.mvn_segments import SEGMENT_NAMES
from exo_estimation.kinematics import normal_kernels
from exo_estimation.kinematics.acceleration import SegmentAccelerationSolver
from exo_estimation.kinematics.link_frames import LinkFrames, MaskedNormalEquations
from exo_estimation.linalg import solve1
from exo_estimation.model.human_model import HumanModel
from exo_estimation.model.resolve import project_urdf

pytestmark = pytest.mark.skipif(not normal_kernels.available(), reason="Numba not in use")


@pytest.fixture(scope="module")
def model():
    return HumanModel.from_urdf(str(project_urdf("exoSubject01")))


def _jacobian_rows(model, seed):
    rng = np.random.default_rng(seed)
    pm = model.model
    q = pin.neutral(pm)
    q[3:7] = pin.Quaternion(pin.exp3(rng.normal(size=3))).coeffs()
    lo, hi = model.joint_lower_limits(), model.joint_upper_limits()
    q[7:] = lo + (hi - lo) * rng.uniform(0.2, 0.8, size=len(lo))
    d = pm.createData()
    pin.computeJointJacobians(pm, d, q)
    return d.J[3:6, :], rng


@pytest.mark.parametrize("seed", [0, 1, 2])
@pytest.mark.parametrize("damping", [1e-12, 1e-8])
def test_compiled_solve_is_as_accurate_as_numpy(model, seed, damping):
    """The solvers' own systems (the 22 segments but the pelvis, weighted; a subset of links as the
    gyros give) at random joint angles, on the column-major view the solvers pass (Pinocchio's
    data.J) and on a contiguous copy: the Cholesky kernel solves them as accurately as LU on
    numpy's normal equations (relative residual |G x - g| / (|G| |x|) near the machine epsilon),
    and the two agree to the system's conditioning (random angles include near-gimbal
    articulations: cond(G) up to ~1e12 with the 1e-12 damping)."""
    Jw, rng = _jacobian_rows(model, seed)
    others = [s for s in SEGMENT_NAMES if s != model.base_link]
    for links in (others, others[::3]):
        frames = LinkFrames(model, links)
        w = rng.uniform(0.5, 2.0, size=len(links))
        ne = MaskedNormalEquations(frames, range(len(links)), w, damping)
        assert ne.compiled
        R = rng.normal(size=(len(links), 3))
        G, g = ne.normal_equations(Jw, R)
        ref = solve1(G, g)
        scale = np.linalg.norm(G, 2)
        for J in (Jw, np.ascontiguousarray(Jw)):
            got = ne.solve(J, R)
            assert np.linalg.norm(G @ got - g) <= 1e-13 * scale * np.linalg.norm(got) + 1e-14 * np.linalg.norm(g)
            assert np.linalg.norm(got - ref) <= 1e3 * np.finfo(float).eps * np.linalg.cond(G) * np.linalg.norm(ref)


def test_compiled_solve_equals_numpy_on_a_motion(model):
    """Along the fake suit's motion (the tracker's systems: well conditioned) the compiled joint
    rates equal the numpy path's to 1e-12 relative."""
    from exo_estimation.ingest import fake_mvn

    frames = LinkFrames(model, [s for s in SEGMENT_NAMES if s != model.base_link])
    ne = MaskedNormalEquations(frames, range(len(frames.links)), np.ones(len(frames.links)), 1e-12)
    pm, d = model.model, model.model.createData()
    rng = np.random.default_rng(7)
    for k, (_, q, _, _) in enumerate(fake_mvn.builtin_motion(model, 10.0, 4.0)):
        pin.computeJointJacobians(pm, d, q)
        R = rng.normal(size=(len(frames.links), 3))
        ref = solve1(*ne.normal_equations(d.J[3:6, :], R))
        got = ne.solve(d.J[3:6, :], R)
        assert np.max(np.abs(got - ref)) <= 1e-12 * max(1.0, np.max(np.abs(ref))), k


def test_not_positive_definite_falls_back_on_numpy(model):
    """A system the Cholesky refuses (here: non-finite targets make a pivot NaN) goes to the numpy
    path, which gives what the solvers gave before the kernel."""
    Jw, rng = _jacobian_rows(model, 3)
    frames = LinkFrames(model, [s for s in SEGMENT_NAMES if s != model.base_link])
    ne = MaskedNormalEquations(frames, range(len(frames.links)), np.ones(len(frames.links)), 1e-12)
    out = np.empty(ne.C.shape[0])
    bad = Jw.copy()
    bad[0, 10] = np.nan
    assert not normal_kernels.masked_normal_solve(bad, rng.normal(size=(len(frames.links), 3)), ne.WM, ne.C, 1e-12, out)
    got = ne.solve(bad, np.ones((len(frames.links), 3)))
    ref = solve1(*ne.normal_equations(bad, np.ones((len(frames.links), 3))))
    np.testing.assert_array_equal(np.isnan(got), np.isnan(ref))


def test_acceleration_solver_uses_the_kernel(model):
    """The acceleration solver's result is the compiled one (and equals the numpy path to rounding)."""
    q = pin.neutral(model.model)
    rng = np.random.default_rng(5)
    nu = rng.normal(size=model.model.nv)
    alphas = rng.normal(size=(len(SEGMENT_NAMES), 3))
    solver = SegmentAccelerationSolver(model, SEGMENT_NAMES)
    a = solver.solve(q, nu, np.zeros(3), alphas)
    assert solver._normal.compiled
    solver.use_compiled(False)
    assert not solver._normal.compiled
    b = solver.solve(q, nu, np.zeros(3), alphas)
    assert np.max(np.abs(a - b)) <= 1e-12 * max(1.0, np.max(np.abs(b)))


def test_velocity_solver_switch_holds_for_later_link_sets(model):
    """`use_compiled(False)` reaches the normal equations built before it and those built after
    (one per link set), and the two paths agree to rounding."""
    from exo_estimation.kinematics.velocity import JointVelocitySolver

    rng = np.random.default_rng(6)
    q = pin.neutral(model.model)
    solver = JointVelocitySolver(model)
    base = model.base_link
    others = [l for l in model.link_names if l != base]
    om_all = {l: rng.normal(size=3) for l in [base] + others}
    om_some = {l: om_all[l] for l in [base] + others[:5]}
    a = solver.solve(q, np.zeros(3), om_all)
    solver.use_compiled(False)
    b = solver.solve(q, np.zeros(3), om_all)
    c = solver.solve(q, np.zeros(3), om_some)  # a link set first seen after the switch
    assert solver._normal and not any(ne.compiled for ne in solver._normal.values())
    assert len(solver._normal) == 2
    assert np.max(np.abs(a - b)) <= 1e-9 * max(1.0, np.max(np.abs(b)))
    solver.use_compiled(True)
    d = solver.solve(q, np.zeros(3), om_some)
    assert all(ne.compiled for ne in solver._normal.values())
    assert np.max(np.abs(c - d)) <= 1e-9 * max(1.0, np.max(np.abs(c)))
