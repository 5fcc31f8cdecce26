"""`exo study` end to end on an embedded Dask cluster (2 workers): 2 subjects, 1 block, NE and
PAEXO; the estimate's Table I against the MuJoCo truth of the same sessions, the report, and a
rerun that recomputes nothing (the per-session cache)."""
import json

import pandas as pd
import pytest

pytestmark = pytest.mark.timeout(600)


def test_small_study_on_a_local_dask_cluster(tmp_path, capsys):
    pytest.importorskip("distributed")
    from exo_sim_bridge.study.runner import main

    out = tmp_path / "study"
    args = ["--out", str(out), "--subjects", "2", "--blocks", "1", "--trials", "1", "--devices", "paexo",
            "--workers", "2"]
    assert main(args) == 0
    err = capsys.readouterr().err
    assert "4 sessions, 0 cached, 4 to run" in err and "[4/4]" in err
    t1 = pd.read_csv(out / "table1_paexo.csv")
    row = t1[t1.block.astype(str) == "1"].iloc[0]
    # the estimator's reduction is the MuJoCo truth's within a few points; PAEXO reduces the effort
    assert row.truth_reduction_pct > 3.0
    assert abs(row.est_reduction_pct - row.truth_reduction_pct) < 3.0
    assert abs(row.est_NE - row.truth_NE) < 0.05 * row.truth_NE
    sessions = [json.loads(p.read_text()) for p in (out / "sessions").glob("*.json")]
    assert len(sessions) == 4 and all(s["complete"] for s in sessions)
    for s in sessions:
        for c in s["conditions"].values():
            assert c["estimated_frames"] == s["frames"] and c["rmse"]["all"] < 1.5
    html = (out / "report.html").read_text()
    for text in ("Table I", "Device comparison", "Physics bound", "ANOVA", "data:image/png;base64"):
        assert text in html
    comp = pd.read_csv(out / "device_comparison.csv")
    assert list(comp.condition) == ["paexo"] and {"estimate:right_arm", "truth:right_arm"} <= set(comp.columns)
    before = {p.name: p.stat().st_mtime_ns for p in (out / "sessions").glob("*.json")}
    assert main(args) == 0
    assert "4 sessions, 4 cached, 0 to run" in capsys.readouterr().err
    assert before == {p.name: p.stat().st_mtime_ns for p in (out / "sessions").glob("*.json")}
