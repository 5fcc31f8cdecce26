"""The estimator (Pinocchio SoT MAP) on a case exported from the MuJoCo simulation."""
import numpy as np
import pytest

from exo_sim_bridge.sim.session import SessionConfig, export_case, run_session

batch = pytest.importorskip("exo_estimation.estimation.batch")
from exo_estimation.estimation.case_io import read_case  # noqa: E402
from exo_estimation.estimation.params import EstimatorParams  # noqa: E402


@pytest.fixture(scope="module")
def recording():
    return run_session(SessionConfig(duration=1.0, seed=1))


def _rmse(recording, path, measured):
    export_case(recording, path, measured=measured)
    res = batch.run(read_case(str(path)), EstimatorParams(), mode="sot", progress=False)
    names = list(recording["joint_names"])
    assert list(res["joint_names"]) == names
    err = res["tau"] - recording["tau_true"]
    return float(np.sqrt(np.mean(err**2))), float(np.abs(err).max()), err


def test_estimator_on_exact_simulated_case_matches_mujoco_truth(recording, tmp_path):
    rmse, worst, _ = _rmse(recording, tmp_path / "exact.npz", measured=False)
    print(f"estimator vs MuJoCo truth, no noise: RMSE {rmse:.2e} N m, max {worst:.2e} N m "
          f"({recording.n_frames} frames)")
    assert rmse <= 0.05


def test_estimator_on_noisy_simulated_case(recording, tmp_path):
    rmse, worst, err = _rmse(recording, tmp_path / "noisy.npz", measured=True)
    j = list(recording["joint_names"]).index("jRightShoulder_roty")
    print(f"estimator vs MuJoCo truth, default noise: RMSE {rmse:.3f} N m, max {worst:.3f} N m, "
          f"jRightShoulder_roty RMSE {np.sqrt(np.mean(err[:, j] ** 2)):.3f} N m")
    assert rmse <= 1.0


def test_estimator_on_exact_we_case_with_paexo(tmp_path):
    """WE session: the PAEXO wrenches (belt couple, 1.8 kg device on the belt) act on the MuJoCo
    subject and are measured by the estimator (case key exo_moments -> exo_wrenches)."""
    pytest.importorskip("exo_control.paexo.forces")
    from exo_estimation.model import HumanModel
    from exo_sim_bridge.sim.exo_loads import paexo_source
    from exo_sim_bridge.sim.subject import DEFAULT_URDF

    exo = paexo_source(HumanModel.from_urdf(DEFAULT_URDF), device_mass=1.8)
    we = run_session(SessionConfig(duration=0.5, seed=1, exo=exo))
    export_case(we, tmp_path / "we_check.npz", measured=False)
    case = read_case(str(tmp_path / "we_check.npz"))
    assert np.abs(case["exo_moments"][:, 2]).max() > 1.0 and not case["exo_moments"][:, :2].any()
    ne = run_session(SessionConfig(duration=0.5, seed=1))
    rmse, worst, _ = _rmse(we, tmp_path / "we.npz", measured=False)
    j = list(we["joint_names"]).index("jRightShoulder_roty")
    print(f"WE exact: RMSE {rmse:.2e} N m; right shoulder roty truth NE {ne['tau_true'][:, j].mean():.2f}, "
          f"WE {we['tau_true'][:, j].mean():.2f} N m")
    assert rmse <= 0.05
    assert abs(we["tau_true"][:, j].mean()) < abs(ne["tau_true"][:, j].mean())  # PAEXO supports the arm


def test_without_shoes_against_the_mujoco_truth(tmp_path):
    """The suit only (no shoes: ground contacts estimated from the centroidal equations and the
    CoM-projection split, both feet on the ground), default noise, hands free, against the MuJoCo
    truth, next to the same session estimated with the shoes. The joints above the pelvis lose
    almost nothing; the legs carry the split between the feet, which is not observable without
    shoes (the simulation's own split of its welded feet is a weighted minimum norm, the
    estimator's the centre-of-pressure lever rule): measured 0.13 -> 7.0 / 7.4 N m RMSE (left /
    right leg), torso 0.04 -> 0.03, arms 0.01 -> 0.01 (seed 2, 1 s, default noise)."""
    import dataclasses

    from exo_estimation.estimation.case_io import case_frames, case_payloads
    from exo_estimation.estimation.estimator import Estimator
    from exo_estimation.model import HumanModel

    rec = run_session(SessionConfig(duration=1.0, seed=2, left_hand_force=(0.0, 0.0, 0.0)))
    export_case(rec, tmp_path / "c.npz", measured=True)
    case = read_case(str(tmp_path / "c.npz"))
    hm = HumanModel.from_urdf(case["urdf"])
    base = EstimatorParams(unknown_wrench_links=()).replace(payloads=case_payloads(case))
    frames = list(case_frames(case))
    with_shoes = Estimator(hm, base, mode="sot", session="NE")
    without = Estimator(hm, base.replace(ground_contacts="estimated"), mode="sot", session="NE")
    shoeless = [dataclasses.replace(f, contact_links=(), contact_wrenches=np.zeros((0, 6))) for f in frames]
    tau_s = np.array([with_shoes.estimate(f).tau for f in frames])
    res_n = [without.estimate(f) for f in shoeless]
    tau_n = np.array([r.tau for r in res_n])
    truth = rec["tau_true"]
    areas = [hm.body_area[j] for j in hm.joint_names]

    def per_area(tau):
        e = tau - truth
        return {a: float(np.sqrt(np.mean(e[:, [k for k, x in enumerate(areas) if x == a]] ** 2)))
                for a in hm.body_areas} | {"all": float(np.sqrt(np.mean(e ** 2)))}

    s, n = per_area(tau_s), per_area(tau_n)
    print("torque RMSE vs MuJoCo truth (N m), with shoes / without: "
          + "  ".join(f"{a} {s[a]:.3f}/{n[a]:.3f}" for a in s))
    assert all(r.contact_source == "estimated" and len(r.feet_in_contact) == 2 for r in res_n)
    for a in ("torso", "left_arm", "right_arm"):
        assert n[a] <= s[a] + 0.2, (a, s[a], n[a])
    assert max(n["left_leg"], n["right_leg"]) < 12.0 and np.all(np.isfinite(tau_n))


@pytest.mark.parametrize("name, n_links", [("pam", 4), ("sees", 5), ("cam", 4)])
def test_estimator_on_exact_we_case_with_each_device(tmp_path, name, n_links):
    """WE with the other exoskeleton models (docs/models/exo-interface.md): the device acts on the
    MuJoCo subject through `model_source` on its own links (PAM and cam four, SEES five) and the
    estimator, given the same wrenches, recovers MuJoCo's torques; the device changes them."""
    from exo_estimation.model import HumanModel
    from exo_sim_bridge.sim.exo_loads import links_of, model_source
    from exo_sim_bridge.sim.subject import DEFAULT_URDF

    exo = model_source(HumanModel.from_urdf(DEFAULT_URDF), name)
    assert len(links_of(exo)) == n_links
    we = run_session(SessionConfig(duration=0.5, seed=1, exo=exo))
    assert list(we["exo_links"]) == list(links_of(exo))
    assert np.abs(we["base_residual"]).max() < 1e-6
    ne = run_session(SessionConfig(duration=0.5, seed=1))
    rmse, worst, _ = _rmse(we, tmp_path / f"we_{name}.npz", measured=False)
    shoulder = [list(we["joint_names"]).index(j) for j in ("jRightShoulder_rotx", "jRightShoulder_roty",
                                                         "jRightShoulder_rotz")]
    change = np.abs(we["tau_true"][:, shoulder] - ne["tau_true"][:, shoulder]).mean()
    print(f"{name} WE exact: RMSE {rmse:.2e} N m (max {worst:.2e}); right-shoulder truth change {change:.2f} N m")
    assert rmse <= 0.05
    assert change > 0.5
