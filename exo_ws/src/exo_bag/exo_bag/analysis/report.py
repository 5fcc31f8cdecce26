"""`exo analyze BAG... --out DIR`: the NE/WE study report (seed 003 §V, Table I, Fig. 7, 9-11).

Per bag: the ``joint_torques`` topic (exo_msgs/JointTorques: joint_names, torque, body_area,
session) and ``game/status`` (exo_msgs/GameStatus) are read; the subject comes from the bag's
custom data ``subject`` (else the bag directory name). Each bag may hold one session or both.
Writes into DIR: ``efforts.csv`` (per subject/session/block), ``table1.csv`` (reductions),
``joint_differences.csv``, ``area_differences.csv``, ``anova.csv`` (several subjects),
``whole_body.png`` (Fig. 7 style), ``diff_arms.png``, ``diff_legs.png``, ``diff_torso.png``
(Fig. 9-11 style: NE - WE per joint and block, green = reduction, red = increase) and
``report.html`` embedding them. Progress goes to stderr.
"""
from __future__ import annotations

import argparse
import base64
import html
import sys
from pathlib import Path

import numpy as np

from ..reader import BagReader
from ..errors import AnalysisError, BagError
from .effort import StatusSeries, TorqueSeries, block_efforts
from .stats import differences, effort_table, rm_anova, session_table, table_one

FIGURE_AREAS = {"diff_arms": ("left_arm", "right_arm"), "diff_legs": ("left_leg", "right_leg"),
                "diff_torso": ("torso",)}


def _stamp(header, fallback: int) -> int:
    ns = int(header.stamp.sec) * 10**9 + int(header.stamp.nanosec)
    return ns if ns > 0 else fallback


def load_bag(path: str | Path, torques_topic: str, status_topic: str, progress=None):
    """(subject, TorqueSeries, StatusSeries, bag session) of one bag."""
    reader = BagReader(path)
    subject = reader.custom_data.get("subject") or Path(path).name
    stamps, torques, sessions, names, areas = [], [], [], None, None
    st_stamps, st_session, st_block, st_phase = [], [], [], []
    total = reader.counts.get("/" + torques_topic.lstrip("/"), 0)
    for k, m in enumerate(reader.messages([torques_topic, status_topic])):
        msg = m.decode()
        if m.msgtype == "exo_msgs/msg/GameStatus":
            st_stamps.append(_stamp(msg.header, m.timestamp))
            st_session.append(msg.session)
            st_block.append(msg.block)
            st_phase.append(msg.phase)
            continue
        if names is None:
            names, areas = list(msg.joint_names), list(msg.body_area)
        elif list(msg.joint_names) != names:
            raise AnalysisError(f"{path}: {torques_topic} frame {len(stamps)}: joint_names changed within the bag")
        if len(msg.torque) != len(names):
            raise AnalysisError(f"{path}: {torques_topic} frame {len(stamps)}: {len(msg.torque)} torques "
                                f"for {len(names)} joint_names")
        stamps.append(_stamp(msg.header, m.timestamp))
        torques.append(np.asarray(msg.torque, dtype=float))
        sessions.append(msg.session)
        if progress and total and len(stamps) % 5000 == 0:
            progress(f"  {Path(path).name}: {len(stamps)}/{total} frames")
    if not stamps:
        raise AnalysisError(f"{path}: no messages on {torques_topic}")
    if not st_stamps:
        raise AnalysisError(f"{path}: no messages on {status_topic}: cannot segment into blocks")
    series = TorqueSeries(np.array(stamps), names, areas, np.array(torques), sessions)
    status = StatusSeries(np.array(st_stamps), st_session, np.array(st_block), np.array(st_phase))
    return subject, series, status, reader.custom_data.get("session", "")


def _bar_colors(values):
    return ["tab:green" if v >= 0 else "tab:red" for v in values]


def plot_whole_body(t1, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(t1.block, t1.ne_whole_body, "o-", color="tab:orange", label="NE")
    ax.plot(t1.block, t1.we_whole_body, "o-", color="tab:green", label="WE")
    for b, n, r in zip(t1.block, t1.ne_whole_body, t1.reduction_pct):
        ax.annotate(f"{r:.0f}%", (b, n), textcoords="offset points", xytext=(0, 6), ha="center")
    ax.set_xlabel("block")
    ax.set_ylabel("inter-subject mean ||tau_wb|| [N m]")
    ax.set_xticks(list(t1.block))
    ax.legend()
    ax.set_title("Whole-body effort per block (seed 003 Fig. 7)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_differences(jd, joint_area: dict[str, str], areas, title: str, path: Path) -> bool:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    sub = jd[jd.name.map(lambda j: joint_area.get(j) in areas)]
    if sub.empty:
        return False
    joints = list(dict.fromkeys(sub.name))
    blocks = sorted(sub.block.unique())
    width = 0.8 / len(blocks)
    fig, ax = plt.subplots(figsize=(max(6, 0.45 * len(joints) * max(1, len(blocks) / 3)), 4.5))
    x = np.arange(len(joints))
    for i, b in enumerate(blocks):
        vals = [float(sub[(sub.name == j) & (sub.block == b)]["diff"].iloc[0]) for j in joints]
        ax.bar(x + (i - (len(blocks) - 1) / 2) * width, vals, width, color=_bar_colors(vals),
               edgecolor="black", linewidth=0.3)
    ax.axhline(0, color="black", linewidth=0.6)
    ax.set_xticks(x)
    ax.set_xticklabels(joints, rotation=70, ha="right", fontsize=7)
    ax.set_ylabel("NE - WE mean |tau| [N m]")
    ax.set_title(f"{title}: green = reduction, red = increase ({len(blocks)} blocks per joint)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def _img(path: Path) -> str:
    data = base64.b64encode(path.read_bytes()).decode("ascii")
    return f'<figure><img src="data:image/png;base64,{data}" alt="{path.name}"><figcaption>{path.name}</figcaption></figure>'


def write_html(out: Path, bags, t1, ad, anova, pngs) -> Path:
    parts = ["<!doctype html><html><head><meta charset='utf-8'><title>exo analyze</title>",
             "<style>body{font-family:sans-serif;max-width:1100px;margin:auto}table{border-collapse:collapse}"
             "td,th{border:1px solid #999;padding:2px 6px;text-align:right}img{max-width:100%}</style></head><body>",
             "<h1>Joint effort NE vs WE (seed 003 &sect;V)</h1>",
             "<p>Bags: " + ", ".join(html.escape(str(b)) for b in bags) + "</p>",
             "<h2>Table I: whole-body effort reduction per block</h2>",
             t1.to_html(index=False, float_format=lambda v: f"{v:.4f}")]
    if anova is not None:
        parts += ["<h2>Two-way repeated-measures ANOVA (session x block, subjects random)</h2>",
                  anova.to_html(float_format=lambda v: f"{v:.4g}")]
    else:
        parts.append("<p>ANOVA not computed: it needs at least two subjects with every session x block.</p>")
    parts += ["<h2>Per-area NE - WE differences [N m]</h2>",
              ad.pivot(index="name", columns="block", values="diff").to_html(float_format=lambda v: f"{v:.4f}"),
              "<h2>Figures</h2>"] + [_img(p) for p in pngs] + ["</body></html>"]
    path = out / "report.html"
    path.write_text("\n".join(parts), "utf8")
    return path


def analyze(bags, out: Path, torques_topic="joint_torques", status_topic="game/status",
            ne="NE", we="WE", progress=None) -> dict:
    """Run the analysis; return the tables and written paths (used by ``main`` and tests)."""
    out.mkdir(parents=True, exist_ok=True)
    rows, joint_area = [], {}
    for i, bag in enumerate(bags, 1):
        if progress:
            progress(f"[{i}/{len(bags)}] reading {bag}")
        subject, series, status, bag_session = load_bag(bag, torques_topic, status_topic, progress)
        joint_area.update(zip(series.joint_names, series.body_area))
        blocks = block_efforts(series, status, default_session=bag_session)
        if progress:
            progress(f"  subject {subject}: {len(series.stamps)} frames, "
                     + ", ".join(f"{b.session}/block {b.block} ({b.n_frames})" for b in blocks))
        rows += [(subject, b) for b in blocks]
    df = effort_table(rows)
    present = sorted(set(df.session))
    if not (ne in present and we in present):
        return _one_session_report(bags, out, df, present, ne, we, progress)
    t1 = table_one(df, ne, we)
    jd = differences(df, "joint:", ne, we)
    jd.insert(2, "area", jd.name.map(joint_area))
    ad = differences(df, "area:", ne, we)
    anova = rm_anova(df)
    df.to_csv(out / "efforts.csv", index=False)
    t1.to_csv(out / "table1.csv", index=False)
    jd.to_csv(out / "joint_differences.csv", index=False)
    ad.to_csv(out / "area_differences.csv", index=False)
    if anova is not None:
        anova.to_csv(out / "anova.csv")
    pngs = [out / "whole_body.png"]
    plot_whole_body(t1, pngs[0])
    for name, areas in FIGURE_AREAS.items():
        title = {"diff_arms": "Arms (Fig. 9)", "diff_legs": "Legs (Fig. 10)", "diff_torso": "Torso (Fig. 11)"}[name]
        if plot_differences(jd, joint_area, areas, title, out / f"{name}.png"):
            pngs.append(out / f"{name}.png")
    report = write_html(out, bags, t1, ad, anova, pngs)
    return {"efforts": df, "table1": t1, "joint_differences": jd, "area_differences": ad,
            "anova": anova, "pngs": pngs, "report": report}


def _one_session_report(bags, out: Path, df, present, ne: str, we: str, progress) -> dict:
    """Bags of one session only (e.g. ``exo demo --sessions WE``): the per-block efforts of each
    session present, and a note that Table I and the NE - WE differences need both sessions."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    missing = [s for s in (ne, we) if s not in present]
    note = (f"only session(s) {', '.join(present)} in the bags: Table I, the NE - WE differences and "
            f"the ANOVA need both {ne} and {we} (missing: {', '.join(missing)})")
    if progress:
        progress(f"exo analyze: note: {note}")
    tables = {s: session_table(df, s) for s in present}
    df.to_csv(out / "efforts.csv", index=False)
    parts = ["<!doctype html><html><head><meta charset='utf-8'><title>exo analyze</title></head><body>",
             "<h1>Joint effort per block (seed 003 &sect;V)</h1>",
             "<p>Bags: " + ", ".join(html.escape(str(b)) for b in bags) + "</p>",
             f"<p><b>Note:</b> {html.escape(note)}.</p>"]
    pngs = []
    for s, t in tables.items():
        t.to_csv(out / f"session_{s}.csv", index=False)
        parts += [f"<h2>Session {html.escape(s)}: mean effort per block [N m]</h2>",
                  t.to_html(index=False, float_format=lambda v: f"{v:.4f}")]
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.plot(t.block, t.whole_body, "o-", label=f"{s} whole body")
        ax.set_xlabel("block")
        ax.set_ylabel("inter-subject mean ||tau_wb|| [N m]")
        ax.set_xticks(list(t.block))
        ax.legend()
        fig.tight_layout()
        path = out / f"whole_body_{s}.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        pngs.append(path)
    parts += [_img(p) for p in pngs] + ["</body></html>"]
    report = out / "report.html"
    report.write_text("\n".join(parts), "utf8")
    return {"efforts": df, "table1": None, "sessions": tables, "note": note, "pngs": pngs, "report": report}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="exo analyze", description=__doc__.splitlines()[0])
    ap.add_argument("bags", nargs="+", help="bag directories (NE and WE sessions, one or many subjects)")
    ap.add_argument("--out", required=True, help="output directory")
    ap.add_argument("--torques-topic", default="joint_torques")
    ap.add_argument("--status-topic", default="game/status")
    ap.add_argument("--ne", default="NE", help="session label without exoskeleton")
    ap.add_argument("--we", default="WE", help="session label with exoskeleton")
    args = ap.parse_args(argv)

    def progress(msg: str) -> None:
        print(msg, file=sys.stderr, flush=True)

    try:
        res = analyze(args.bags, Path(args.out), args.torques_topic, args.status_topic, args.ne, args.we, progress)
    except (AnalysisError, BagError) as exc:
        print(f"exo analyze: {exc}", file=sys.stderr)
        return 1
    if res["table1"] is None:
        for name, table in res["sessions"].items():
            print(f"session {name}:")
            print(table.to_string(index=False))
    else:
        print(res["table1"].to_string(index=False))
    print(f"report: {res['report']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
