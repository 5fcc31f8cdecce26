"""`exo demo` (temporary): run profiles/demo_dataflow.yaml for a few seconds and print the rates seen.

Starts the synthetic IMU publisher and the rate listener through the launcher, stops them with
SIGINT after ``--duration`` s (default 5) and prints the rates the listener reported. Exit code
0 when data flowed and both nodes stopped cleanly. To be replaced by the simulated overhead
session.
"""
from __future__ import annotations

import argparse
import re
import statistics
import sys
from pathlib import Path

from .graph_tools.errors import GraphToolError
from .graph_tools.launcher import launch
from .graph_tools.rate import RATE_LINE_PATTERN

#: the profiles/ folder at the top of the repository (exo_sim_bridge is symlink-installed)
PROFILE = Path(__file__).resolve().parents[4] / "profiles" / "demo_dataflow.yaml"


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(prog="exo demo", description=__doc__.splitlines()[0])
    p.add_argument("--duration", type=float, default=5.0, metavar="S", help="s to run (default 5)")
    p.add_argument("--profile", type=Path, default=PROFILE, help="profile to run (default: demo_dataflow)")
    args = p.parse_args(argv)
    pattern = re.compile(RATE_LINE_PATTERN)
    rates: dict[str, list[float]] = {}

    def on_line(node: str, line: str) -> None:
        m = pattern.search(line)
        if m:
            rates.setdefault(f"{m['topic']} (seen by {node})", []).append(float(m["hz"]))

    try:
        result = launch(args.profile, duration=args.duration, on_line=on_line)
    except GraphToolError as exc:
        print(f"exo demo: error: {exc}", file=sys.stderr)
        return 2
    print("\nexo demo: rates seen")
    for topic, values in rates.items():
        print(f"  {topic}: median {statistics.median(values):.2f} Hz over {len(values)} reports"
              f" (min {min(values):.2f}, max {max(values):.2f})")
    if not rates:
        print("  none: no data flowed", file=sys.stderr)
        return 1
    return result.exit_code
