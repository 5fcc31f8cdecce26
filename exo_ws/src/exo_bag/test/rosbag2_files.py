"""Test helper: rosbag2 storage files and metadata.yaml laid out as the rosbag2 C++ writers do.

SQLite3 tables as ``rosbag2_storage_sqlite3`` creates them (schema 4: ``schema``, ``metadata``,
``topics`` with ``type_description_hash``, ``message_definitions``, ``messages``; schema 2: topics
with ``offered_qos_profiles``, no definitions; schema 1: neither), ``metadata.yaml`` in the shape
of each version 1-9 (``rosbag2_storage/yaml.hpp``: QoS as a YAML string with integer enums up to
version 8, a list with enum names from 9; ``files`` from 5, ``custom_data`` from 6,
``type_description_hash`` from 7, ``ros_distro`` from 8; version <= 3 file paths start with the
bag folder's name).
"""
from __future__ import annotations

import sqlite3
from dataclasses import dataclass, field
from pathlib import Path

import yaml

# rmw enums as integers (metadata <= 8, the storage's QoS strings): keep_last=1, reliable=1,
# volatile=2, transient_local=1, automatic=1
QOS_INT = {"history": 1, "depth": 10, "reliability": 1, "durability": 2, "deadline": {"sec": 0, "nsec": 0},
           "lifespan": {"sec": 0, "nsec": 0}, "liveliness": 1,
           "liveliness_lease_duration": {"sec": 0, "nsec": 0}, "avoid_ros_namespace_conventions": False}
QOS_NAMES = {"history": "keep_last", "depth": 10, "reliability": "reliable", "durability": "volatile",
             "deadline": {"sec": 0, "nsec": 0}, "lifespan": {"sec": 0, "nsec": 0}, "liveliness": "automatic",
             "liveliness_lease_duration": {"sec": 0, "nsec": 0}, "avoid_ros_namespace_conventions": False}


def qos_string(profiles: list[dict]) -> str:
    return yaml.safe_dump(profiles, sort_keys=False).strip() if profiles else ""


@dataclass
class Topic:
    name: str
    msgtype: str
    qos: list = field(default_factory=lambda: [dict(QOS_INT)])
    type_hash: str = ""
    serialization_format: str = "cdr"


def write_db3(path: Path, topics: list[Topic], messages: list[tuple[int, int, bytes]],
              definitions: list[tuple[str, str, str]] = (), schema: int = 4, stored_types: dict | None = None) -> Path:
    """A rosbag2 SQLite3 file; ``messages``: (index into ``topics``, timestamp ns, payload)."""
    path = Path(path)
    db = sqlite3.connect(path)
    stored_types = stored_types or {}
    if schema >= 4:
        db.execute("CREATE TABLE schema(schema_version INTEGER PRIMARY KEY, ros_distro TEXT NOT NULL)")
        db.execute("INSERT INTO schema VALUES (?, ?)", (schema, "jazzy"))
        db.execute("CREATE TABLE metadata(id INTEGER PRIMARY KEY, metadata_version INTEGER NOT NULL, "
                   "metadata TEXT NOT NULL)")
        db.execute("CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, "
                   "serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL, "
                   "type_description_hash TEXT NOT NULL)")
        db.execute("CREATE TABLE message_definitions(id INTEGER PRIMARY KEY, topic_type TEXT NOT NULL, "
                   "encoding TEXT NOT NULL, encoded_message_definition TEXT NOT NULL, "
                   "type_description_hash TEXT NOT NULL)")
        for i, t in enumerate(topics, 1):
            db.execute("INSERT INTO topics VALUES (?, ?, ?, ?, ?, ?)",
                       (i, t.name, stored_types.get(t.name, t.msgtype), t.serialization_format, qos_string(t.qos),
                        t.type_hash))
        for i, (typ, enc, text) in enumerate(definitions, 1):
            db.execute("INSERT INTO message_definitions VALUES (?, ?, ?, ?, ?)", (i, typ, enc, text, ""))
    elif schema >= 2:
        db.execute("CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, "
                   "serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL)")
        for i, t in enumerate(topics, 1):
            db.execute("INSERT INTO topics VALUES (?, ?, ?, ?, ?)",
                       (i, t.name, stored_types.get(t.name, t.msgtype), t.serialization_format, qos_string(t.qos)))
    else:
        db.execute("CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, "
                   "serialization_format TEXT NOT NULL)")
        for i, t in enumerate(topics, 1):
            db.execute("INSERT INTO topics VALUES (?, ?, ?, ?)",
                       (i, t.name, stored_types.get(t.name, t.msgtype), t.serialization_format))
    db.execute("CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, "
               "timestamp INTEGER NOT NULL, data BLOB NOT NULL)")
    db.executemany("INSERT INTO messages(topic_id, timestamp, data) VALUES (?, ?, ?)",
                   [(k + 1, ts, data) for k, ts, data in messages])
    db.commit()
    db.close()
    return path


def write_metadata(folder: Path, version: int, storage: str, files: list[str], topics: list[Topic],
                   counts: dict[str, int], *, start_ns: int = 0, duration_ns: int = 0,
                   compression: tuple[str, str] = ("", ""), custom: dict | None = None,
                   qos_override: dict | None = None, type_override: dict | None = None) -> Path:
    """``folder/metadata.yaml`` in the shape of rosbag2 metadata ``version``."""
    folder = Path(folder)
    qos_override, type_override = qos_override or {}, type_override or {}
    rel = [f"{folder.name}/{f}" if version < 4 else f for f in files]
    entries = []
    for t in topics:
        tm = {"name": t.name, "type": type_override.get(t.name, t.msgtype),
              "serialization_format": t.serialization_format}
        q = qos_override.get(t.name, t.qos)
        if version >= 9:
            tm["offered_qos_profiles"] = [_names(p) for p in q]
        elif version >= 4:
            tm["offered_qos_profiles"] = qos_string(q)
        if version >= 7:
            tm["type_description_hash"] = t.type_hash
        entries.append({"topic_metadata": tm, "message_count": counts.get(t.name, 0)})
    info = {"version": version, "storage_identifier": storage, "relative_file_paths": rel,
            "duration": {"nanoseconds": duration_ns}, "starting_time": {"nanoseconds_since_epoch": start_ns},
            "message_count": sum(counts.values()), "topics_with_message_count": entries}
    if version >= 3:
        info["compression_format"], info["compression_mode"] = compression
    if version >= 5:
        info["files"] = [{"path": f, "starting_time": {"nanoseconds_since_epoch": start_ns},
                          "duration": {"nanoseconds": duration_ns}, "message_count": 0} for f in files]
    if version >= 6:
        info["custom_data"] = custom
    if version >= 8:
        info["ros_distro"] = "jazzy"
    out = folder / "metadata.yaml"
    out.write_text(yaml.safe_dump({"rosbag2_bagfile_information": info}, sort_keys=False), "utf8")
    return out


_NAMES = {"history": {0: "system_default", 1: "keep_last", 2: "keep_all", 3: "unknown"},
          "reliability": {0: "system_default", 1: "reliable", 2: "best_effort", 3: "unknown", 4: "best_available"},
          "durability": {0: "system_default", 1: "transient_local", 2: "volatile", 3: "unknown", 4: "best_available"},
          "liveliness": {0: "system_default", 1: "automatic", 2: "manual_by_node", 3: "manual_by_topic",
                         4: "unknown", 5: "best_available"}}


def _names(q: dict) -> dict:
    return {k: (_NAMES[k].get(v, v) if k in _NAMES and isinstance(v, int) else v) for k, v in q.items()}


def snapshot(folder: Path) -> dict:
    """{relative path: (size, mtime_ns)} of every file below ``folder`` (to prove nothing was written)."""
    folder = Path(folder)
    return {str(p.relative_to(folder)): (p.stat().st_size, p.stat().st_mtime_ns)
            for p in sorted(folder.rglob("*")) if p.is_file()}
