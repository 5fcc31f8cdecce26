"""Effort norms (seed 003 eq. 18-19), block segmentation and the study statistics."""
import numpy as np
import pandas as pd
import pytest
from scipy import stats as sps

from exo_bag.analysis.effort import (PHASE_BREAK, PHASE_HOLD, PHASE_REACH, StatusSeries,
                                            TorqueSeries, area_norms, assign_blocks, block_efforts,
                                            whole_body_norm)
from exo_bag.analysis.stats import effort_table, rm_anova, table_one
from exo_bag.errors import AnalysisError


def test_norms_exact():
    tau = np.array([[3.0, 4.0, 12.0, 0.0], [0.0, 0.0, 0.0, 2.0]])
    np.testing.assert_allclose(whole_body_norm(tau), [13.0, 2.0])
    a = area_norms(tau, ["left_arm", "left_arm", "torso", "right_leg"])
    np.testing.assert_allclose(a["left_arm"], [5.0, 0.0])
    np.testing.assert_allclose(a["torso"], [12.0, 0.0])
    np.testing.assert_allclose(a["right_leg"], [0.0, 2.0])
    assert "left_leg" not in a


def test_bad_area_label_named():
    with pytest.raises(AnalysisError, match="left_hand"):
        area_norms(np.zeros((1, 2)), ["torso", "left_hand"])
    with pytest.raises(AnalysisError, match="2 labels"):
        area_norms(np.zeros((1, 3)), ["torso", "torso"])


def test_assign_blocks_latest_status_and_inactive_phases():
    st = StatusSeries(np.array([10, 20, 30, 40]), ["NE"] * 4, np.array([1, 1, 2, 2]),
                      np.array([PHASE_REACH, PHASE_BREAK, PHASE_HOLD, PHASE_BREAK]))
    block, session = assign_blocks(np.array([5, 10, 15, 20, 25, 30, 39, 45]), st)
    assert block.tolist() == [0, 1, 1, 0, 0, 2, 2, 0]
    assert session[0] == "" and session[1] == "NE"


def test_block_efforts_time_means():
    st = StatusSeries(np.array([0]), ["WE"], np.array([3]), np.array([PHASE_HOLD]))
    tau = np.array([[3.0, 4.0], [-6.0, 8.0]])  # norms 5, 10
    s = TorqueSeries(np.array([1, 2]), ["a", "b"], ["torso", "left_arm"], tau, ["", ""])
    (b,) = block_efforts(s, st)
    assert (b.session, b.block, b.n_frames) == ("WE", 3, 2)
    assert b.whole_body == pytest.approx(7.5)
    assert b.area == pytest.approx({"torso": 4.5, "left_arm": 6.0})
    assert b.joint_abs == pytest.approx({"a": 4.5, "b": 6.0})


def _table(seed=0, n_subjects=4):
    rng = np.random.default_rng(seed)
    rows = []
    for s in range(n_subjects):
        for sess, scale in (("NE", 1.0), ("WE", 0.4)):
            for blk in range(1, 6):
                rows.append({"subject": f"S{s}", "session": sess, "block": blk, "n_frames": 1,
                             "whole_body": scale * (20 + s) + rng.normal(0, 0.5)})
    return pd.DataFrame(rows)


def test_table_one_reduction_formula():
    df = _table()
    t1 = table_one(df)
    ne = df[df.session == "NE"].groupby("block").whole_body.mean()
    we = df[df.session == "WE"].groupby("block").whole_body.mean()
    np.testing.assert_allclose(t1.reduction_pct, 100 * (ne - we) / ne)
    with pytest.raises(AnalysisError, match="'XX'"):
        table_one(df, ne="XX")


def test_rm_anova_session_f_equals_paired_t_squared():
    # With 2 sessions, the RM ANOVA F of "session" is the squared paired t of the subject means.
    df = _table(seed=3)
    tab = rm_anova(df)
    assert list(tab.index) == ["session", "block", "session:block"]
    means = df.groupby(["subject", "session"]).whole_body.mean().unstack()
    t = sps.ttest_rel(means["NE"], means["WE"]).statistic
    assert tab.loc["session", "F Value"] == pytest.approx(t**2, rel=1e-9)
    assert tab.loc["session", "Pr > F"] < 0.01


def test_rm_anova_needs_two_subjects():
    assert rm_anova(_table(n_subjects=1)) is None


def test_duplicate_cell_named():
    from exo_bag.analysis.effort import BlockEffort
    b = BlockEffort("NE", 1, 1, 1.0, {}, {})
    with pytest.raises(AnalysisError, match="subject S1 session NE block 1"):
        effort_table([("S1", b), ("S1", b)])
