"""How every exo graph node process runs (shared by the nodes of all packages).

`run_node` is the idiomatic rclpy `main()` (ros2/examples) written once: init, build the node,
spin until Ctrl-C / SIGTERM / an external shutdown, destroy, shut down. A node that cannot start
(a bad parameter, a port in use, an unreadable URDF: one of `startup_errors`) prints one line
`<name>: error: <message>` on stderr and the process exits with code 2, so `exo launch` names it.
An exception while spinning is a crash: it propagates (traceback, exit code 1), unless the
context was already shut down by a stop signal (a callback publishing during the shutdown).
"""
from __future__ import annotations

import sys
from typing import Callable

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node

from exo_runtime.gc_settle import settle

STARTUP_ERROR_EXIT = 2


def run_node(factory: Callable[[], Node], name: str, args: list[str] | None = None,
             startup_errors: tuple[type[BaseException], ...] = (),
             on_close: Callable[[Node], None] | None = None) -> int:
    """Run the node built by `factory` until stopped; returns the process exit code."""
    rclpy.init(args=args)
    try:
        node = factory()
    except (KeyboardInterrupt, ExternalShutdownException):  # stopped while starting
        rclpy.try_shutdown()
        return 0
    except startup_errors as exc:
        print(f"{name}: error: {exc}", file=sys.stderr, flush=True)
        rclpy.try_shutdown()
        return STARTUP_ERROR_EXIT
    settle()  # the start-up objects out of every later full collection (gc_settle)
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except Exception:
        if rclpy.ok():
            raise  # a real crash while running
        # SIGINT/SIGTERM shut the context down while a callback was still publishing
        # ("publisher's context is invalid"): that is a clean stop, not a failure
    finally:
        if on_close is not None:
            on_close(node)
        node.destroy_node()
        rclpy.try_shutdown()
    return 0
