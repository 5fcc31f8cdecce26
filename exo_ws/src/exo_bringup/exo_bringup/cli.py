"""`exo`: the project's command line (ROS 2's `ros2 launch/topic/bag` are not on the registry).

Each subcommand lives in the module that owns its concept and is imported lazily, so
`exo launch` does not pay for Pinocchio and `exo estimate` does not start ROS.
Every subcommand module exposes `main(argv: list[str]) -> int`.
"""
from __future__ import annotations

import importlib
import sys

SUBCOMMANDS: dict[str, tuple[str, str]] = {
    "launch": ("exo_bringup.graph_tools.launcher", "start the nodes of a profile YAML"),
    "topics": ("exo_bringup.graph_tools.topics", "list topics with types and rates"),
    "echo": ("exo_bringup.graph_tools.echo", "print the messages of a topic"),
    "estimate": ("exo_estimation.estimation.batch", "batch joint-torque estimation of a case .npz"),
    "make-case": ("exo_estimation.estimation.case_generator", "generate a synthetic estimator case .npz"),
    "make-model": ("exo_estimation.model.subjects", "a 48-DoF human URDF from height and mass"),
    "simulate": ("exo_sim_bridge.sim.session", "simulated overhead session -> estimator case .npz"),
    "reestimate": ("exo_bag.reestimate", "re-run human_state + estimator over a bag"),
    "recover-bag": ("exo_bag.recover", "make a killed recorder's bag readable again"),
    "bag": ("exo_bag.bag_cli", "bag tools: exo bag info BAG [--json] (topics, counts, what decodes)"),
    "import-mvnx": ("exo_bag.import_mvnx", "a real Xsens MVNX recording as a bag of the graph's topics"),
    "analyze": ("exo_bag.analysis.report", "NE/WE effort analysis report from bags"),
    "wexos-study": ("exo_sim_bridge.wexos.study", "simulated W-EXOS assist / no-assist study"),
    "study": ("exo_sim_bridge.study.runner", "virtual multi-subject NE/WE study on Dask (Table I per device)"),
    "demo": ("exo_bringup.demo", "the simulated overhead session end to end"),
    "view": ("exo_viz.view.app", "the subject live in a web page (or a bag replayed)"),
}


def _usage() -> str:
    lines = ["usage: exo COMMAND [ARGS...]", "", "commands:"]
    lines += [f"  {name:<12} {doc}" for name, (_, doc) in SUBCOMMANDS.items()]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in ("-h", "--help", "help"):
        print(_usage())
        return 0 if argv else 2
    name, rest = argv[0], argv[1:]
    if name not in SUBCOMMANDS:
        print(f"exo: unknown command '{name}'\n\n{_usage()}", file=sys.stderr)
        return 2
    module = importlib.import_module(SUBCOMMANDS[name][0])
    try:
        return int(module.main(rest) or 0)
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
