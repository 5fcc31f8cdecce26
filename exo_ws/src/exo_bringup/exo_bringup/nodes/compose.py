"""compose: several graph nodes in one process, one executor, a direct hand-off between them.

    compose PACKAGE/EXECUTABLE[=NAME] ... --ros-args [--params-file F ...] [-r DEFAULT:__node:=NAME ...]

Each component is a node of the graph named by its package and executable (what a profile
lists); its class comes from `COMPONENTS`. They are built in the order given (the publishers of
an upstream node exist before its downstream subscribers are decided), joined by an
`exo_runtime.composition.LocalBus` (messages handed over as objects, no serialization; DDS only
towards other processes), and spun by one executor (`exo_runtime.node_runner.default_executor`: rclpy's EventsExecutor unless
``EXO_EXECUTOR=single``). The ROS arguments are the
process's: parameter files are shared (each node reads its own section), node-specific
remappings take the node's default name as prefix (`human_state:__node:=hs`), which is how
`exo launch` writes them for a profile's `one_process:` list.

Exit codes as the single nodes: 2 when a component cannot start (its name in the message), 1 if
a component failed while running, 0 on a clean stop (Ctrl-C / SIGTERM).
"""
from __future__ import annotations

import importlib
import sys
from dataclasses import dataclass

STARTUP_ERROR_EXIT = 2


@dataclass(frozen=True)
class Component:
    module: str
    cls: str
    on_close: str = ""   # function(node) of the module, called at the end (reports, sockets)
    default_name: str = ""


#: The composable nodes of the graph: (package, executable) -> class.
COMPONENTS = {
    ("exo_sim_bridge", "sim_human"): Component("exo_sim_bridge.nodes.sim_human", "SimHuman", "", "sim_human"),
    ("exo_estimation", "xsens_ingest"): Component("exo_estimation.nodes.xsens_ingest", "XsensIngest", "_close",
                                                  "xsens_ingest"),
    ("exo_estimation", "insole_ingest"): Component("exo_estimation.nodes.insole_ingest", "InsoleIngest", "_close",
                                                   "insole_ingest"),
    ("exo_estimation", "human_state"): Component("exo_estimation.nodes.human_state", "HumanStateNode", "_report",
                                                 "human_state"),
    ("exo_estimation", "torque_estimator"): Component("exo_estimation.nodes.torque_estimator", "TorqueEstimatorNode",
                                                      "_report", "torque_estimator"),
    ("exo_control", "exo_injection"): Component("exo_control.nodes.exo_injection", "ExoInjection", "",
                                                "exo_injection"),
    ("exo_control", "paexo_injection"): Component("exo_control.nodes.paexo_injection", "PaexoInjection", "",
                                                  "paexo_injection"),
    ("exo_control", "game_targets"): Component("exo_control.nodes.game_targets", "GameTargets", "", "game_targets"),
    ("exo_viz", "human_viz"): Component("exo_viz.nodes.human_viz", "HumanViz", "", "human_viz"),
}


def component(package: str, executable: str) -> Component:
    try:
        return COMPONENTS[(package, executable)]
    except KeyError:
        known = ", ".join(f"{p}/{e}" for p, e in COMPONENTS)
        raise ValueError(f"{package}/{executable} cannot run in one process (composable nodes: {known})") from None


def _startup_errors():
    """The exceptions that mean "cannot start" for the graph's nodes."""
    from exo_runtime.parameters import ParameterError

    errs = [ParameterError, OSError]
    for mod, name in (("exo_estimation.errors", "ExoEstimationError"), ("exo_control.errors", "ExoControlError"),
                      ("exo_sim_bridge.errors", "ExoSimBridgeError"), ("exo_viz.errors", "VizError"),
                      ("exo_estimation.nodes.xsens_ingest", "StartupError"),
                      ("exo_estimation.nodes.insole_ingest", "StartupError")):
        try:
            errs.append(getattr(importlib.import_module(mod), name))
        except (ImportError, AttributeError):
            pass
    return tuple(errs)


def main(args: list[str] | None = None) -> int:
    import rclpy
    from rclpy.executors import ExternalShutdownException

    from exo_runtime.composition import LocalBus
    from exo_runtime.node_runner import bounded_teardown, enable_stack_dumps

    enable_stack_dumps()  # `kill -USR1`: where the process is (exo launch asks before it kills)

    argv = list(sys.argv[1:] if args is None else args)
    split = argv.index("--ros-args") if "--ros-args" in argv else len(argv)
    names, ros_args = argv[:split], argv[split:]
    if not names:
        print("compose: error: no component (give PACKAGE/EXECUTABLE ...)", file=sys.stderr)
        return STARTUP_ERROR_EXIT
    try:
        comps = [component(*n.split("=", 1)[0].split("/", 1)) for n in names]
    except (ValueError, TypeError) as exc:
        print(f"compose: error: {exc}", file=sys.stderr)
        return STARTUP_ERROR_EXIT
    rclpy.init(args=["compose", *ros_args])
    bus = LocalBus().activate()
    nodes, closers = [], []
    try:
        for spec, comp in zip(names, comps):
            cls = getattr(importlib.import_module(comp.module), comp.cls)
            try:
                node = cls()
            except _startup_errors() as exc:
                print(f"{comp.default_name}: error: {exc}", file=sys.stderr, flush=True)
                return STARTUP_ERROR_EXIT
            nodes.append(node)
            closers.append(getattr(importlib.import_module(comp.module), comp.on_close) if comp.on_close else None)
        how = bus.finalize()
        print("compose: " + ", ".join(n.get_name() for n in nodes) + " in one process; in-process topics: "
              + (", ".join(sorted(t for t, h in how.items() if h == "local")) or "none"), flush=True)
        from exo_runtime.gc_settle import settle
        settle()  # the components' start-up objects out of every later full collection
        from exo_runtime.node_runner import default_executor
        executor = default_executor()
        for n in nodes:
            executor.add_node(n)
        try:
            while rclpy.ok():
                executor.spin_once(timeout_sec=0.2)
        except (KeyboardInterrupt, ExternalShutdownException):
            pass
        except Exception:
            if rclpy.ok():
                raise
        failed = any(getattr(n, "failed", False) for n in nodes)
        return 1 if failed else 0
    except (KeyboardInterrupt, ExternalShutdownException):
        return 0
    finally:
        for n, close in zip(nodes, closers):
            if close is not None:
                try:
                    close(n)
                except Exception as exc:  # noqa: BLE001 - one node's report must not hide the others'
                    print(f"{n.get_name()}: error while closing: {exc}", file=sys.stderr, flush=True)
        print(f"compose: {bus.delivered} messages handed over in process", flush=True)

        def teardown() -> None:
            for n in nodes:
                n.destroy_node()
            bus.deactivate()
            rclpy.try_shutdown()
        bounded_teardown("compose", teardown)


if __name__ == "__main__":
    sys.exit(main())
