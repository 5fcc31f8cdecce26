"""In the graph without noise: the estimate reproduces the MuJoCo truth (<= 0.05 N m).

profiles/overhead_ne.yaml (sim_human -> human_state -> torque_estimator, game_targets,
bag_recorder) with sim_human's `noise: false`, run through the launcher as ``exo demo`` does
(exo_bringup.demo.run_session), the bag matched to the truth by stamp
(exo_bringup.demo_eval). human_state takes the accelerations from the streamed segment
kinematics (acceleration_source: segments, no filter delay): asserted from its diagnostics.
Figures printed (run with -s).
"""
import os

import pytest
import yaml

from exo_bringup import demo, demo_eval as de

pytestmark = pytest.mark.graph
DURATION = 10.0
LIMIT_NM = 0.05


@pytest.fixture(scope="module")
def session(tmp_path_factory):
    out = tmp_path_factory.mktemp("overhead_exact")
    from exo_bringup.graph_tools.profile import find_profile

    src = find_profile(demo.SESSION_PROFILES["NE"])
    data = yaml.safe_load(src.read_text(encoding="utf-8"))
    for node in data["nodes"]:
        node["parameters"] = [str((src.parent / p).resolve()) if isinstance(p, str) else p
                              for p in node.get("parameters", [])]
        if node["name"] == "sim_human":
            node["parameters"].append({"noise": False})
    profile = out / "overhead_ne_exact.yaml"
    profile.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    bag = demo.run_session("NE-exact", profile, out / "NE", DURATION, dict(os.environ), progress=print,
                           wall_limit=60.0)
    s = de.load_session(bag, "NE-exact")
    ev = de.evaluate_session(s)
    print("\n".join(de.format_session(ev)))
    return s, ev


def test_torque_rmse_without_noise(session):
    s, ev = session
    hs = s.diagnostics.get("human_state", {})
    print(f"human_state: accelerations from segments {hs.get('frames_acc_segments')} / filter "
          f"{hs.get('frames_acc_filter')} frames, state time mean {hs.get('state_time_mean_ms')} ms")
    print("RMSE vs MuJoCo truth without noise (N m): " + "  ".join(f"{k} {v:.4f}" for k, v in ev["rmse"].items()))
    assert ev["frames"]["matched"] > 0.8 * DURATION * 30
    assert int(hs.get("frames_acc_filter", -1)) == 0 and int(hs.get("frames_acc_segments", 0)) > 0, hs
    assert ev["rmse"]["all"] <= LIMIT_NM, ev["rmse"]
