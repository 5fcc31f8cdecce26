"""rosbag2 bag reader (MCAP and SQLite3 storage), with named errors and SIGKILL recovery.

MCAP files are read chunk by chunk in file order with the ``mcap`` library's stream reader, so
the same code reads a complete file and a file whose summary/footer is missing (the recorder
was killed): nothing depends on the summary section. Each chunk is checked against its CRC;
a damaged chunk or a cut record is reported as :class:`BagCorruptError` naming the file, after
every message before the damage has been yielded (``strict=True``), or recorded in
``BagReader.problems`` while reading continues with the next file (``strict=False``).
SQLite3 bags (e.g. written by rosbags or ``ros2 bag``) are read with rosbags' reader.

Recovery after SIGKILL (``recover_bag(path)``):
  1. every ``*.mcap`` file of the bag directory is scanned chunk by chunk; the messages of all
     complete chunks are kept (the recorder flushes its chunk every ``flush_period``, 1 s by
     default, so at most that much is lost); a cut last chunk is dropped;
  2. each damaged file is rewritten as a complete MCAP (summary + footer) with the same
     schemas/channels; the original is kept next to it as ``<file>.mcap.damaged``;
  3. ``metadata.yaml`` is rebuilt from the messages found, with ``custom_data`` taken from the
     ``exo_session`` metadata record the writer puts at the start of every file.
  The result opens with this reader, rosbags' ``Reader`` and the ``mcap`` library.

Timestamps: integer ns. Message payloads: raw CDR bytes; ``BagMessage.decode()`` gives a
rosbags message object, the node side converts with ``rclpy.serialization``.
"""
from __future__ import annotations

import struct
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Iterator

from mcap.exceptions import McapError
from mcap.reader import make_reader
from mcap.records import Channel, Chunk, Footer, Message, Metadata, Schema
from mcap.stream_reader import CRCValidationError, StreamReader, breakup_chunk
from mcap.writer import CompressionType, Writer as McapWriter
from rosbags.typesys import get_types_from_msg
from ruamel.yaml import YAML
from ruamel.yaml.error import YAMLError

from .errors import (BagCorruptError, BagNotFoundError, BagTruncatedError,
                      MissingDefinitionError, UnknownTopicError)
from .typestore import fresh_typestore
from .writer import SESSION_METADATA_NAME, TopicInfo, _FileInfo, build_metadata, dump_yaml, normalize_topic

MCAP_MAGIC = b"\x89MCAP0\r\n"
_DAMAGE = (McapError, CRCValidationError, struct.error, ValueError, EOFError, zlib.error, KeyError)


@dataclass(frozen=True)
class BagMessage:
    """One stored message: topic, type, reception time (ns), raw CDR payload."""

    topic: str
    msgtype: str
    timestamp: int
    data: bytes
    reader: "BagReader" = field(repr=False, compare=False, default=None)

    def decode(self):
        """The rosbags message object (``MissingDefinitionError`` if the type is unknown)."""
        return self.reader.decode(self)


@dataclass
class _McapChannel:
    topic: str
    msgtype: str
    msgdef: str
    rihs01: str
    qos_yaml: str


class BagReader:
    """Read a rosbag2 bag directory (or a single ``.mcap`` file).

    ``strict``: raise on damage (after yielding what precedes it); otherwise collect
    ``problems`` and go on. Topic names may be given with or without the leading ``/``.
    """

    def __init__(self, path: str | Path, *, strict: bool = True):
        self.path = Path(path)
        self.strict = strict
        self.problems: list[str] = []
        self.custom_data: dict[str, str] = {}
        self.topics: dict[str, str] = {}       # topic -> msgtype
        self.counts: dict[str, int] = {}       # topic -> message count (metadata or scan)
        self.definitions: dict[str, str] = {}  # msgtype -> ros2msg definition found in the bag
        self.qos: dict[str, list] = {}         # topic -> offered QoS profiles (rosbag2 dicts)
        self.storage = "mcap"
        self.files: list[Path] = []
        self.typestore = fresh_typestore()
        self._registered: set[str] = set()
        if not self.path.exists():
            raise BagNotFoundError(f"no bag at {self.path}", self.path)
        if self.path.is_file():
            self.files = [self.path]
            self._scan_headers()
            return
        meta_path = self.path / "metadata.yaml"
        if not meta_path.exists():
            mcaps = sorted(self.path.glob("*.mcap"), key=_file_order)
            if not mcaps:
                raise BagNotFoundError(f"{self.path} has neither metadata.yaml nor .mcap files", self.path)
            msg = (f"bag {self.path} has no metadata.yaml (recorder killed?): "
                   f"run exo_bag.reader.recover_bag({str(self.path)!r})")
            if strict:
                raise BagTruncatedError(msg, self.path)
            self.problems.append(msg)
            self.files = mcaps
            self._scan_headers()
            return
        self._read_metadata(meta_path)

    # -- opening -------------------------------------------------------------------------
    def _read_metadata(self, meta_path: Path) -> None:
        try:
            info = YAML(typ="safe").load(meta_path.read_text("utf8"))["rosbag2_bagfile_information"]
            self.storage = info["storage_identifier"]
            self.files = [self.path / Path(p).name for p in info["relative_file_paths"]]
            for entry in info["topics_with_message_count"]:
                tm = entry["topic_metadata"]
                self.topics[tm["name"]] = tm["type"]
                self.counts[tm["name"]] = int(entry["message_count"])
                q = tm.get("offered_qos_profiles") or []
                self.qos[tm["name"]] = _qos_list(q) if isinstance(q, str) else list(q)
            self.custom_data = {str(k): str(v) for k, v in (info.get("custom_data") or {}).items()}
        except (YAMLError, KeyError, TypeError) as exc:
            raise BagCorruptError(f"{meta_path}: invalid rosbag2 metadata ({exc!r})", meta_path) from None
        missing = [str(f) for f in self.files if not f.exists()]
        if missing:
            raise BagNotFoundError(f"bag {self.path}: storage files missing: {missing}", self.path)
        if self.storage not in ("mcap", "sqlite3"):
            raise BagCorruptError(f"{meta_path}: storage {self.storage!r} not supported", meta_path)
        if self.storage == "mcap":
            for f in self.files:
                if self.strict and not _has_footer(f):
                    raise BagTruncatedError(
                        f"{f}: MCAP file has no footer (truncated); run recover_bag({str(self.path)!r})", f)
            self._scan_headers(count=False)
        else:
            self._open_sqlite_definitions()

    def _open_sqlite_definitions(self) -> None:
        from rosbags.rosbag2 import Reader
        try:
            with Reader(self.path) as rd:
                for c in rd.connections:
                    if c.msgdef.data:
                        self.definitions.setdefault(c.msgtype, c.msgdef.data)
        except Exception as exc:  # rosbags ReaderError and sqlite3 errors
            raise BagCorruptError(f"bag {self.path} ({self.files}): {exc}", self.path) from None

    def _scan_headers(self, count: bool = True) -> None:
        """Collect topics, types and definitions from the schema/channel records."""
        self._channels: dict[Path, dict[int, _McapChannel]] = {}
        for f in self.files:
            chans, _, custom = self._scan_file(f, messages=False)
            for ch in chans.values():
                self.topics.setdefault(ch.topic, ch.msgtype)
                self.qos.setdefault(ch.topic, _qos_list(ch.qos_yaml))
                if ch.msgdef:
                    self.definitions.setdefault(ch.msgtype, ch.msgdef)
                if count:
                    self.counts.setdefault(ch.topic, 0)
            if custom and not self.custom_data:
                self.custom_data = dict(custom)
        if count:
            for m in self._iter_mcap(None):
                self.counts[m.topic] += 1

    # -- reading -------------------------------------------------------------------------
    def messages(self, topics: Iterable[str] | None = None) -> Iterator[BagMessage]:
        """Messages of ``topics`` (all if None) in storage order (file order, then time).

        Raises ``UnknownTopicError`` for a topic not in the bag, ``BagCorruptError`` (strict)
        at the first damaged chunk/record, naming the file and how many messages were read.
        """
        wanted = None
        if topics is not None:
            wanted = {normalize_topic(t) for t in topics}
            unknown = sorted(wanted - set(self.topics))
            if unknown:
                raise UnknownTopicError(
                    f"topic(s) {unknown} not in bag {self.path}; it has {sorted(self.topics)}", self.path)
        if self.storage == "sqlite3":
            yield from self._iter_sqlite(wanted)
        else:
            yield from self._iter_mcap(wanted)

    def _iter_sqlite(self, wanted):
        from rosbags.rosbag2 import Reader
        n = 0
        try:
            with Reader(self.path) as rd:
                conns = [c for c in rd.connections if wanted is None or c.topic in wanted]
                for conn, ts, data in rd.messages(connections=conns):
                    n += 1
                    yield BagMessage(conn.topic, conn.msgtype, ts, bytes(data), self)
        except Exception as exc:  # rosbags ReaderError, sqlite3 errors
            err = BagCorruptError(f"bag {self.path} ({[str(f) for f in self.files]}): {exc} "
                                  f"after {n} messages", self.path, n)
            if self.strict:
                raise err from None
            self.problems.append(str(err))

    def _iter_mcap(self, wanted):
        for f in self.files:
            yield from self._scan_file(f, messages=True, wanted=wanted)[1]

    def _scan_file(self, path: Path, *, messages: bool, wanted=None):
        """(channels, message iterator, session custom data) of one MCAP file."""
        if not messages:
            chans: dict[int, _McapChannel] = {}
            custom: dict = {}
            if _has_footer(path) and self._summary_headers(path, chans, custom):
                return chans, iter(()), custom
            for _ in self._records(path, chans, custom, headers_only=True):
                pass
            return chans, iter(()), custom
        chans = {}
        return chans, self._messages_of(path, chans, wanted), None

    @staticmethod
    def _summary_headers(path: Path, chans, custom) -> bool:
        """Channels and session data from a complete file's summary; False if unusable."""
        try:
            with open(path, "rb") as fh:
                rd = make_reader(fh)
                summary = rd.get_summary()
                if summary is None:
                    return False
                for cid, r in summary.channels.items():
                    sc = summary.schemas.get(r.schema_id)
                    chans[cid] = _McapChannel(
                        r.topic, sc.name if sc else "", sc.data.decode("utf8") if sc else "",
                        r.metadata.get("topic_type_hash", ""), r.metadata.get("offered_qos_profiles", ""))
                for rec in rd.iter_metadata():
                    if rec.name == SESSION_METADATA_NAME:
                        custom.update(rec.metadata)
            return True
        except _DAMAGE:
            return False

    def _messages_of(self, path: Path, chans, wanted):
        for msg in self._records(path, chans, {}, headers_only=False):
            ch = chans.get(msg.channel_id)
            if ch is None:
                self._damage(path, f"message on undeclared channel id {msg.channel_id}", 0)
                continue
            if wanted is None or ch.topic in wanted:
                yield BagMessage(ch.topic, ch.msgtype, msg.log_time, bytes(msg.data), self)

    def _records(self, path: Path, chans, custom, headers_only: bool):
        """Yield Message records of one file; fill ``chans``/``custom``; report damage."""
        schemas: dict[int, Schema] = {}
        n = 0
        try:
            fh = open(path, "rb")
        except OSError as exc:
            raise BagNotFoundError(f"{path}: {exc.strerror}", path) from None
        with fh:
            reader = StreamReader(fh, skip_magic=False, emit_chunks=True, validate_crcs=False,
                                  record_size_limit=1 << 31)
            it = iter(reader.records)
            while True:
                try:
                    rec = next(it)
                except StopIteration:
                    return
                except _DAMAGE as exc:
                    self._damage(path, f"truncated or corrupt record after {n} messages ({exc!r})", n, headers_only)
                    return
                if isinstance(rec, Chunk):
                    try:
                        inner = breakup_chunk(rec, validate_crc=True)
                    except _DAMAGE as exc:
                        self._damage(path, f"corrupt chunk after {n} messages ({exc!r}), chunk skipped", n,
                                     headers_only)
                        continue
                else:
                    inner = [rec]
                for r in inner:
                    if isinstance(r, Schema):
                        schemas[r.id] = r
                    elif isinstance(r, Channel):
                        sc = schemas.get(r.schema_id)
                        chans[r.id] = _McapChannel(
                            r.topic, sc.name if sc else "", sc.data.decode("utf8") if sc else "",
                            r.metadata.get("topic_type_hash", ""), r.metadata.get("offered_qos_profiles", ""))
                    elif isinstance(r, Metadata) and r.name == SESSION_METADATA_NAME:
                        custom.update(r.metadata)
                    elif isinstance(r, Message) and not headers_only:
                        n += 1
                        yield r
                    elif isinstance(r, Footer):
                        return

    def _damage(self, path: Path, what: str, n: int, headers_only: bool = False) -> None:
        if headers_only:  # reported once, by the message pass
            return
        msg = f"{path}: {what}"
        if self.strict:
            raise BagCorruptError(msg, path, n)
        self.problems.append(msg)

    # -- decoding ------------------------------------------------------------------------
    def decode(self, message: BagMessage):
        """Deserialize a message's CDR payload with the typestore (+ the bag's own definitions)."""
        msgtype = message.msgtype
        if msgtype not in self.typestore.fielddefs and msgtype not in self._registered:
            text = self.definitions.get(msgtype, "")
            if not text:
                raise MissingDefinitionError(
                    f"type {msgtype!r} of topic {message.topic} has no definition in bag {self.path} "
                    "nor in the typestore", self.path)
            try:
                self.typestore.register(get_types_from_msg(text, msgtype))
            except Exception as exc:
                raise MissingDefinitionError(
                    f"definition of {msgtype!r} in bag {self.path} does not parse: {exc}", self.path) from None
            self._registered.add(msgtype)
        return self.typestore.deserialize_cdr(message.data, msgtype)

    def __enter__(self) -> "BagReader":
        return self

    def __exit__(self, *exc) -> None:
        pass


def read_messages(path, topics=None, *, strict: bool = True) -> Iterator[BagMessage]:
    """Shortcut: ``BagReader(path, strict=strict).messages(topics)``."""
    return BagReader(path, strict=strict).messages(topics)


# -- recovery ----------------------------------------------------------------------------
@dataclass
class RecoveryReport:
    """What ``recover_bag`` did: files rewritten, messages kept per topic, problems found."""

    path: Path
    rewritten: list[Path]
    counts: dict[str, int]
    problems: list[str]

    @property
    def message_count(self) -> int:
        return sum(self.counts.values())


def _has_footer(path: Path) -> bool:
    try:
        with open(path, "rb") as fh:
            fh.seek(0, 2)
            if fh.tell() < 2 * len(MCAP_MAGIC) + 29:
                return False
            fh.seek(-len(MCAP_MAGIC), 2)
            return fh.read() == MCAP_MAGIC
    except OSError:
        return False


def _file_order(path: Path):
    stem = path.stem
    tail = stem.rsplit("_", 1)[-1]
    return (int(tail) if tail.isdigit() else 1 << 30, path.name)


def recover_bag(path: str | Path) -> RecoveryReport:
    """Make a killed recorder's bag readable again (see the module docstring for the procedure).

    Idempotent: a complete bag is left as it is (only ``metadata.yaml`` is rebuilt if missing).
    """
    path = Path(path)
    if not path.is_dir():
        raise BagNotFoundError(f"no bag directory at {path}", path)
    mcaps = sorted(path.glob("*.mcap"), key=_file_order)
    if not mcaps:
        raise BagNotFoundError(f"{path}: no .mcap storage files to recover", path)
    reader = BagReader.__new__(BagReader)
    reader.path, reader.strict, reader.problems = path, False, []
    topics: dict[str, TopicInfo] = {}
    files: list[_FileInfo] = []
    rewritten: list[Path] = []
    custom: dict[str, str] = {}
    for f in mcaps:
        damaged = not _has_footer(f)
        chans: dict[int, _McapChannel] = {}
        file_custom: dict[str, str] = {}
        info = _FileInfo(f)
        msgs = []
        before = len(reader.problems)
        for m in reader._records(f, chans, file_custom, headers_only=False):
            msgs.append(m)
        damaged = damaged or len(reader.problems) > before
        custom = custom or file_custom
        for ch in chans.values():
            topics.setdefault(ch.topic, TopicInfo(ch.topic, ch.msgtype, ch.msgdef, ch.rihs01,
                                                  _qos_list(ch.qos_yaml)))
        for m in msgs:
            ch = chans.get(m.channel_id)
            if ch is None:
                continue
            topics[ch.topic].count += 1
            info.count += 1
            info.start_ns = min(info.start_ns, m.log_time)
            info.end_ns = max(info.end_ns, m.log_time)
        if damaged:
            _rewrite_mcap(f, chans, file_custom, msgs)
            rewritten.append(f)
        files.append(info)
    meta = build_metadata(files, topics.values(), custom)
    tmp = path / "metadata.yaml.tmp"
    tmp.write_text(dump_yaml(meta), "utf8")
    tmp.replace(path / "metadata.yaml")
    return RecoveryReport(path, rewritten, {t: i.count for t, i in topics.items()}, reader.problems)


def _qos_list(text: str) -> list:
    if not text:
        return []
    try:
        return list(YAML(typ="safe").load(text) or [])
    except YAMLError:
        return []


def _rewrite_mcap(path: Path, chans: dict[int, _McapChannel], custom: dict, msgs: list) -> None:
    """Write the salvaged records of ``path`` as a complete MCAP; keep the original aside."""
    damaged = path.with_suffix(".mcap.damaged")
    path.replace(damaged)
    with open(path, "xb") as fh:
        w = McapWriter(fh, compression=CompressionType.NONE)
        w.start(profile="ros2", library="exo_bag.reader.recover_bag")
        w.add_metadata(SESSION_METADATA_NAME, dict(custom))
        schema_ids: dict[str, int] = {}
        chan_ids: dict[int, int] = {}
        for cid, ch in chans.items():
            if ch.msgtype not in schema_ids:
                schema_ids[ch.msgtype] = w.register_schema(ch.msgtype, "ros2msg", ch.msgdef.encode("utf8"))
            chan_ids[cid] = w.register_channel(ch.topic, "cdr", schema_ids[ch.msgtype],
                                               {"offered_qos_profiles": ch.qos_yaml, "topic_type_hash": ch.rihs01})
        for m in msgs:
            if m.channel_id in chan_ids:
                w.add_message(chan_ids[m.channel_id], log_time=m.log_time, data=m.data,
                              publish_time=m.publish_time, sequence=m.sequence)
        w.finish()
