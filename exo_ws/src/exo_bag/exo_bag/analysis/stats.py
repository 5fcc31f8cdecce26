"""NE vs WE study statistics (seed 003 §V: eq. 18-19, Table I, Fig. 8-11, the ANOVA).

Input: a long table, one row per (subject, session, block) with ``whole_body`` (N m), one
``area:<name>`` column per body area and one ``joint:<name>`` column per joint (mean |tau|).
- Inter-subject means per session and block (eq. 18 whole body, eq. 19 areas).
- Table I: reduction = (tau_NE - tau_WE) / tau_NE, in percent, per block.
- NE - WE differences per joint and per area (Fig. 9-11: > 0 = reduction, green; < 0 = increase, red).
- Two-way repeated-measures ANOVA, within factors session x block, subjects random
  (``statsmodels`` AnovaRM), when there are >= 2 subjects with every session x block cell.
  Decision: run on the per-subject block means in N m (the seed's normalisation is not given).
"""
from __future__ import annotations

import pandas as pd

from ..errors import AnalysisError
from .effort import BlockEffort


def effort_table(rows: list[tuple[str, BlockEffort]]) -> pd.DataFrame:
    """Long table (subject, session, block, n_frames, whole_body, area:*, joint:*)."""
    if not rows:
        raise AnalysisError("no (subject, block) efforts to tabulate")
    recs = []
    for subject, b in rows:
        rec = {"subject": subject, "session": b.session, "block": b.block, "n_frames": b.n_frames,
               "whole_body": b.whole_body}
        rec.update({f"area:{a}": v for a, v in b.area.items()})
        rec.update({f"joint:{j}": v for j, v in b.joint_abs.items()})
        recs.append(rec)
    df = pd.DataFrame.from_records(recs)
    dup = df.duplicated(["subject", "session", "block"])
    if dup.any():
        r = df[dup].iloc[0]
        raise AnalysisError(f"subject {r.subject} session {r.session} block {r.block} appears in several bags")
    return df.sort_values(["subject", "session", "block"]).reset_index(drop=True)


def inter_subject_means(df: pd.DataFrame) -> pd.DataFrame:
    """Mean over subjects per (session, block) of every effort column (seed 003 eq. 18-19)."""
    cols = [c for c in df.columns if c == "whole_body" or c.startswith(("area:", "joint:"))]
    return df.groupby(["session", "block"])[cols].mean()


def session_table(df: pd.DataFrame, session: str) -> pd.DataFrame:
    """Per block of one session: the inter-subject whole-body and per-area means (N m), for a
    report of a single session (no NE/WE comparison possible)."""
    means = inter_subject_means(df)
    if session not in set(means.index.get_level_values(0)):
        raise AnalysisError(f"session {session!r} missing from the bags")
    sub = means.loc[session]
    cols = ["whole_body"] + [c for c in sub.columns if c.startswith("area:")]
    out = sub[cols].reset_index().rename(columns={c: c[len("area:"):] for c in cols if c.startswith("area:")})
    return out


def table_one(df: pd.DataFrame, ne: str = "NE", we: str = "WE") -> pd.DataFrame:
    """Per block: NE and WE inter-subject whole-body means (N m) and the reduction (%)."""
    means = inter_subject_means(df)["whole_body"]
    sessions = set(means.index.get_level_values(0))
    for s in (ne, we):
        if s not in sessions:
            raise AnalysisError(f"session {s!r} missing from the bags (found {sorted(sessions)})")
    ne_s, we_s = means.loc[ne], means.loc[we]
    blocks = sorted(set(ne_s.index) & set(we_s.index))
    if not blocks:
        raise AnalysisError(f"no block present in both {ne} and {we}")
    out = pd.DataFrame({"block": blocks, "ne_whole_body": [ne_s[b] for b in blocks],
                        "we_whole_body": [we_s[b] for b in blocks]})
    out["reduction_pct"] = 100.0 * (out.ne_whole_body - out.we_whole_body) / out.ne_whole_body
    return out


def differences(df: pd.DataFrame, prefix: str, ne: str = "NE", we: str = "WE") -> pd.DataFrame:
    """NE - WE inter-subject mean per block for the ``prefix`` columns (``joint:`` or ``area:``).

    Rows: block, name, ne, we, diff (N m; > 0 = effort reduced with the exoskeleton).
    """
    means = inter_subject_means(df)
    cols = [c for c in means.columns if c.startswith(prefix)]
    recs = []
    for b in sorted(set(means.loc[ne].index) & set(means.loc[we].index)):
        for c in cols:
            n, w = float(means.loc[(ne, b), c]), float(means.loc[(we, b), c])
            recs.append({"block": b, "name": c[len(prefix):], "ne": n, "we": w, "diff": n - w})
    return pd.DataFrame.from_records(recs, columns=["block", "name", "ne", "we", "diff"])


def rm_anova(df: pd.DataFrame, depvar: str = "whole_body") -> pd.DataFrame | None:
    """Two-way RM ANOVA session x block, subjects random; None if < 2 complete subjects.

    Returns the statsmodels table (F Value, Num DF, Den DF, Pr > F) indexed by
    ``session``, ``block``, ``session:block``.
    """
    from statsmodels.stats.anova import AnovaRM

    n_cells = df["session"].nunique() * df["block"].nunique()
    complete = df.groupby("subject").size()
    complete = complete[complete == n_cells].index
    data = df[df.subject.isin(complete)]
    if len(complete) < 2 or df["session"].nunique() < 2 or df["block"].nunique() < 2:
        return None
    res = AnovaRM(data, depvar=depvar, subject="subject", within=["session", "block"]).fit()
    return res.anova_table
