"""One MCAP storage file, read with the ``mcap`` library.

Messages are read record by record with the library's ``StreamReader`` (chunks broken up with
``breakup_chunk``, each chunk's CRC checked), in file order, so the same code reads a complete
file and a file whose summary/footer is missing (a killed recorder): nothing depends on the
summary for the messages. A damaged chunk or a cut record is passed to ``on_damage`` (the reader
raises or records it) after every message before it has been yielded.

Topics, counts and the time range come from the summary (``make_reader(...).get_summary()``)
when the file has a footer and the summary repeats every channel (statistics' channel count);
otherwise from one pass over the records.

Channels that are not ROS 2 CDR (another profile, ``message_encoding`` not ``cdr``, schemaless
channels with schema id 0) are listed with their counts and a ``problem`` saying why their
messages are not decoded. Chunk compression: none, zstd, lz4 (the library's).
"""
from __future__ import annotations

import struct
import zlib
from pathlib import Path
from typing import Callable, Iterator

from mcap.exceptions import McapError
from mcap.reader import make_reader
from mcap.records import Channel, Chunk, Footer, Header, Message, Metadata, Schema
from mcap.stream_reader import CRCValidationError, StreamReader, breakup_chunk

from .bag_layout import message_type_name, normalize_qos
from .errors import BagNotFoundError
from .stored_topic import StoredTopic
from .writer import SESSION_METADATA_NAME

MCAP_MAGIC = b"\x89MCAP0\r\n"
ROS2_DEFINITION_ENCODINGS = ("ros2msg", "ros2idl")
_DAMAGE = (McapError, CRCValidationError, struct.error, ValueError, EOFError, zlib.error, KeyError)

DamageHandler = Callable[[str, int], None]


def has_footer(path: Path) -> bool:
    """True if ``path`` ends with the MCAP magic (footer written: the file was closed)."""
    try:
        with open(path, "rb") as fh:
            fh.seek(0, 2)
            if fh.tell() < 2 * len(MCAP_MAGIC) + 29:
                return False
            fh.seek(-len(MCAP_MAGIC), 2)
            return fh.read() == MCAP_MAGIC
    except OSError:
        return False


def _ignore(what: str, n: int) -> None:
    pass


class McapFile:
    """Header, schemas, channels (as :class:`StoredTopic`), counts and messages of one ``.mcap``.

    ``damage``: what the header pass found damaged (a cut or corrupt chunk), also reported by
    every later pass over the messages.
    """

    storage = "mcap"

    def __init__(self, path: Path, label: Path | None = None):
        self.path = Path(path)
        self.label = Path(label) if label is not None else self.path
        if not self.path.is_file():
            raise BagNotFoundError(f"{self.label}: no such storage file", self.label)
        self.complete = has_footer(self.path)
        self.profile = ""
        self.library = ""
        self.schemas: dict[int, Schema] = {}
        self.channels: dict[int, Channel] = {}
        self.topics: dict[int, StoredTopic] = {}
        self.session: dict[str, str] = {}
        self.rosbag2_metadata = ""  # serialized_metadata of the file's last 'rosbag2' metadata record
        self.chunk_compression: set[str] = set()
        self.time_range: tuple[int, int] | None = None
        self.damage: list[str] = []
        self.notes: list[str] = []
        if not (self.complete and self._from_summary()):
            self._scan()
        if self.profile != "ros2":
            self.notes.append(f"{self.label}: not a ROS 2 bag file (MCAP profile {self.profile!r}, library "
                              f"{self.library!r}): its channels and counts are listed, only CDR channels with a "
                              "ROS 2 type decode")

    # -- headers ---------------------------------------------------------------------------
    def _from_summary(self) -> bool:
        try:
            with open(self.path, "rb") as fh:
                rd = make_reader(fh)
                header = rd.get_header()
                summary = rd.get_summary()
                if summary is None or summary.statistics is None:
                    return False
                st = summary.statistics
                if len(summary.channels) != st.channel_count or any(
                        c.schema_id and c.schema_id not in summary.schemas for c in summary.channels.values()):
                    return False  # channels or schemas not repeated in the summary: scan the data section
                self.profile, self.library = header.profile, header.library
                self.schemas = dict(summary.schemas)
                self.channels = dict(summary.channels)
                self.chunk_compression = {ci.compression for ci in summary.chunk_indexes}
                for rec in rd.iter_metadata():
                    self._metadata(rec)
        except _DAMAGE:
            return False
        self._make_topics()
        for cid, t in self.topics.items():
            t.count = int(st.channel_message_counts.get(cid, 0))
        if st.message_count:
            self.time_range = (int(st.message_start_time), int(st.message_end_time))
        return True

    def _scan(self) -> None:
        counts: dict[int, int] = {}
        lo, hi = None, None

        def damaged(what: str, n: int) -> None:
            self.damage.append(what)

        for r in self.records(damaged, messages=True):
            if isinstance(r, Message):
                counts[r.channel_id] = counts.get(r.channel_id, 0) + 1
                lo = r.log_time if lo is None else min(lo, r.log_time)
                hi = r.log_time if hi is None else max(hi, r.log_time)
        self._make_topics()
        for cid, t in self.topics.items():
            t.count = counts.pop(cid, 0)
        if counts:
            self.damage.append(f"{self.label}: {sum(counts.values())} messages on undeclared channel id(s) "
                               f"{sorted(counts)}: not readable")
        self.time_range = (lo, hi) if lo is not None else None

    def _metadata(self, rec: Metadata) -> None:
        if rec.name == SESSION_METADATA_NAME:
            self.session.update(rec.metadata)
        elif rec.name == "rosbag2":
            self.rosbag2_metadata = rec.metadata.get("serialized_metadata", "")

    def _make_topics(self) -> None:
        self.topics = {cid: self._topic(ch) for cid, ch in self.channels.items()}

    def _topic(self, ch: Channel) -> StoredTopic:
        sc = self.schemas.get(ch.schema_id)
        qos, problem = normalize_qos(ch.metadata.get("offered_qos_profiles", ""))
        if problem:
            self.notes.append(f"{self.label}: channel {ch.topic}: {problem}")
        extra = {"channel_id": ch.id, "message_encoding": ch.message_encoding, "metadata": dict(ch.metadata),
                 "schema_id": ch.schema_id, "schema_name": sc.name if sc else "",
                 "schema_encoding": sc.encoding if sc else ""}
        t = StoredTopic(ch.id, ch.topic, message_type_name(sc.name) if sc else "", sc.name if sc else "",
                        ch.message_encoding, qos, ch.metadata.get("topic_type_hash", ""), extra=extra)
        if sc is not None and sc.encoding in ROS2_DEFINITION_ENCODINGS and sc.data:
            t.definition, t.definition_encoding = sc.data.decode("utf8", "replace"), sc.encoding
        if ch.schema_id == 0:
            t.problem = (f"schemaless channel (schema id 0, message encoding {ch.message_encoding!r}): "
                         "its messages have no type")
        elif sc is None:
            t.problem = f"channel's schema id {ch.schema_id} is not declared in {self.label.name}"
        elif ch.message_encoding != "cdr":
            t.problem = (f"message encoding {ch.message_encoding!r} (schema {sc.name!r}, encoding {sc.encoding!r}) "
                         "is not ROS 2 CDR")
        return t

    # -- records ---------------------------------------------------------------------------
    def records(self, on_damage: DamageHandler = _ignore, *, messages: bool = True) -> Iterator:
        """Every record of the file in order (chunks broken up), schemas/channels/metadata kept.

        Damage (cut record, bad chunk CRC) goes to ``on_damage(text, messages_so_far)``; a bad
        chunk is skipped, a cut record ends the file.
        """
        n = 0
        try:
            fh = open(self.path, "rb")
        except OSError as exc:
            raise BagNotFoundError(f"{self.label}: {exc.strerror}", self.label) from None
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
                    on_damage(f"{self.label}: truncated or corrupt record after {n} messages ({exc!r})", n)
                    return
                if isinstance(rec, Chunk):
                    self.chunk_compression.add(rec.compression)
                    try:
                        inner = breakup_chunk(rec, validate_crc=True)
                    except _DAMAGE as exc:
                        on_damage(f"{self.label}: corrupt chunk after {n} messages ({exc!r}), chunk skipped", n)
                        continue
                else:
                    inner = [rec]
                for r in inner:
                    if isinstance(r, Message):
                        n += 1
                        if messages:
                            yield r
                        continue
                    if isinstance(r, Header):
                        self.profile, self.library = r.profile, r.library
                    elif isinstance(r, Schema):
                        self.schemas[r.id] = r
                    elif isinstance(r, Channel):
                        self.channels[r.id] = r
                        if r.id not in self.topics:
                            self.topics[r.id] = self._topic(r)
                    elif isinstance(r, Metadata):
                        self._metadata(r)
                    elif isinstance(r, Footer):
                        return
                    yield r

    def messages(self, channel_ids: set[int] | None = None, on_damage: DamageHandler = _ignore) -> Iterator:
        """(topic, log_time, data, publish_time, sequence) of the chosen channels, in file order."""
        for r in self.records(on_damage):
            if not isinstance(r, Message):
                continue
            if channel_ids is not None and r.channel_id not in channel_ids:
                continue
            t = self.topics.get(r.channel_id)
            if t is None:
                on_damage(f"{self.label}: message on undeclared channel id {r.channel_id}", 0)
                continue
            yield t, r.log_time, r.data, r.publish_time, r.sequence

    def close(self) -> None:
        pass
