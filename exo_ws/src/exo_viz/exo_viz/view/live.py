"""The live source of `exo view`: an rclpy node in a background thread that keeps the latest message.

Every stream of `model.STREAMS` is subscribed BEST EFFORT with depth 1 (the game target and the
robot description reliable and transient local, depth 1: they are published once): a best-effort
reader is never waited for by a reliable writer, so the view cannot slow the graph however slow
it is. The subscriptions are raw: a callback only stores the serialized message and its arrival
time under a lock; `drain(model)`, called by the drawing loop (<= 30 Hz), decodes the latest
message of each stream and hands it to the model with the arrival times (for the rates), so a
message is decoded at most once per drawing, whatever the stream's rate (the 60 Hz streams the
others replace before a drawing are never decoded).
"""
from __future__ import annotations

import importlib
import threading
import time
from collections import deque


def _cls(msgtype: str):
    pkg, kind, name = msgtype.split("/")
    return getattr(importlib.import_module(f"{pkg}.{kind}"), name)


class LiveSource:
    def __init__(self, topics: dict[str, tuple[str, str]], node_name: str = "exo_view"):
        import rclpy
        from rclpy.node import Node
        from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

        self._rclpy = rclpy
        if not rclpy.ok():
            rclpy.init(args=None)
        self.node = Node(node_name)
        self.lock = threading.Lock()
        self.latest: dict[str, deque] = {}
        self.types: dict[str, type] = {}
        self.arrivals: dict[str, list] = {}
        self.description: str | None = None
        quick = QoSProfile(depth=1, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.BEST_EFFORT)
        latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
        for key, (topic, msgtype) in topics.items():
            self.latest[key] = deque(maxlen=32 if key == "diagnostics" else 1)
            self.arrivals[key] = []
            qos = latched if key == "target" else quick
            if key == "diagnostics":
                qos = QoSProfile(depth=10, reliability=ReliabilityPolicy.BEST_EFFORT)
            self.types[key] = _cls(msgtype)
            self.node.create_subscription(self.types[key], topic, lambda m, k=key: self._on(k, m), qos, raw=True)
        from std_msgs.msg import String
        self.node.create_subscription(String, "/robot_description", self._on_description, latched)
        from exo_runtime.node_runner import default_executor
        self.executor = default_executor()  # the nodes' executor (EventsExecutor: less CPU a message)
        self.executor.add_node(self.node)
        self._thread = threading.Thread(target=self._spin, name="exo-view-ros", daemon=True)
        self._thread.start()

    def _spin(self) -> None:
        from rclpy.executors import ExternalShutdownException
        try:
            while self._rclpy.ok():
                self.executor.spin_once(timeout_sec=0.1)
        except (ExternalShutdownException, KeyboardInterrupt):
            pass
        except Exception:  # noqa: BLE001 - the context was shut down while spinning
            if self._rclpy.ok():
                raise

    def _on(self, key: str, msg) -> None:
        t = time.monotonic()
        with self.lock:
            self.latest[key].append((msg, t))
            self.arrivals[key].append(t)

    def _on_description(self, msg) -> None:
        with self.lock:
            self.description = msg.data

    def clock(self) -> float:
        return time.monotonic()

    def drain(self, model) -> None:
        """Give `model` what arrived since the last call (the latest message of each stream)."""
        with self.lock:
            taken = {k: list(q) for k, q in self.latest.items() if q}
            times = {k: v for k, v in self.arrivals.items() if v}
            for q in self.latest.values():
                q.clear()
            self.arrivals = {k: [] for k in self.arrivals}
        for k, ts in times.items():
            model.arrived(k, ts)
        from exo_viz.latest import decoded
        for k, items in taken.items():
            for data, t in items:
                try:
                    msg = decoded(data, self.types[k])
                except Exception as exc:  # noqa: BLE001 - an undecodable message: counted, never raised
                    model.errors += 1
                    model.last_error = f"{k}: cannot decode: {exc}"
                    continue
                model.ingest(k, msg, t, count=False)

    def close(self) -> None:
        try:
            self.executor.shutdown(timeout_sec=1.0)
            self.node.destroy_node()
        finally:
            self._rclpy.try_shutdown()
            self._thread.join(timeout=2.0)
