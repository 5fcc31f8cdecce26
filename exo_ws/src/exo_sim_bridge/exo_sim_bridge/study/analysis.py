"""The virtual study's tables and report, on the analysis of ``exo analyze`` (``exo_bag.analysis``).

From the sessions' per-block efforts (``session.run_task``), per WE condition (a device, or a
device modelled differently by the estimator): the long table of NE + that condition (seed 003
eq. 18-19), for the **estimate** and for the **MuJoCo truth** of the same frames, then
``stats.table_one`` (Table I: ``100 (NE - WE) / NE`` of the inter-subject whole-body means per
block), ``stats.differences`` per joint (Fig. 9-11 bars) and per area, ``stats.rm_anova`` (two-way
repeated measures, session x block, subjects random; seed 003 §V), and a device comparison: the
reduction (%) per body area, ``100 sum_b (NE_b - WE_b) / sum_b NE_b`` over the blocks.

**Physics bound** (``legs_bound``): a device acting on the upper body (arms, trunk, pelvis belt)
cannot remove the legs' joint torques (the legs carry the whole weight, device included), so with
``e_legs`` the mean norm of the leg joints' torques alone in NE (MuJoCo truth), no such device
can reduce the whole-body effort of seed 003's metric by more than ``100 (1 - e_legs / e_wb)`` %.
"""
from __future__ import annotations

import html
from pathlib import Path

import numpy as np
import pandas as pd

AREAS = ("torso", "left_arm", "right_arm", "left_leg", "right_leg")


def _rows(results, label: str, which: str, session: str):
    from exo_bag.analysis.effort import BlockEffort

    rows = []
    for r in results:
        c = r["conditions"].get(label)
        if c is None:
            continue
        for b in c[which]:
            rows.append((r["subject"]["sid"], BlockEffort(session, int(b["block"]), int(b["n_frames"]),
                                                          float(b["whole_body"]), dict(b["area"]),
                                                          dict(b["joint_abs"]))))
    return rows


def condition_tables(results, label: str) -> dict:
    """Estimate and truth tables of one WE condition against NE (see module docstring)."""
    from exo_bag.analysis.stats import differences, effort_table, rm_anova, table_one

    out = {}
    for which in ("estimate", "truth"):
        ne = _rows(results, "NE", which, "NE")
        we = _rows(results, label, which, "WE")
        ne_subjects = {s for s, _ in we}
        df = effort_table([r for r in ne if r[0] in ne_subjects] + we)
        t1 = table_one(df)
        ad = differences(df, "area:")
        out[which] = {"df": df, "table1": t1, "joints": differences(df, "joint:"), "areas": ad,
                      "anova": rm_anova(df) if df.subject.nunique() >= 2 else None,
                      "area_reduction": _area_reduction(t1, ad)}
    return out


def _area_reduction(t1: pd.DataFrame, ad: pd.DataFrame) -> dict:
    """Reduction (%) over all blocks: whole body and per area."""
    red = {"whole_body": float(100 * (t1.ne_whole_body.sum() - t1.we_whole_body.sum()) / t1.ne_whole_body.sum())}
    for a in AREAS:
        sub = ad[ad.name == a]
        if len(sub):
            red[a] = float(100 * sub["diff"].sum() / sub["ne"].sum())
    return red


def table_one_side_by_side(tabs: dict) -> pd.DataFrame:
    """Table I of a condition: per block the estimate's and the truth's NE, WE (N m) and reduction (%)."""
    e, t = tabs["estimate"]["table1"], tabs["truth"]["table1"]
    df = pd.DataFrame({"block": e.block, "est_NE": e.ne_whole_body, "est_WE": e.we_whole_body,
                       "est_reduction_pct": e.reduction_pct, "truth_NE": t.ne_whole_body.values,
                       "truth_WE": t.we_whole_body.values, "truth_reduction_pct": t.reduction_pct.values})
    allrow = {"block": "all", "est_NE": e.ne_whole_body.mean(), "est_WE": e.we_whole_body.mean(),
              "truth_NE": t.ne_whole_body.mean(), "truth_WE": t.we_whole_body.mean()}
    allrow["est_reduction_pct"] = 100 * (allrow["est_NE"] - allrow["est_WE"]) / allrow["est_NE"]
    allrow["truth_reduction_pct"] = 100 * (allrow["truth_NE"] - allrow["truth_WE"]) / allrow["truth_NE"]
    return pd.concat([df, pd.DataFrame([allrow])], ignore_index=True)


def legs_bound(results) -> pd.DataFrame:
    """Per block, inter-subject means of the NE truth: whole body, legs alone, and the bound (%)."""
    recs = []
    for r in results:
        if "NE" not in r["conditions"]:
            continue
        legs = {int(k): v for k, v in r.get("truth_legs", {}).items()}
        for b in r["conditions"]["NE"]["truth"]:
            recs.append({"subject": r["subject"]["sid"], "block": int(b["block"]), "whole_body": b["whole_body"],
                         "legs": legs.get(int(b["block"]), np.nan)})
    if not recs:
        return pd.DataFrame(columns=["block", "whole_body", "legs", "bound_pct"])
    df = pd.DataFrame(recs).groupby("block")[["whole_body", "legs"]].mean().reset_index()
    df["bound_pct"] = 100 * (1 - df.legs / df.whole_body)
    return df


def analyze(results, out: Path, labels=None) -> dict:
    """All tables and figures of the study into ``out``; returns them (and ``report``: the HTML)."""
    from exo_bag.analysis.report import FIGURE_AREAS, plot_differences, plot_whole_body

    out.mkdir(parents=True, exist_ok=True)
    present = []
    for r in results:
        present += [k for k in r["conditions"] if k != "NE" and k not in present]
    labels = [x for x in (labels or present) if x in present]
    joint_area = {}
    for r in results:
        joint_area.update(r.get("joint_area", {}))
    tables, pngs, comparison = {}, {}, []
    for label in labels:
        tabs = condition_tables(results, label)
        tables[label] = tabs
        safe = label.replace(":", "_").replace("=", "-").replace(",", "_").replace(".", "")
        side = table_one_side_by_side(tabs)
        side.to_csv(out / f"table1_{safe}.csv", index=False)
        tabs["estimate"]["df"].to_csv(out / f"efforts_estimate_{safe}.csv", index=False)
        tabs["truth"]["df"].to_csv(out / f"efforts_truth_{safe}.csv", index=False)
        figs = []
        for which in ("estimate", "truth"):
            p = out / f"whole_body_{which}_{safe}.png"
            plot_whole_body(tabs[which]["table1"], p)
            figs.append(p)
            for name, areas in FIGURE_AREAS.items():
                title = {"diff_arms": "Arms (Fig. 9)", "diff_legs": "Legs (Fig. 10)",
                         "diff_torso": "Torso (Fig. 11)"}[name]
                p = out / f"{name}_{which}_{safe}.png"
                if plot_differences(tabs[which]["joints"], joint_area, areas, f"{label} {which}: {title}", p):
                    figs.append(p)
        pngs[label] = figs
        row = {"condition": label}
        for which in ("estimate", "truth"):
            for k, v in tabs[which]["area_reduction"].items():
                row[f"{which}:{k}"] = v
        comparison.append(row)
    comp = pd.DataFrame(comparison)
    comp.to_csv(out / "device_comparison.csv", index=False)
    bound = legs_bound(results)
    bound.to_csv(out / "physics_bound.csv", index=False)
    report = write_report(out, results, labels, tables, pngs, comp, bound)
    return {"tables": tables, "comparison": comp, "bound": bound, "report": report}


def _fmt(v):
    return f"{v:.2f}" if isinstance(v, (float, np.floating)) else str(v)


def write_report(out: Path, results, labels, tables, pngs, comp, bound) -> Path:
    from exo_bag.analysis.report import _img

    subjects = sorted({(r["subject"]["sid"], r["subject"]["height"], r["subject"]["mass"]) for r in results})
    parts = ["<!doctype html><html><head><meta charset='utf-8'><title>exo study</title>",
             "<style>body{font-family:sans-serif;max-width:1200px;margin:auto}table{border-collapse:collapse}"
             "td,th{border:1px solid #999;padding:2px 6px;text-align:right}img{max-width:100%}</style></head><body>",
             "<h1>Virtual NE/WE study (seed 003 &sect;V): estimate vs MuJoCo truth</h1>",
             f"<p>{len(subjects)} simulated subjects (height, mass): "
             + ", ".join(f"{s} ({h:.3f} m, {m:.1f} kg)" for s, h, m in subjects) + ". "
             f"{len(results)} sessions. Seed 003 Table I: 66, 74, 86, 77, 84 % (blocks 1-5).</p>",
             "<h2>Device comparison: effort reduction (%) over all blocks, per body area</h2>",
             "<p>estimate:AREA is the estimator's, truth:AREA MuJoCo's, 100 (NE - WE) / NE.</p>",
             comp.to_html(index=False, float_format=_fmt),
             "<h2>Physics bound (NE truth)</h2><p>Mean whole-body and legs-only effort (N m) and the largest "
             "whole-body reduction a device acting on the upper body could give: 100 (1 - legs / whole body).</p>",
             bound.to_html(index=False, float_format=_fmt)]
    for label in labels:
        tabs = tables[label]
        parts += [f"<h2>{html.escape(label)}</h2>", "<h3>Table I: whole-body effort per block, estimate and truth</h3>",
                  table_one_side_by_side(tabs).to_html(index=False, float_format=_fmt)]
        for which in ("estimate", "truth"):
            an = tabs[which]["anova"]
            parts.append(f"<h3>ANOVA ({which}): two-way repeated measures, session x block, subjects random</h3>")
            parts.append(an.to_html(float_format=lambda v: f"{v:.4g}") if an is not None else
                         "<p>not computed: it needs at least two subjects and two blocks with every cell.</p>")
            ad = tabs[which]["areas"]
            parts += [f"<h3>Per-area NE - WE ({which}, N m)</h3>",
                      ad.pivot(index="name", columns="block", values="diff").to_html(float_format=_fmt)]
        parts += ["<h3>Figures (Fig. 7, 9-11 style)</h3>"] + [_img(p) for p in pngs[label]]
    t = pd.DataFrame([{"session": r["key"], "frames": r["frames"], **{k: round(v, 2) for k, v in r["timing"].items()}}
                      for r in results])
    parts += ["<h2>Sessions (wall times in s)</h2>", t.to_html(index=False), "</body></html>"]
    path = out / "report.html"
    path.write_text("\n".join(parts), "utf8")
    return path
