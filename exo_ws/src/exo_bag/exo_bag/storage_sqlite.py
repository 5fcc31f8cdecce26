"""One rosbag2 SQLite3 storage file (``.db3``), opened strictly read-only.

Opened with the URI ``file:...?mode=ro&immutable=1``: SQLite neither writes nor creates
anything (no ``-shm``/``-wal``/journal), so a bag on a read-only folder reads. A ``-wal`` file
next to the database (a recorder with the ``resilient`` preset killed) is not read, and said so
in ``notes``.

Schemas handled (rosbag2 ``schema_version``): 1 (``topics`` without QoS), 2-3 (``offered_qos_profiles``),
4+ (``type_description_hash``, the ``message_definitions`` table: ``topic_type``, ``encoding``,
``encoded_message_definition``; a service event topic ``pkg/srv/X_Event`` has its definition
stored under ``pkg/srv/X``).

Own code rather than rosbags' ``Sqlite3Reader`` (why): that reader refuses the whole file
(``KeyError``) when one ``message_definitions`` row has an encoding other than ``ros2msg`` /
``ros2idl``, and rosbag2 writes an empty encoding for every type it had no definition for
(``MessageDefinition::empty_message_definition_for``); here such a topic is read and its
definition reported absent.
"""
from __future__ import annotations

import os
import sqlite3
from pathlib import Path
from typing import Iterator
from urllib.parse import quote

from .bag_layout import message_type_name, normalize_qos
from .errors import BagCorruptError
from .stored_topic import StoredTopic


class SqliteFile:
    """Topics, counts, definitions and messages of one ``.db3`` file.

    ``label``: the name used in messages (the original ``.db3.zstd`` when ``path`` is its
    decompressed copy).
    """

    storage = "sqlite3"

    def __init__(self, path: Path, label: Path | None = None):
        self.path = Path(path)
        self.label = Path(label) if label is not None else self.path
        self.notes: list[str] = []
        uri = "file:" + quote(str(self.path.resolve())) + "?mode=ro&immutable=1"
        try:
            self.db = sqlite3.connect(uri, uri=True, check_same_thread=False)
            tables = {r[0] for r in self.db.execute("SELECT name FROM sqlite_master WHERE type='table'")}
        except sqlite3.Error as exc:
            raise BagCorruptError(f"{self.label}: not a readable SQLite3 database ({exc})", self.label) from None
        if not {"topics", "messages"} <= tables:
            raise BagCorruptError(f"{self.label}: no 'topics' and 'messages' tables: not a rosbag2 SQLite3 file",
                                  self.label)
        if os.path.exists(f"{self.path}-wal"):
            self.notes.append(f"{self.label}-wal exists (recorder killed?): the messages still in the write-ahead "
                              "log are not read (read-only open)")
        try:
            self._load(tables)
        except sqlite3.Error as exc:
            raise BagCorruptError(f"{self.label}: cannot read its tables ({exc})", self.label) from None

    def _load(self, tables: set[str]) -> None:
        db = self.db
        cols = [r[1] for r in db.execute("PRAGMA table_info(topics)")]
        schema = None
        if "schema" in tables:
            row = db.execute("SELECT schema_version FROM schema").fetchone()
            schema = row[0] if row else None
        self.schema_version = schema
        self.definitions: dict[str, tuple[str, str]] = {}
        if "message_definitions" in tables:
            for typ, enc, text in db.execute(
                    "SELECT topic_type, encoding, encoded_message_definition FROM message_definitions ORDER BY id"):
                self.definitions.setdefault(message_type_name(typ), (str(enc or ""), str(text or "")))
        counts = dict(db.execute("SELECT topic_id, COUNT(*) FROM messages GROUP BY topic_id"))
        wanted = ["id", "name", "type", "serialization_format"]
        optional = [c for c in ("offered_qos_profiles", "type_description_hash") if c in cols]
        self.topics: dict[int, StoredTopic] = {}
        for row in db.execute(f"SELECT {', '.join(wanted + optional)} FROM topics ORDER BY id"):
            rec = dict(zip(wanted + optional, row))
            qos, problem = normalize_qos(rec.get("offered_qos_profiles"))
            if problem:
                self.notes.append(f"{self.label}: topic {rec['name']}: {problem}")
            msgtype = message_type_name(rec["type"])
            enc, text = self._definition(msgtype)
            t = StoredTopic(int(rec["id"]), str(rec["name"]), msgtype, str(rec["type"]),
                            str(rec["serialization_format"] or "cdr"), qos, str(rec.get("type_description_hash") or ""),
                            text, enc, int(counts.get(rec["id"], 0)))
            if t.encoding != "cdr":
                t.problem = f"serialization format {t.encoding!r} is not CDR"
            self.topics[t.id] = t
        orphans = {k: v for k, v in counts.items() if k not in self.topics}
        if orphans:
            self.notes.append(f"{self.label}: {sum(orphans.values())} messages of topic id(s) {sorted(orphans)} "
                              "that the topics table does not declare: not readable")
        start, end = db.execute("SELECT MIN(timestamp), MAX(timestamp) FROM messages").fetchone()
        self.time_range = (int(start), int(end)) if start is not None else None

    def _definition(self, msgtype: str) -> tuple[str, str]:
        if msgtype in self.definitions:
            return self.definitions[msgtype]
        if msgtype.endswith("_Event") and "/srv/" in msgtype:  # service events: stored under the srv type
            return self.definitions.get(msgtype[: -len("_Event")], ("", ""))
        return "", ""

    def messages(self, topic_ids: set[int] | None = None) -> Iterator[tuple[StoredTopic, int, bytes]]:
        """(topic, timestamp ns, raw payload) in timestamp order (rosbag2's read order)."""
        sql = "SELECT topic_id, timestamp, data FROM messages"
        args: tuple = ()
        if topic_ids is not None:
            ids = sorted(topic_ids)
            if not ids:
                return
            sql += f" WHERE topic_id IN ({', '.join('?' * len(ids))})"
            args = tuple(ids)
        topics = self.topics
        for tid, ts, data in self.db.execute(sql + " ORDER BY timestamp, id", args):
            t = topics.get(tid)
            if t is not None:
                yield t, int(ts), bytes(data)

    def close(self) -> None:
        self.db.close()
