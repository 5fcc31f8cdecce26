"""`exo wexos-study`: simulated assist / no-assist Flight Simulator study (seed 001 §4.5.2, §4.6.2).

For each simulated subject (parameters drawn from a seeded generator, `SubjectParams.sample`)
one session per condition (the same target seed in both, so trial k of both conditions
starts from the same random draws). Per trial the features of `features.FEATURES`; per
subject the median over trials; across subjects the two-sided Wilcoxon signed-rank test
(scipy.stats.wilcoxon) on the paired subject medians, and also on the paired trials
(subject x target), as the seed does "across all repetitions". Outputs in --out: trials.csv,
subjects.csv, tests.csv, boxplot PNGs, summary.txt, summary.html. Seed figures for comparison:
PS orientation error median 3.2 deg (assist) vs 6.2 deg (no assist), p < 0.01.
"""
from __future__ import annotations

import argparse
import html
import os
import time

import numpy as np

from exo_control.game.flight import FlightParams
from exo_sim_bridge.wexos.features import FEATURES, trial_features
from exo_sim_bridge.wexos.session import run_session
from exo_sim_bridge.wexos.subject import SubjectParams

TESTED = ("mean_err_ps_deg", "mean_err_rud_units", "std_ps_deg", "std_rud_deg", "max_vel_j1_deg_s",
          "max_vel_j2_deg_s", "duration_s", "max_grasp_n", "mean_abs_assist_j1_nm", "mean_abs_assist_j2_nm")


def run_study(n_subjects: int = 13, n_targets: int = 20, seed: int = 0, progress=print) -> dict:
    """Simulate the study; returns {"trials": list[dict], "subjects": list[dict], "tests": list[dict]}."""
    import scipy.stats as st
    rng = np.random.default_rng(seed)
    trials, subjects = [], []
    for s in range(1, n_subjects + 1):
        sp = SubjectParams.sample(rng)
        game = FlightParams(n_targets=n_targets, seed=seed * 1000 + s)
        for cond, assist in (("assist", True), ("no_assist", False)):
            t0 = time.time()
            rec = run_session(sp, assist, game, seed=seed * 1000 + s)
            rows = trial_features(rec)
            for r in rows:
                r.update(subject=s, condition=cond)
            trials += rows
            med = {k: float(np.median([r[k] for r in rows])) for k in FEATURES if k != "result"}
            med.update(subject=s, condition=cond, hits=sum(r["result"] == 1 for r in rows))
            subjects.append(med)
            if progress:
                progress(f"subject {s:2d}/{n_subjects} {cond:9s}: {len(rows)} trials, PS error median "
                         f"{med['mean_err_ps_deg']:.2f} deg ({time.time() - t0:.1f} s)")
    tests = []
    for k in TESTED:
        a = np.array([r[k] for r in subjects if r["condition"] == "assist"])
        b = np.array([r[k] for r in subjects if r["condition"] == "no_assist"])
        ta = np.array([r[k] for r in trials if r["condition"] == "assist"])
        tb = np.array([r[k] for r in trials if r["condition"] == "no_assist"])
        n = min(len(ta), len(tb))
        p_s = _wilcoxon(st, a, b)
        p_t = _wilcoxon(st, ta[:n], tb[:n])
        tests.append({"feature": k, "median_assist": float(np.median(a)), "median_no_assist": float(np.median(b)),
                      "p_subjects": p_s, "p_trials": p_t, "n_subjects": len(a), "n_trial_pairs": n})
    return {"trials": trials, "subjects": subjects, "tests": tests}


def _wilcoxon(st, a, b) -> float:
    if len(a) < 2 or np.allclose(a, b):
        return 1.0
    return float(st.wilcoxon(a, b, alternative="two-sided").pvalue)


def _write_csv(path, rows, keys):
    with open(path, "w") as fh:
        fh.write(",".join(keys) + "\n")
        for r in rows:
            fh.write(",".join(f"{r[k]:.6g}" if isinstance(r[k], float) else str(r[k]) for k in keys) + "\n")


def write_report(result: dict, out: str) -> list:
    """CSV, PNG box plots and a summary in `out`; returns the written paths."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(out, exist_ok=True)
    paths = []
    keys = ["subject", "condition", "target", *FEATURES]
    _write_csv(os.path.join(out, "trials.csv"), result["trials"], keys)
    _write_csv(os.path.join(out, "subjects.csv"), result["subjects"],
               ["subject", "condition", "hits", *[k for k in FEATURES if k != "result"]])
    _write_csv(os.path.join(out, "tests.csv"), result["tests"],
               ["feature", "median_assist", "median_no_assist", "p_subjects", "p_trials", "n_subjects", "n_trial_pairs"])
    paths += [os.path.join(out, f) for f in ("trials.csv", "subjects.csv", "tests.csv")]
    for k in TESTED:
        fig, ax = plt.subplots(figsize=(4, 3.5))
        data = [[r[k] for r in result["trials"] if r["condition"] == c] for c in ("assist", "no_assist")]
        ax.boxplot(data)
        ax.set_xticks([1, 2], ["assist", "no assist"])
        p = next(t for t in result["tests"] if t["feature"] == k)
        ax.set_title(f"{k}\np(subjects)={p['p_subjects']:.3g}  p(trials)={p['p_trials']:.3g}", fontsize=8)
        fig.tight_layout()
        path = os.path.join(out, f"box_{k}.png")
        fig.savefig(path, dpi=80)
        plt.close(fig)
        paths.append(path)
    lines = summary_lines(result)
    with open(os.path.join(out, "summary.txt"), "w") as fh:
        fh.write("\n".join(lines) + "\n")
    with open(os.path.join(out, "summary.html"), "w") as fh:
        fh.write("<html><body><h1>W-EXOS simulated study</h1><pre>" + html.escape("\n".join(lines)) + "</pre>")
        fh.write("".join(f'<img src="box_{k}.png">' for k in TESTED) + "</body></html>\n")
    return paths + [os.path.join(out, "summary.txt"), os.path.join(out, "summary.html")]


def summary_lines(result: dict) -> list:
    n = len({r["subject"] for r in result["subjects"]})
    lines = [f"W-EXOS simulated study: {n} subjects, assist vs no-assist, two-sided Wilcoxon signed-rank",
             f"{'feature':26s} {'assist':>10s} {'no_assist':>10s} {'p_subj':>9s} {'p_trials':>9s}"]
    for t in result["tests"]:
        lines.append(f"{t['feature']:26s} {t['median_assist']:10.3f} {t['median_no_assist']:10.3f} "
                     f"{t['p_subjects']:9.2g} {t['p_trials']:9.2g}")
    lines.append("seed 001 §4.6.2: PS orientation error median 3.2 deg (assist) vs 6.2 deg (no assist), p < 0.01")
    return lines


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="exo wexos-study", description=__doc__.splitlines()[0])
    ap.add_argument("--subjects", type=int, default=13)
    ap.add_argument("--targets", type=int, default=20)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default="wexos_study")
    a = ap.parse_args(argv)
    if a.subjects < 1 or a.targets < 1:
        ap.error("--subjects and --targets must be >= 1")
    res = run_study(a.subjects, a.targets, a.seed)
    paths = write_report(res, a.out)
    print("\n".join(summary_lines(res)))
    print(f"wrote {len(paths)} files to {a.out}")
    return 0
