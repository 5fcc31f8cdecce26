"""How every exo graph node process runs (shared by the nodes of all packages).

`run_node` is the idiomatic rclpy `main()` (ros2/examples) written once: init, build the node,
settle the garbage collector (`gc_settle`), spin until Ctrl-C / SIGTERM / an external shutdown
(or until the node says it is `finished`), close, destroy, shut down.
- A node that cannot start (a bad parameter, a port in use, an unreadable URDF: one of
  `startup_errors`) prints one line `<name>: error: <message>` on stderr and the process exits with
  code 2, so `exo launch` names it.
- An exception while spinning is a crash: it propagates (traceback, exit code 1), unless the
  context was already shut down by a stop signal (a callback publishing during the shutdown).
- Stopping is bounded (`bounded_teardown`, also used by exo_bringup's `compose`). `on_close` (the
  node's report, its files flushed) always runs. The rclpy
  and middleware teardown that follows gets `TEARDOWN_LIMIT_S`; if it has not returned by then,
  the process prints where it is blocked (every thread's stack) and exits 0, since nothing is
  left to save. If even that cannot run (a call blocking while it holds the interpreter lock),
  `faulthandler` dumps the stacks and exits 1 one second later. A stuck node can also be asked
  where it is at any time: `kill -USR1 <pid>` prints every thread's stack on stderr. `exo launch`
  does that before it kills a node that did not stop in time.
"""
from __future__ import annotations

import faulthandler
import os
import signal
import sys
import threading
from typing import Callable

import rclpy
from rclpy.executors import Executor, ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node

from exo_runtime.gc_settle import settle

STARTUP_ERROR_EXIT = 2
TEARDOWN_LIMIT_S = 3.0
SPIN_PERIOD_S = 0.2  # how often the loop checks `finished` (a message or timer wakes it sooner)


def enable_stack_dumps() -> None:
    """`kill -USR1 <pid>` prints every thread's Python stack on stderr (the process goes on)."""
    try:
        faulthandler.register(signal.SIGUSR1, file=sys.stderr, all_threads=True)
    except (AttributeError, ValueError, OSError):  # no SIGUSR1 on this platform, or stderr closed
        pass


#: measured 2026-12-17 (bench_latency --executors events,single, separate deployment at 60 Hz,
#: both in the same run): torque_estimator 61 % of a core with the SingleThreadedExecutor, 29 %
#: with the EventsExecutor.
#: The Python executor rebuilds its wait set (every subscription, timer, service and QoS event
#: handler of the node) on each wake-up: ~1 ms a wake-up for the estimator (py-spy: half its CPU).
EXECUTORS = ("events", "single")


def default_executor(kind: str | None = None) -> Executor:
    """A node process's executor: ``"events"``, rclpy's EventsExecutor (C++, one event queue: no
    wait set rebuilt per callback), or ``"single"``, the SingleThreadedExecutor. `kind` None: the
    environment's ``EXO_EXECUTOR`` (default events). Both are spun by `run_node`'s loop of
    `spin_once` (EventsExecutor.spin() does not return on SIGINT)."""
    kind = kind or os.environ.get("EXO_EXECUTOR", "events")
    if kind not in EXECUTORS:
        raise ValueError(f"EXO_EXECUTOR / executor: expected one of {EXECUTORS}, got {kind!r}")
    if kind == "events":
        try:
            from rclpy.experimental import EventsExecutor
        except ImportError:  # pragma: no cover - an rclpy without it (before 7.1)
            return SingleThreadedExecutor()
        return EventsExecutor()
    return SingleThreadedExecutor()


def run_node(factory: Callable[[], Node], name: str, args: list[str] | None = None,
             startup_errors: tuple[type[BaseException], ...] = (),
             on_close: Callable[[Node], None] | None = None,
             executor: Callable[[Node], Executor] | None = None,
             finished: Callable[[Node], bool] | None = None,
             exit_code: Callable[[Node], int] | None = None) -> int:
    """Run the node built by `factory` until stopped; returns the process exit code.

    `executor(node)`: the executor to spin with (default `default_executor()`); `finished(node)`:
    True when the node is done by itself (e.g. a simulation of fixed duration); `exit_code(node)`:
    the code of a run that ended (default 0)."""
    enable_stack_dumps()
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
    except Exception:
        if not rclpy.ok():  # SIGINT/SIGTERM while starting: not an error
            return 0
        raise
    settle()  # the start-up objects out of every later full collection (gc_settle)
    ex: Executor | None = None
    try:
        # made inside the guard: a stop signal between the node's start and here shuts the
        # context down, and the executor's guard condition then cannot be created (RCLError)
        ex = executor(node) if executor is not None else default_executor()
        ex.add_node(node)
        while rclpy.ok() and not (finished is not None and finished(node)):
            ex.spin_once(timeout_sec=SPIN_PERIOD_S)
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
        bounded_teardown(name, _teardown_one(node, ex))
    return exit_code(node) if exit_code is not None else 0


def bounded_teardown(name: str, teardown: Callable[[], None]) -> None:
    """Run `teardown` (destroy the nodes, shut rclpy down) within TEARDOWN_LIMIT_S (see the module
    docstring); used by `run_node` and by exo_bringup's `compose`."""
    def give_up() -> None:
        print(f"{name}: rclpy teardown blocked for {TEARDOWN_LIMIT_S:g} s after the node closed; "
              "exiting without it. Where it is blocked:", file=sys.stderr, flush=True)
        faulthandler.dump_traceback(file=sys.stderr, all_threads=True)
        sys.stderr.flush()
        sys.stdout.flush()
        os._exit(0)

    watchdog = threading.Timer(TEARDOWN_LIMIT_S, give_up)
    watchdog.daemon = True
    watchdog.start()
    faulthandler.dump_traceback_later(TEARDOWN_LIMIT_S + 1.0, exit=True, file=sys.stderr)
    try:
        teardown()
    finally:
        faulthandler.cancel_dump_traceback_later()
        watchdog.cancel()


def _teardown_one(node: Node, ex: Executor | None) -> Callable[[], None]:
    def run() -> None:
        if ex is not None:
            ex.shutdown(timeout_sec=1.0)
        node.destroy_node()
        rclpy.try_shutdown()
    return run
