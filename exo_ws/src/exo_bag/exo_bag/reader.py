"""rosbag2 bag reader: every stored message read, decoded or named as undecodable with the reason.

Opens (``bag_layout``): a bag folder with ``metadata.yaml`` (versions 1-9), a folder of split
storage files without it, or a lone ``.db3`` / ``.mcap`` (``.zstd`` file-compressed too). Storage
files are read strictly read-only: SQLite3 with ``mode=ro&immutable=1`` (``storage_sqlite``),
MCAP with the ``mcap`` library (``storage_mcap``); FILE-compressed files are decompressed into a
temporary folder outside the bag (removed on ``close()``), MESSAGE-compressed payloads one by one.

Topics are matched between ``metadata.yaml`` and the storage files **by name**: the messages are
the storage's (its counts are ``counts``); a type, QoS or count that differs from metadata is
written to ``notes``, never a reason to drop a message. QoS: metadata's profiles when listed (what
``ros2 bag play`` offers), else the storage's. Type: the storage's (its definitions are stored under
it), metadata's spelling difference is a note.

Damage (``strict=True``): a cut or corrupt MCAP chunk/record raises :class:`BagCorruptError` naming
the file after every message before it has been yielded; ``strict=False`` records it in
``problems`` and goes on. An MCAP bag with ``metadata.yaml`` but a file without footer, or a folder
without ``metadata.yaml`` whose MCAP files lack footers (a killed recorder), is a
:class:`BagTruncatedError` in strict mode: ``exo recover-bag`` (``recover.recover_bag``) repairs it.

Decoding (``decoding``): the bag's own definitions first, then the typestore (Jazzy + exo_msgs, or
``typestore=`` another distribution, + ``msg_dirs``); ``decode()`` raises
:class:`UndecodableError` (``MissingDefinitionError`` when no definition exists anywhere) naming the
topic, type and reason. ``statuses()`` says per topic whether its messages decode (checked on its
first message) and whether its definition is this environment's (raw CDR replayable as is).

Timestamps: integer ns (reception time). Payloads: raw CDR bytes.
"""
from __future__ import annotations

import shutil
import sqlite3
import tempfile
import weakref
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Iterator

import zstandard

from .bag_layout import BagLayout, open_layout
from .decoding import MessageDecoder
from .errors import BagCorruptError, BagTruncatedError, UndecodableError, UnknownTopicError
from .storage_mcap import McapFile, has_footer
from .storage_sqlite import SqliteFile
from .typestore import decoding_typestore, exo_typestore, store_name
from .writer import normalize_topic


@dataclass(frozen=True)
class BagMessage:
    """One stored message: topic, type, reception time (ns), raw CDR payload."""

    topic: str
    msgtype: str
    timestamp: int
    data: bytes
    reader: "BagReader" = field(repr=False, compare=False, default=None)
    publish_time: int = field(default=0, compare=False)
    sequence: int = field(default=0, compare=False)

    def decode(self):
        """The rosbags message object (:class:`UndecodableError` naming why it cannot be)."""
        return self.reader.decode(self)


@dataclass
class TopicStatus:
    """Whether a topic's messages decode, with which definition, and why not.

    ``definition``: 'bag', 'typestore' or 'msg-dir' (the one that decoded the first message, or
    the first candidate when not tried); ``same_as_environment``: that definition is this
    environment's (Jazzy + exo_msgs), so the raw CDR suits rclpy's class; ``checked``: 'first
    message' or 'definition' (no message to try).
    """

    topic: str
    msgtype: str
    decodable: bool
    reason: str = ""
    definition: str = ""
    same_as_environment: bool = False
    checked: str = "definition"
    environment_has_type: bool = False

    @property
    def replayable(self) -> bool:
        """Decodable with this environment's definition: publishable as raw CDR here."""
        return self.decodable and self.same_as_environment

    @property
    def why_not_replayable(self) -> str:
        """'' if replayable, else why its raw CDR cannot be used as this environment's type."""
        if not self.decodable:
            return self.reason
        if self.same_as_environment:
            return ""
        if not self.environment_has_type:
            return f"{self.msgtype} is not a type of this environment (ROS 2 Jazzy + exo_msgs)"
        return (f"the {self.definition} definition that decodes it differs from this environment's "
                f"{self.msgtype} (its raw CDR would not deserialize here)")


class BagReader:
    """Read a rosbag2 bag (folder or storage file): see the module docstring.

    Attributes: ``topics`` {name: type}, ``counts`` {name: messages in storage},
    ``metadata_counts`` {name: metadata.yaml's count}, ``qos`` {name: QoS profiles (version-9
    dicts)}, ``definitions`` {type: definition text stored in the bag}, ``custom_data``,
    ``storage`` ('mcap'/'sqlite3'), ``version`` (metadata version, None without metadata.yaml),
    ``files`` (storage files), ``time_range`` (first, last timestamp ns, or None),
    ``problems`` (damage, ``strict=False``), ``notes`` (differences and substitutions).
    """

    def __init__(self, path: str | Path, *, strict: bool = True, typestore: str | None = None,
                 msg_dirs: Iterable[str | Path] = ()):
        self.path = Path(path)
        self.strict = strict
        self.problems: list[str] = []
        self.layout: BagLayout = open_layout(self.path)
        self.notes: list[str] = list(self.layout.notes)
        self.storage = self.layout.storage
        self.version = self.layout.version
        self.files = list(self.layout.files)
        self.custom_data = dict(self.layout.custom_data)
        self.compression = (self.layout.compression_format, self.layout.compression_mode)
        self._tmp: tempfile.TemporaryDirectory | None = None
        self._storages: list = []
        self._finalizer = weakref.finalize(self, _close_all, self._storages, [None])
        self._check_complete()
        self._open_storages()
        self._merge_topics()
        msg_dirs = list(msg_dirs)
        fallback, user = decoding_typestore(typestore, msg_dirs)
        label = f"the typestore ({store_name(typestore)} + exo_msgs{' + ' + ', '.join(map(str, msg_dirs)) if msg_dirs else ''})"
        self.typestore = fallback
        self.decoder = MessageDecoder(self._definitions, fallback, exo_typestore(), user_types=user,
                                      fallback_label=label, where=self.path)

    # -- opening -------------------------------------------------------------------------
    def _check_complete(self) -> None:
        if self.storage != "mcap" or self.path.is_file():
            return
        cut = [f for f in self.files if not f.name.endswith(".zstd") and not has_footer(f)]
        if not cut:
            return
        if self.layout.metadata_path is None:
            msg = (f"bag {self.path} has no metadata.yaml and {len(cut)} MCAP file(s) without footer "
                   f"({', '.join(f.name for f in cut)}; recorder killed?): run `exo recover-bag {self.path}` "
                   f"(exo_bag.recover_bag({str(self.path)!r}))")
        else:
            msg = (f"{cut[0]}: MCAP file has no footer (truncated): run `exo recover-bag {self.path}` "
                   f"(exo_bag.recover_bag({str(self.path)!r}))")
        if self.strict:
            raise BagTruncatedError(msg, cut[0])
        self._problem(msg)

    def _open_storages(self) -> None:
        for f in self.files:
            local = self._decompressed(f) if f.name.endswith(".zstd") else f
            st = SqliteFile(local, f) if self.storage == "sqlite3" else McapFile(local, f)
            self._storages.append(st)
            self.notes.extend(st.notes)
            for d in getattr(st, "damage", []):
                if not self.strict:
                    self._problem(d)
        if self.storage == "mcap" and not self.custom_data:
            for st in self._storages:
                if st.session:
                    self.custom_data = dict(st.session)
                    break

    def _decompressed(self, f: Path) -> Path:
        """Decompress a FILE-compressed storage file into the reader's temporary folder."""
        if self._tmp is None:
            self._tmp = tempfile.TemporaryDirectory(prefix="exo_bag_")
            self._finalizer.detach()
            self._finalizer = weakref.finalize(self, _close_all, self._storages, [self._tmp])
        out = Path(self._tmp.name) / f"{len(self._storages)}_{f.name[: -len('.zstd')]}"
        try:
            with open(f, "rb") as src, open(out, "wb") as dst:
                zstandard.ZstdDecompressor().copy_stream(src, dst)
        except (OSError, zstandard.ZstdError) as exc:
            raise BagCorruptError(f"{f}: zstd file decompression failed ({exc})", f) from None
        return out

    def _merge_topics(self) -> None:
        self.topics: dict[str, str] = {}
        self.counts: dict[str, int] = {}
        self.qos: dict[str, list] = {}
        self.type_hashes: dict[str, str] = {}
        self.topic_problems: dict[str, str] = {}
        self.definitions: dict[str, str] = {}
        self._definitions: dict[str, tuple[str, str]] = {}
        self.metadata_counts: dict[str, int] = {n: t.count for n, t in self.layout.topics.items()}
        for st in self._storages:
            for t in st.topics.values():
                if t.topic not in self.topics:
                    self.topics[t.topic] = t.msgtype
                    self.counts[t.topic] = 0
                    self.qos[t.topic] = t.qos
                    self.type_hashes[t.topic] = t.type_hash
                elif t.msgtype != self.topics[t.topic]:
                    self.notes.append(f"topic {t.topic} is {t.msgtype!r} in {st.label.name} but "
                                      f"{self.topics[t.topic]!r} before: each message keeps its file's type")
                self.counts[t.topic] += t.count or 0
                if t.problem:
                    self.topic_problems.setdefault(t.topic, t.problem)
                if t.definition and t.msgtype not in self._definitions:
                    self._definitions[t.msgtype] = (t.definition_encoding, t.definition)
                    self.definitions[t.msgtype] = t.definition
        for name, mt in self.layout.topics.items():
            if name not in self.topics:
                if mt.count:
                    self.notes.append(f"metadata.yaml lists {mt.count} messages of {name} ({mt.msgtype}) but no "
                                      "storage file has this topic")
                self.topics[name], self.counts[name], self.qos[name] = mt.msgtype, 0, mt.qos
                self.type_hashes[name] = mt.type_hash
                continue
            if mt.msgtype and mt.msgtype != self.topics[name]:
                self.notes.append(f"topic {name}: type {mt.msgtype!r} in metadata.yaml, {self.topics[name]!r} in "
                                  "storage: the storage's is used")
            if mt.qos and mt.qos != self.qos[name]:
                if self.qos[name]:
                    self.notes.append(f"topic {name}: offered QoS in metadata.yaml differs from the storage's: "
                                      f"metadata.yaml's used ({_qos_difference(mt.qos, self.qos[name])})")
                self.qos[name] = mt.qos
            if mt.count != self.counts[name]:
                self.notes.append(f"topic {name}: metadata.yaml counts {mt.count} messages, storage has "
                                  f"{self.counts[name]}")
            if mt.type_hash and not self.type_hashes.get(name):
                self.type_hashes[name] = mt.type_hash
            if mt.serialization_format != "cdr":
                self.topic_problems.setdefault(name, f"serialization format {mt.serialization_format!r} is not CDR")
        if self.layout.metadata_path is not None:
            for name in self.topics:
                if name not in self.layout.topics:
                    self.notes.append(f"topic {name} ({self.counts[name]} messages in storage) is not listed in "
                                      "metadata.yaml")
        ranges = [st.time_range for st in self._storages if st.time_range]
        self.time_range = (min(r[0] for r in ranges), max(r[1] for r in ranges)) if ranges else None

    # -- reading -------------------------------------------------------------------------
    def messages(self, topics: Iterable[str] | None = None) -> Iterator[BagMessage]:
        """Messages of ``topics`` (all if None) in storage order: file by file, each in time order
        (SQLite3) or record order (MCAP).

        Raises ``UnknownTopicError`` for a topic not in the bag, ``BagCorruptError`` (strict)
        at the first damaged chunk/record, naming the file and how many messages were read.
        """
        wanted = None
        if topics is not None:
            wanted = {t if t in self.topics else normalize_topic(t) for t in topics}
            unknown = sorted(wanted - set(self.topics))
            if unknown:
                raise UnknownTopicError(
                    f"topic(s) {unknown} not in bag {self.path}; it has {sorted(self.topics)}", self.path)
        state = {"n": 0}
        unzip = zstandard.ZstdDecompressor() if self.compression[1] == "message" else None
        for st in self._storages:
            ids = {t.id for t in st.topics.values() if wanted is None or t.topic in wanted}
            if not ids:
                continue
            yield from self._messages_of(st, ids, state, unzip)

    def _messages_of(self, st, ids, state, unzip) -> Iterator[BagMessage]:
        damage = lambda what, n: self._damage(what, state["n"])  # noqa: E731
        if st.storage == "sqlite3":
            source = ((t, ts, data, ts, 0) for t, ts, data in st.messages(ids))
        else:
            source = st.messages(ids, on_damage=damage)
        try:
            for t, ts, data, pub, seq in source:
                if unzip is not None:
                    try:
                        data = unzip.decompressobj().decompress(data)
                    except zstandard.ZstdError as exc:
                        self._damage(f"{st.label}: a message of {t.topic} at {ts} ns does not zstd-decompress "
                                     f"({exc})", state["n"])
                        continue
                state["n"] += 1
                yield BagMessage(t.topic, t.msgtype, ts, data, self, pub, seq)
        except sqlite3.Error as exc:
            self._damage(f"{st.label}: SQLite error after {state['n']} messages ({exc})", state["n"])

    def _damage(self, what: str, n: int) -> None:
        if self.strict:
            raise BagCorruptError(what, self.path, n)
        self._problem(what)

    def _problem(self, what: str) -> None:
        if what not in self.problems:
            self.problems.append(what)

    # -- decoding ------------------------------------------------------------------------
    def decode(self, message: BagMessage):
        """Deserialize a message's CDR payload (see the module docstring for the definitions used)."""
        problem = self.topic_problems.get(message.topic)
        if problem:
            raise UndecodableError(f"topic {message.topic} of bag {self.path}: {problem}", self.path,
                                   topic=message.topic, msgtype=message.msgtype, reason=problem)
        return self.decoder.decode(message.topic, message.msgtype, message.data)[0]

    def decode_with(self, message: BagMessage):
        """(message object, the ``decoding.Decoding`` that decoded it)."""
        problem = self.topic_problems.get(message.topic)
        if problem:
            raise UndecodableError(f"topic {message.topic} of bag {self.path}: {problem}", self.path,
                                   topic=message.topic, msgtype=message.msgtype, reason=problem)
        return self.decoder.decode(message.topic, message.msgtype, message.data)

    def statuses(self, sample: bool = True) -> dict[str, TopicStatus]:
        """Per topic: decodable or not and why (``sample``: tried on its first message)."""
        out: dict[str, TopicStatus] = {}
        for name, msgtype in self.topics.items():
            problem = self.topic_problems.get(name)
            if problem:
                out[name] = TopicStatus(name, msgtype, False, problem)
                continue
            decs, reasons = self.decoder.decodings(msgtype)
            if not decs:
                out[name] = TopicStatus(name, msgtype, False, f"no definition of {msgtype or 'its type'}: "
                                        + "; ".join(reasons))
                continue
            out[name] = TopicStatus(name, msgtype, True, "", decs[0].source, decs[0].same_as_environment,
                                    environment_has_type=msgtype in self.decoder.environment.fielddefs)
        if sample:
            for m in self._first_messages([n for n, s in out.items() if s.decodable and self.counts.get(n)]):
                s = out[m.topic]
                s.checked = "first message"
                try:
                    _, used = self.decode_with(m)
                    s.definition, s.same_as_environment = used.source, used.same_as_environment
                except UndecodableError as exc:
                    s.decodable, s.reason = False, exc.reason
        return out

    def _first_messages(self, topics: list[str]) -> Iterator[BagMessage]:
        """The first stored message of each of ``topics`` (damage recorded, never raised)."""
        todo = set(topics)
        if not todo:
            return
        strict, self.strict = self.strict, False
        try:
            for m in self.messages(sorted(todo)):
                if m.topic in todo:
                    todo.discard(m.topic)
                    yield m
                    if not todo:
                        return
        finally:
            self.strict = strict

    # -- closing -------------------------------------------------------------------------
    def close(self) -> None:
        """Close the storage files and remove the temporary decompressed copies. Idempotent."""
        self._finalizer()

    def __enter__(self) -> "BagReader":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def _close_all(storages: list, tmp: list) -> None:
    for st in storages:
        try:
            st.close()
        except Exception:  # closing must not fail
            pass
    storages.clear()
    for t in tmp:
        if t is not None:
            shutil.rmtree(t.name, ignore_errors=True)


def _qos_difference(a: list, b: list) -> str:
    """Short text of the first differing QoS keys between two profile lists."""
    if len(a) != len(b):
        return f"{len(a)} profile(s) vs {len(b)}"
    diffs = []
    for pa, pb in zip(a, b):
        for k in pa:
            if pa.get(k) != pb.get(k):
                diffs.append(f"{k}: {pa.get(k)} vs {pb.get(k)}")
    return ", ".join(diffs[:3]) + (" ..." if len(diffs) > 3 else "")


def read_messages(path, topics=None, *, strict: bool = True) -> Iterator[BagMessage]:
    """Shortcut: ``BagReader(path, strict=strict).messages(topics)``."""
    return BagReader(path, strict=strict).messages(topics)


from .recover import RecoveryReport, recover_bag  # noqa: E402,F401  (kept importable from here)
