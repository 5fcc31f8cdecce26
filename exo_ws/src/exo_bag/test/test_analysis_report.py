"""`exo analyze` on synthetic NE/WE bags built with BagWriter: known torques -> known Table I."""
import numpy as np
import pandas as pd
import pytest

from exo_bag.analysis.report import main
from exo_bag.typestore import exo_typestore
from exo_bag.writer import BagWriter

TS = exo_typestore()
JOINTS = ["jL5S1_rotx", "jLeftShoulder_rotx", "jRightShoulder_rotx", "jLeftHip_rotx", "jRightHip_rotx"]
AREAS = ["torso", "left_arm", "right_arm", "left_leg", "right_leg"]
NE_TAU = np.array([10.0, 12.0, 14.0, 5.0, 6.0])
TABLE_I = [0.66, 0.74, 0.86, 0.77, 0.84]  # seed 003 Table I
HIP_INCREASE = 2.0  # N m more at each hip with the exoskeleton (Fig. 10)
FRAMES, DT = 30, 10**9 // 60


def _header(ns):
    return TS.types["std_msgs/msg/Header"](
        stamp=TS.types["builtin_interfaces/msg/Time"](sec=ns // 10**9, nanosec=ns % 10**9), frame_id="")


def tau_of(session, block, scale):
    """Known torques of a block: NE_TAU*scale; WE: upper body reduced by Table I, hips increased."""
    tau = NE_TAU * scale
    if session == "WE":
        r = TABLE_I[block - 1]
        tau = np.concatenate([tau[:3] * (1 - r), tau[3:] + HIP_INCREASE])
    return tau


def write_bag(path, subject, session, scale):
    JT, GS = TS.types["exo_msgs/msg/JointTorques"], TS.types["exo_msgs/msg/GameStatus"]
    t = 10**9
    with BagWriter(path, custom_data={"subject": subject, "session": session}) as w:
        for block in range(1, 6):
            t += DT
            w.write_message("game/status", t, GS(header=_header(t), game="overhead", session=session, block=block,
                                                  trial=1, phase=2, result=0, target_id=block, trial_time=0.0))
            for k in range(FRAMES):
                t += DT
                sign = 1.0 if k % 2 else -1.0  # signs alternate: norms and |tau| are unchanged
                tau = sign * tau_of(session, block, scale)
                w.write_message("joint_torques", t, JT(header=_header(t), joint_names=JOINTS, torque=tau,
                                                        variance=np.zeros(5), body_area=AREAS, mode="sot",
                                                        session=session))
            t += DT
            w.write_message("game/status", t, GS(header=_header(t), game="overhead", session=session, block=block,
                                                  trial=1, phase=4, result=1, target_id=block, trial_time=0.0))
            for k in range(5):  # frames during the break: huge torques that must be ignored
                t += DT
                w.write_message("joint_torques", t, JT(header=_header(t), joint_names=JOINTS, torque=NE_TAU * 1000,
                                                        variance=np.zeros(5), body_area=AREAS, mode="sot",
                                                        session=session))


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    root = tmp_path_factory.mktemp("study")
    bags = []
    for s, scale in (("S01", 1.0), ("S02", 1.3), ("S03", 0.8)):
        for session in ("NE", "WE"):
            bags.append(str(root / f"{s}_{session}"))
            write_bag(bags[-1], s, session, scale)
    out = root / "report"
    assert main(bags + ["--out", str(out)]) == 0
    return out


def test_table_one_reproduced_exactly(study):
    t1 = pd.read_csv(study / "table1.csv")
    # WE whole body: sqrt(sum((1-r)^2 upper^2) + sum((leg + 2)^2)) per subject; the mean over
    # subjects of the exact norms is the truth.
    for _, row in t1.iterrows():
        b = int(row.block)
        ne = np.mean([np.linalg.norm(tau_of("NE", b, s)) for s in (1.0, 1.3, 0.8)])
        we = np.mean([np.linalg.norm(tau_of("WE", b, s)) for s in (1.0, 1.3, 0.8)])
        assert row.ne_whole_body == pytest.approx(ne, rel=1e-12)
        assert row.we_whole_body == pytest.approx(we, rel=1e-12)
        assert row.reduction_pct == pytest.approx(100 * (ne - we) / ne, rel=1e-12)


def test_joint_differences_signs_and_values(study):
    jd = pd.read_csv(study / "joint_differences.csv")
    hip = jd[jd.name == "jRightHip_rotx"]
    assert np.allclose(hip["diff"], -HIP_INCREASE)  # increase with the exo -> negative (red)
    sh = jd[(jd.name == "jRightShoulder_rotx") & (jd.block == 3)]
    assert float(sh["diff"].iloc[0]) == pytest.approx(14.0 * np.mean([1.0, 1.3, 0.8]) * 0.86, rel=1e-12)
    assert set(jd.area) == set(AREAS)


def test_area_differences_exact(study):
    ad = pd.read_csv(study / "area_differences.csv")
    torso_b1 = ad[(ad.name == "torso") & (ad.block == 1)]["diff"].iloc[0]
    assert torso_b1 == pytest.approx(10.0 * np.mean([1.0, 1.3, 0.8]) * 0.66, rel=1e-12)


def test_outputs_written(study):
    anova = pd.read_csv(study / "anova.csv", index_col=0)
    assert list(anova.index) == ["session", "block", "session:block"]
    for name in ("whole_body", "diff_arms", "diff_legs", "diff_torso"):
        assert (study / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    html = (study / "report.html").read_text()
    assert html.count("data:image/png;base64,") == 4 and "Table I" in html


def test_missing_status_topic_is_named(tmp_path, capsys):
    bag = tmp_path / "nostatus"
    with BagWriter(bag, custom_data={"subject": "S9"}) as w:
        w.add_topic("game/status", "exo_msgs/msg/GameStatus")
        JT = TS.types["exo_msgs/msg/JointTorques"]
        w.write_message("joint_torques", 1, JT(header=_header(1), joint_names=JOINTS, torque=NE_TAU,
                                               variance=np.zeros(5), body_area=AREAS, mode="sot", session="NE"))
    assert main([str(bag), "--out", str(tmp_path / "o")]) == 1
    assert "game/status" in capsys.readouterr().err


def test_one_session_reports_its_blocks_and_exits_zero(tmp_path, capsys):
    """Bags of one session only: per-block efforts of that session, a note naming the missing
    session, exit 0 (the NE/WE comparison is not possible, the session still is reported)."""
    bags = []
    for s, scale in (("S01", 1.0), ("S02", 1.3)):
        bags.append(str(tmp_path / f"{s}_WE"))
        write_bag(bags[-1], s, "WE", scale)
    out = tmp_path / "report"
    assert main(bags + ["--out", str(out)]) == 0
    captured = capsys.readouterr()
    assert "missing: NE" in captured.err and "session WE:" in captured.out
    t = pd.read_csv(out / "session_WE.csv")
    for _, row in t.iterrows():
        b = int(row.block)
        we = np.mean([np.linalg.norm(tau_of("WE", b, s)) for s in (1.0, 1.3)])
        assert row.whole_body == pytest.approx(we, rel=1e-12)
    assert "need both NE and WE" in (out / "report.html").read_text()
    assert not (out / "table1.csv").exists()
