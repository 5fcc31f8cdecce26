"""In the graph: simulated NE and WE overhead sessions on the same subject.

Runs the overhead_ne then the overhead_we profile through the launcher (as ``exo demo`` does,
same code: exo_bringup.demo.run_session and exo_bringup.demo_eval), 12 s of simulated time
each, default noise; NE in the default deployment (one process per node), WE with sim_human,
human_state, paexo_injection and torque_estimator in one process (`--one-process`: the direct
hand-off of exo_runtime.composition), so that the same assertions cover both deployments. It
checks against the MuJoCo truth of sim_human:
- joint-torque RMSE <= 1 N m over all joints (NE; WE over the frames that had their
  paexo/forces message, the frames without it are counted and bounded separately);
- during the holds, the right-shoulder flexion moment drops by the injected PAEXO support
  within 5 %;
- the pelvis/hip torques rise NE -> WE (the load goes to the hips, seed 003 Fig. 9-11);
- the whole-body and per-area torque-norm changes NE -> WE during the holds follow the MuJoCo
  truth (within 5 / 8 percentage points), the supported arm relieved the most (seed 003 Fig. 9-11);
  over the whole sessions the estimate and the truth must agree on the value (the session means are not asserted to drop: the game runs on the wall clock, so the
  two sessions cover different trial mixes and phases; two runs gave +3.6 % and -2.8 %). It holds since the hip belt carries the couple that keeps the weightless device in
  equilibrium (exo_control/paexo/forces.py, ``belt_couple``): with the seed's three pure forces
  the unbalanced couple was a spurious external moment that the legs carried (truth -47 %, right
  leg x3).
Figures are printed (run with -s to see them).
"""
import os

import numpy as np
import pytest

from exo_bringup import demo, demo_eval as de

pytestmark = pytest.mark.graph
DURATION = 12.0
HIP_JOINTS = ("jLeftHip_rotx", "jLeftHip_roty", "jLeftHip_rotz", "jRightHip_rotx", "jRightHip_roty",
              "jRightHip_rotz", "jL5S1_rotx", "jL5S1_roty")


@pytest.fixture(scope="module")
def sessions(tmp_path_factory):
    out = tmp_path_factory.mktemp("overhead")
    env = dict(os.environ)  # ROS_DOMAIN_ID of the test session (conftest)
    loaded = {}
    for name in ("NE", "WE"):
        bag = demo.run_session(name, demo.SESSION_PROFILES[name], out / name, DURATION, env,
                               progress=print, wall_limit=60.0, one_process=(name == "WE"))
        loaded[name] = de.load_session(bag, name)
    cmp = de.compare_sessions(loaded["NE"], loaded["WE"], demo.URDF)
    evals = {n: de.evaluate_session(s) for n, s in loaded.items()}
    for n in evals:
        print("\n".join(de.format_session(evals[n])))
    print("\n".join(de.format_comparison(cmp)))
    return loaded, evals, cmp


def test_torque_rmse_against_the_mujoco_truth(sessions):
    _, evals, _ = sessions
    ne, we = evals["NE"], evals["WE"]
    print(f"RMSE all joints: NE {ne['rmse']['all']:.3f} N m; WE {we['rmse']['all']:.3f} N m over all frames, "
          f"{we['rmse_complete']['all']:.3f} N m over the frames with paexo/forces "
          f"({we['frames_without_paexo']} of {we['frames']['matched']} without)")
    assert ne["frames"]["matched"] > 0.8 * DURATION * 30 and we["frames"]["matched"] > 0.8 * DURATION * 30
    assert ne["rmse"]["all"] <= 1.0, ne["rmse"]
    assert we["rmse_complete"]["all"] <= 1.0, we["rmse_complete"]
    assert we["frames_without_paexo"] <= 0.05 * we["frames"]["matched"], "paexo/forces lost for > 5 % of the frames"


def test_shoulder_flexion_drops_by_the_injected_support(sessions):
    _, _, cmp = sessions
    s = cmp["shoulder"]
    print(f"shoulder flexion during {s['holds_compared']} holds: NE {s['est_ne']:.3f}, WE {s['est_we']:.3f}, "
          f"drop {s['est_drop']:.3f} N m (truth {s['truth_drop']:.3f}), support {s['support']:.3f} N m, "
          f"error {s['drop_error_percent']:.2f} %")
    assert s["holds_compared"] >= 1
    assert abs(s["support"]) > 2.0  # the support is really there (arm raised)
    assert abs(s["truth_drop"] - s["support"]) <= 0.05 * abs(s["support"])  # the support computation itself
    assert abs(s["est_drop"] - s["support"]) <= 0.05 * abs(s["support"])


def _hold_norm(s: de.Session, cols) -> float:
    idx = np.concatenate([np.arange(a, b) for a, b in de.session_holds(s)])
    ia, _ = de.match_stamps(s.est_t, s.state_t[idx])
    return float(np.mean(np.linalg.norm(s.est[ia][:, cols], axis=1)))


def test_pelvis_and_hip_torques_rise(sessions):
    loaded, _, cmp = sessions
    ne, we = loaded["NE"], loaded["WE"]
    cols = [ne.joint_names.index(j) for j in HIP_JOINTS]
    h_ne, h_we = _hold_norm(ne, cols), _hold_norm(we, cols)
    print("per-area NE - WE during the holds (N m, > 0 = reduction): "
          + "  ".join(f"{k} {v:+.2f}" for k, v in cmp["hold_difference_nm"].items()))
    print(f"pelvis/hip torque norm during the holds: NE {h_ne:.2f} N m, WE {h_we:.2f} N m")
    assert h_we > h_ne


def test_whole_body_torque_norm(sessions):
    _, _, cmp = sessions
    est = cmp["reduction_percent"]["whole_body"]
    truth = cmp["reduction_percent_truth"]["whole_body"]
    h_est = cmp["hold_reduction_percent"]["whole_body"]
    h_truth = cmp["hold_reduction_percent_truth"]["whole_body"]
    print(f"whole-body torque norm reduction NE -> WE: during the holds estimate {h_est:.1f} %, MuJoCo truth "
          f"{h_truth:.1f} %; whole sessions estimate {est:.1f} %, truth {truth:.1f} %")
    print("per-area reduction during the holds (estimate / truth, %): " + "  ".join(
        f"{k} {cmp['hold_reduction_percent'][k]:+.1f}/{cmp['hold_reduction_percent_truth'][k]:+.1f}"
        for k in cmp["hold_reduction_percent"]))
    # the whole-session change is small (a few %, of either sign with the subject and the trials):
    # the estimate must agree with the truth on its value, not only on its sign
    assert abs(est - truth) < 3.0, f"whole-session change: estimate {est:.1f} % vs truth {truth:.1f} %"
    # during the holds too the whole-body change is a balance of arms and legs (relieved) against the
    # torso (loaded): CI runs gave truth +18 % and -0.8 % with the trial mix, so its sign is not a
    # property of the estimator. What is: the estimate follows the truth, as a whole and per area,
    # and the supported arm is relieved by far the most.
    assert abs(h_est - h_truth) < 5.0, f"holds: estimate {h_est:.1f} % vs truth {h_truth:.1f} %"
    for area, e in cmp["hold_reduction_percent"].items():
        t = cmp["hold_reduction_percent_truth"][area]
        assert abs(e - t) < 8.0, f"holds, {area}: estimate {e:+.1f} % vs truth {t:+.1f} %"
    arm = cmp["hold_reduction_percent_truth"]["right_arm"]
    assert arm > 50.0 and arm == max(cmp["hold_reduction_percent_truth"].values()), cmp["hold_reduction_percent_truth"]
