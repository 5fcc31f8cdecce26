"""Conversions between rclpy messages / QoS and the bag core (raw CDR bytes, rosbag2 QoS dicts).

Payloads stay CDR bytes end to end: the recorder takes them from raw subscriptions, the replay
publishes them raw; ``rclpy.serialization`` converts when a node needs a message object.
"""
from __future__ import annotations

import importlib

from rclpy.qos import DurabilityPolicy, HistoryPolicy, LivelinessPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import deserialize_message, serialize_message


def message_class(msgtype: str):
    """The rclpy message class of ``pkg/msg/Name`` (``ImportError`` naming it if absent)."""
    parts = msgtype.split("/")
    if len(parts) != 3:
        raise ImportError(f"message type {msgtype!r} is not of the form pkg/msg/Name")
    try:
        return getattr(importlib.import_module(f"{parts[0]}.{parts[1]}"), parts[2])
    except (ImportError, AttributeError) as exc:
        raise ImportError(f"message type {msgtype!r} is not importable in this environment ({exc})") from None


def type_name(cls) -> str:
    """``pkg/msg/Name`` of an rclpy message class."""
    mod = cls.__module__.split(".")
    return f"{mod[0]}/{mod[1]}/{cls.__name__}"


def to_cdr(msg) -> bytes:
    """CDR bytes (with encapsulation header) of an rclpy message, as stored in bags."""
    return serialize_message(msg)


def from_cdr(data: bytes, msgtype: str):
    """rclpy message of type ``msgtype`` from CDR bytes read from a bag."""
    return deserialize_message(bytes(data), message_class(msgtype))


def _dur(d) -> dict:
    ns = int(d.nanoseconds) if hasattr(d, "nanoseconds") else 0
    if ns >= 2**63 - 1 or ns < 0:
        ns = 0
    return {"sec": ns // 10**9, "nsec": ns % 10**9}


def qos_to_dict(qos: QoSProfile) -> dict:
    """rosbag2 ``offered_qos_profiles`` entry of an rclpy QoS profile."""
    return {
        "history": qos.history.name.lower(), "depth": int(qos.depth),
        "reliability": qos.reliability.name.lower(), "durability": qos.durability.name.lower(),
        "deadline": _dur(qos.deadline), "lifespan": _dur(qos.lifespan),
        "liveliness": qos.liveliness.name.lower(),
        "liveliness_lease_duration": _dur(qos.liveliness_lease_duration),
        "avoid_ros_namespace_conventions": bool(qos.avoid_ros_namespace_conventions),
    }


def matched_qos(offered: list[QoSProfile], depth: int) -> QoSProfile:
    """Subscription QoS compatible with every publisher (rosbag2's rule).

    Reliable only if all publishers are reliable; transient local only if all are. The
    depth is at least ``depth`` so bursts are queued rather than dropped.
    """
    reliable = bool(offered) and all(q.reliability == ReliabilityPolicy.RELIABLE for q in offered)
    latched = bool(offered) and all(q.durability == DurabilityPolicy.TRANSIENT_LOCAL for q in offered)
    pub_depth = max([int(q.depth) for q in offered] + [0])
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST, depth=max(depth, pub_depth),
        reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE,
    )


def qos_from_dicts(profiles: list[dict], depth: int = 100) -> QoSProfile:
    """Publisher QoS for replay from a bag's offered profiles (reliable unless all best effort)."""
    rel = [str(p.get("reliability", "reliable")).lower() for p in profiles]
    dur = [str(p.get("durability", "volatile")).lower() for p in profiles]
    best_effort = bool(rel) and all(r == "best_effort" for r in rel)
    latched = bool(dur) and all(d == "transient_local" for d in dur)
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST, depth=depth,
        reliability=ReliabilityPolicy.BEST_EFFORT if best_effort else ReliabilityPolicy.RELIABLE,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE,
        liveliness=LivelinessPolicy.AUTOMATIC,
    )
