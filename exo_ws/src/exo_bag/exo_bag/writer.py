"""rosbag2 bag writer in MCAP storage (Jazzy's default), self-describing, split by size/duration.

Layout written (the same as ``ros2 bag record -s mcap`` on Jazzy, readable by rosbags, the
``mcap`` library and Foxglove):

- ``<bag>/`` directory, refused if it exists (:class:`BagExistsError`);
- ``<bag>/<name>_<i>.mcap`` storage files, profile ``ros2``; every file carries a schema
  (encoding ``ros2msg``, the concatenated ``.msg`` definition) per message type and a channel per
  topic (message encoding ``cdr``, metadata ``offered_qos_profiles`` + ``topic_type_hash``);
- an MCAP metadata record ``exo_session`` at the START of every file with the session data
  (subject, session, profile, git revision...): it survives a SIGKILL, and ``recover_bag``
  restores the bag's ``custom_data`` from it;
- ``<bag>/metadata.yaml`` (rosbag2 version 9, as Jazzy's ``ros2 bag record`` writes it: QoS
  profiles as a YAML list with enum names, ``type_description_hash``, ``files``, ``custom_data``,
  ``ros_distro``) written on :meth:`BagWriter.close`, with ``custom_data`` = the session data;
  the same content in a ``rosbag2`` metadata record at the end of every file;
- every file carries chunk, summary and data-section CRCs (``exo bag info`` and the ``mcap``
  library's CRC-validating readers read it without a note: test_bag_formats.py).

Crash safety: the open chunk is flushed to the file every ``flush_period`` seconds of wall time
(and whenever it exceeds ``chunk_size`` bytes), so a killed recorder loses at most the last
``flush_period`` of data; the rest is recovered chunk by chunk (``reader.recover_bag``).

Timestamps are integer nanoseconds (ROS time of reception). Payloads are raw CDR bytes.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from io import StringIO
from pathlib import Path
from typing import Mapping, Sequence

from mcap.writer import CompressionType, Writer as McapWriter
from ruamel.yaml import YAML

from .errors import BagExistsError, BagWriteError
from .typestore import exo_typestore, message_definition

ROSBAG2_VERSION = 9
SESSION_METADATA_NAME = "exo_session"
DEFAULT_CHUNK_SIZE = 768 * 1024  # bytes, rosbag2's default MCAP chunk size

# rosbag2 default offered QoS (reliable, volatile, keep last 10) when the publisher is unknown.
DEFAULT_QOS: dict = {
    "history": "keep_last", "depth": 10, "reliability": "reliable", "durability": "volatile",
    "deadline": {"sec": 0, "nsec": 0}, "lifespan": {"sec": 0, "nsec": 0},
    "liveliness": "automatic", "liveliness_lease_duration": {"sec": 0, "nsec": 0},
    "avoid_ros_namespace_conventions": False,
}


def normalize_topic(topic: str) -> str:
    """Fully qualified topic name: ``joint_torques`` -> ``/joint_torques``."""
    topic = str(topic).strip()
    if not topic:
        raise BagWriteError("empty topic name")
    return topic if topic.startswith("/") else "/" + topic


def dump_yaml(data) -> str:
    """YAML text as rosbag2 writes it (block style)."""
    yaml = YAML(typ="safe")
    yaml.default_flow_style = False
    out = StringIO()
    yaml.dump(data, out)
    return out.getvalue()


@dataclass
class TopicInfo:
    """One recorded topic: type, definition, hash, offered QoS profiles, message count."""

    topic: str
    msgtype: str
    msgdef: str
    rihs01: str
    qos_profiles: list = field(default_factory=list)
    count: int = 0


@dataclass
class _FileInfo:
    path: Path
    start_ns: int = 2**63 - 1
    end_ns: int = 0
    count: int = 0
    size: int = 0  # bytes of message records written (payload + 31 B record header)


class BagWriter:
    """Write a rosbag2 MCAP bag.

    Parameters
    ----------
    path: bag directory to create (must not exist).
    custom_data: session metadata ``{str: str}`` stored in ``metadata.yaml`` ``custom_data``.
    split_size: bytes of messages per storage file before a new one is started (0 = no split).
    split_duration: seconds of message time per storage file (0 = no split).
    chunk_size: MCAP chunk size in bytes; compression: ``none``, ``lz4`` or ``zstd``.
    flush_period: seconds of wall time between forced chunk flushes (crash safety).
    typestore: rosbags typestore for definitions (default: Jazzy + exo_msgs).
    """

    def __init__(
        self,
        path: str | Path,
        *,
        custom_data: Mapping[str, str] | None = None,
        split_size: int = 0,
        split_duration: float = 0.0,
        chunk_size: int = DEFAULT_CHUNK_SIZE,
        compression: str = "none",
        flush_period: float = 1.0,
        typestore=None,
    ):
        self.path = Path(path)
        if self.path.exists():
            raise BagExistsError(f"bag {self.path} exists already, not overwriting", self.path)
        if split_size < 0 or split_duration < 0:
            raise BagWriteError(f"split_size/split_duration must be >= 0 (got {split_size}, {split_duration})")
        comp = {"none": CompressionType.NONE, "": CompressionType.NONE,
                "lz4": CompressionType.LZ4, "zstd": CompressionType.ZSTD}
        if compression not in comp:
            raise BagWriteError(f"compression must be one of none/lz4/zstd, got {compression!r}")
        self.custom_data = {str(k): str(v) for k, v in (custom_data or {}).items()}
        self.split_size = int(split_size)
        self.split_duration_ns = int(round(split_duration * 1e9))
        self.chunk_size = int(chunk_size)
        self.compression = comp[compression]
        self.compression_name = "" if compression in ("none", "") else compression
        self.flush_period = float(flush_period)
        self.typestore = typestore if typestore is not None else exo_typestore()
        self.topics: dict[str, TopicInfo] = {}
        self.files: list[_FileInfo] = []
        self._mcap: McapWriter | None = None
        self._stream = None
        self._schema_ids: dict[str, int] = {}
        self._channel_ids: dict[str, int] = {}
        self._last_flush = time.monotonic()
        self._closed = False
        self.path.mkdir(parents=True)
        self._open_file()

    # -- files ---------------------------------------------------------------------------
    def _open_file(self) -> None:
        info = _FileInfo(self.path / f"{self.path.name}_{len(self.files)}.mcap")
        self._stream = open(info.path, "xb")
        # data-section CRC on: the mcap library's StreamReader(validate_crcs=True) then checks every byte
        self._mcap = McapWriter(self._stream, chunk_size=self.chunk_size, compression=self.compression,
                                enable_data_crcs=True)
        self._mcap.start(profile="ros2", library="exo_bag.writer")
        self._mcap.add_metadata(SESSION_METADATA_NAME, dict(self.custom_data))
        self._schema_ids.clear()
        self._channel_ids.clear()
        for topic in self.topics.values():
            self._register(topic)
        self.files.append(info)

    def _finish_file(self) -> None:
        assert self._mcap is not None and self._stream is not None
        self._mcap.add_metadata("rosbag2", {
            "serialized_metadata": dump_yaml(self._metadata()["rosbag2_bagfile_information"]),
            "ros_distro": "jazzy",
        })
        self._mcap.finish()
        self._stream.close()
        self._mcap = None
        self._stream = None

    def _register(self, info: TopicInfo) -> None:
        assert self._mcap is not None
        if info.msgtype not in self._schema_ids:
            self._schema_ids[info.msgtype] = self._mcap.register_schema(
                info.msgtype, "ros2msg", info.msgdef.encode("utf8"))
        self._channel_ids[info.topic] = self._mcap.register_channel(
            info.topic, "cdr", self._schema_ids[info.msgtype],
            {"offered_qos_profiles": dump_yaml(info.qos_profiles).strip() if info.qos_profiles else "",
             "topic_type_hash": info.rihs01})

    # -- public API ----------------------------------------------------------------------
    def add_topic(
        self,
        topic: str,
        msgtype: str,
        *,
        qos_profiles: Sequence[Mapping] | None = None,
        msgdef: str | None = None,
        rihs01: str | None = None,
    ) -> TopicInfo:
        """Declare a topic of type ``msgtype`` (``pkg/msg/Name``) before writing to it.

        ``qos_profiles``: the publishers' offered QoS as rosbag2 dicts (see ``DEFAULT_QOS``).
        ``msgdef``/``rihs01``: definition text and hash; taken from the typestore when omitted
        (raises ``MissingDefinitionError`` if the type is unknown).
        """
        self._check_open()
        topic = normalize_topic(topic)
        if topic in self.topics:
            if self.topics[topic].msgtype != msgtype:
                raise BagWriteError(f"topic {topic} already recorded as {self.topics[topic].msgtype}, not {msgtype}")
            return self.topics[topic]
        if msgdef is None or rihs01 is None:
            msgdef, rihs01 = message_definition(self.typestore, msgtype)
        info = TopicInfo(topic, msgtype, msgdef, rihs01, [dict(q) for q in (qos_profiles or [DEFAULT_QOS])])
        self.topics[topic] = info
        self._register(info)
        return info

    def write(self, topic: str, timestamp: int, data: bytes | memoryview) -> None:
        """Store one raw CDR message of ``topic`` received at ``timestamp`` (ns)."""
        self._check_open()
        topic = topic if topic in self._channel_ids else normalize_topic(topic)
        if topic not in self._channel_ids:
            raise BagWriteError(f"topic {topic} was not added (call add_topic first)", self.path)
        timestamp = int(timestamp)
        current = self.files[-1]
        if current.count and (
            (self.split_size and current.size >= self.split_size)
            or (self.split_duration_ns and timestamp - current.start_ns >= self.split_duration_ns)
        ):
            self._finish_file()
            self._open_file()
            current = self.files[-1]
        info = self.topics[topic]
        self._mcap.add_message(self._channel_ids[topic], log_time=timestamp, data=bytes(data),
                               publish_time=timestamp, sequence=info.count)
        info.count += 1
        current.count += 1
        current.size += len(data) + 31
        current.start_ns = min(current.start_ns, timestamp)
        current.end_ns = max(current.end_ns, timestamp)
        now = time.monotonic()
        if self.flush_period > 0 and now - self._last_flush >= self.flush_period:
            self.flush()

    def write_message(self, topic: str, timestamp: int, msg) -> None:
        """Serialize a rosbags message object (typestore class) to CDR and store it."""
        topic_n = normalize_topic(topic)
        if topic_n not in self.topics:
            self.add_topic(topic_n, msg.__msgtype__)
        self.write(topic_n, timestamp, self.typestore.serialize_cdr(msg, self.topics[topic_n].msgtype))

    def flush(self) -> None:
        """Write the open chunk to the file now (what a SIGKILL after this would keep)."""
        self._check_open()
        self._mcap.flush()
        self._last_flush = time.monotonic()

    def flush_if_due(self) -> bool:
        """Flush when ``flush_period`` has passed since the last flush (call from a timer)."""
        if self._closed or self.flush_period <= 0 or time.monotonic() - self._last_flush < self.flush_period:
            return False
        self.flush()
        return True

    def close(self) -> None:
        """Finish the storage file (summary, footer) and write ``metadata.yaml``. Idempotent."""
        if self._closed:
            return
        self._finish_file()
        self._closed = True
        tmp = self.path / "metadata.yaml.tmp"
        tmp.write_text(dump_yaml(self._metadata()), "utf8")
        tmp.replace(self.path / "metadata.yaml")

    @property
    def message_count(self) -> int:
        return sum(t.count for t in self.topics.values())

    def _check_open(self) -> None:
        if self._closed:
            raise BagWriteError(f"bag {self.path} is closed", self.path)

    def _metadata(self) -> dict:
        return build_metadata(self.files, self.topics.values(), self.custom_data, self.compression_name)

    def __enter__(self) -> "BagWriter":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def build_metadata(files, topics, custom_data: Mapping[str, str], compression: str = "") -> dict:
    """rosbag2 ``metadata.yaml`` content (version 9) for storage ``files`` and ``topics``.

    ``files``: objects with ``path``, ``start_ns``, ``end_ns``, ``count``; ``topics``: TopicInfo.
    """
    files = list(files)
    counted = [f for f in files if f.count]
    start = min((f.start_ns for f in counted), default=0)
    end = max((f.end_ns for f in counted), default=0)
    return {"rosbag2_bagfile_information": {
        "version": ROSBAG2_VERSION,
        "storage_identifier": "mcap",
        "relative_file_paths": [f.path.name for f in files],
        "duration": {"nanoseconds": max(0, end - start)},
        "starting_time": {"nanoseconds_since_epoch": start},
        "message_count": sum(f.count for f in files),
        "topics_with_message_count": [
            {"topic_metadata": {
                "name": t.topic, "type": t.msgtype, "serialization_format": "cdr",
                "offered_qos_profiles": [dict(q) for q in t.qos_profiles],
                "type_description_hash": t.rihs01},
             "message_count": t.count}
            for t in topics
        ],
        "compression_format": "",
        "compression_mode": "",
        "files": [
            {"path": f.path.name,
             "starting_time": {"nanoseconds_since_epoch": f.start_ns if f.count else 0},
             "duration": {"nanoseconds": max(0, f.end_ns - f.start_ns) if f.count else 0},
             "message_count": f.count}
            for f in files
        ],
        "custom_data": dict(custom_data) or None,
        "ros_distro": "jazzy",
    }}
