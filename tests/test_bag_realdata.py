"""The bag reader over real bags written by other software (optional data, read-only, in place).

Bags by the rosbag2 C++ writers (``ros2 bag``; metadata versions 4-8, SQLite3 and MCAP, zstd
FILE / MESSAGE / chunk compression, split files, a subfolder in ``relative_file_paths``, a lone
``.mcap``), by rosbags (an older ``sensor_msgs/Range``), and the MCAP conformance files of the MCAP
reference writer (each with its expected records as ``.json``). Truth: the SQLite ``messages``
table and the MCAP message records read directly, the conformance ``.json`` files, the RIHS01
hashes rosbag2 recorded, and the SQLite3 / MCAP twins of the same recording.
"""
from __future__ import annotations

import json
import sqlite3
import tempfile
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
import zstandard
from mcap.records import Channel, Message
from mcap.stream_reader import StreamReader

from exo_bag.errors import UndecodableError
from exo_bag.info import bag_info
from exo_bag.reader import BagReader
from exo_bag.storage_mcap import McapFile
from exo_estimation.optional_data import realdata_dir

pytestmark = pytest.mark.realdata
ROOT = (realdata_dir() / "bags") if realdata_dir() and (realdata_dir() / "bags").is_dir() else None


def _bags() -> list:
    if ROOT is None:
        return [pytest.param(None, id="absent")]
    out = [d for d in sorted((ROOT / "ros2_rosbag2").iterdir()) if d.is_dir()]
    out += [f for d in out for f in sorted(d.glob("*.mcap")) if not (d / "metadata.yaml").exists()]  # lone file
    for d in sorted((ROOT / "geocamxyz_rosbags-rs").iterdir()):
        out += [d, *sorted(d.glob("*.db3"))]
    return [pytest.param(p, id=str(p.relative_to(ROOT))) for p in out]


def _conformance() -> list:
    if ROOT is None:
        return [pytest.param(None, id="absent")]
    return [pytest.param(p, id=p.name) for p in sorted((ROOT / "foxglove_mcap_conformance").glob("*/*.mcap"))]


def storage_counts(path: Path) -> Counter:
    """Messages per topic read directly from storage: SQLite ``messages`` rows, MCAP message records."""
    files = [path] if path.is_file() else sorted(
        p for p in path.rglob("*") if p.name.endswith((".db3", ".mcap", ".db3.zstd", ".mcap.zstd")))
    out: Counter = Counter()
    with tempfile.TemporaryDirectory() as tmp:
        for f in files:
            if f.name.endswith(".zstd"):
                plain = Path(tmp) / f.name[:-5]
                plain.write_bytes(zstandard.ZstdDecompressor().stream_reader(f.read_bytes()).read())
                f = plain
            if f.suffix == ".db3":
                db = sqlite3.connect(f"file:{f}?mode=ro&immutable=1", uri=True)
                out.update(dict(db.execute("SELECT topics.name, COUNT(*) FROM messages JOIN topics "
                                           "ON topics.id = messages.topic_id GROUP BY topics.name")))
                db.close()
            else:
                chans = {}
                with open(f, "rb") as fh:
                    for r in StreamReader(fh, validate_crcs=True).records:
                        if isinstance(r, Channel):
                            chans[r.id] = r.topic
                        elif isinstance(r, Message):
                            out[chans[r.channel_id]] += 1
    return out


def snapshot(folder: Path) -> dict:
    return {str(p.relative_to(folder)): (p.stat().st_size, p.stat().st_mtime_ns)
            for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.mark.parametrize("bag", _bags())
def test_every_message_read_and_decoded_or_named(bag):
    folder = bag if bag.is_dir() else bag.parent
    before = snapshot(folder)
    truth = storage_counts(bag)
    with BagReader(bag) as r:
        assert {t: n for t, n in r.counts.items() if n} == dict(truth)
        read: Counter = Counter()
        named: Counter = Counter()
        for m in r.messages():
            read[m.topic] += 1
            try:
                m.decode()
            except UndecodableError as exc:
                assert exc.topic == m.topic and exc.msgtype == m.msgtype and exc.reason
                named[(m.topic, exc.reason)] += 1
        assert read == truth
        assert not named, named  # every message of these bags decodes
        assert r.problems == []
    info = bag_info(bag)
    assert {t["name"]: t["messages"] for t in info["topics"] if t["messages"]} == dict(truth)
    assert set(info["decodable_topics"]) >= set(truth)
    assert snapshot(folder) == before  # nothing written into the folder (no -shm / -wal / journal)


def _flat(x):
    if hasattr(x, "__dataclass_fields__"):
        return {k: _flat(getattr(x, k)) for k in x.__dataclass_fields__ if k != "__msgtype__"}
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, (list, tuple)):
        return [_flat(v) for v in x]
    return x


@pytest.mark.parametrize("name", ["rosbag2_py_{}_talker", "rosbag2_py_{}_wbag", "rosbag2_tests_{}_cdr_test"])
def test_sqlite3_and_mcap_twins_decode_equal(name):
    # the same recording in both storages (the service-event bags are two recordings: not compared)
    if ROOT is None:
        pytest.skip("no bags")
    got = {}
    for storage in ("sqlite3", "mcap"):
        r = BagReader(ROOT / "ros2_rosbag2" / name.format(storage))
        got[storage] = sorted((m.topic, m.timestamp, json.dumps(_flat(m.decode()), sort_keys=True))
                              for m in r.messages())
    assert got["sqlite3"] == got["mcap"] and got["mcap"]


def test_the_silently_empty_sqlite3_talker_reads_with_its_qos_difference_noted():
    if ROOT is None:
        pytest.skip("no bags")
    r = BagReader(ROOT / "ros2_rosbag2" / "rosbag2_py_sqlite3_talker")
    assert [m.decode().data for m in r.messages(["/topic"])] == [f"Hello, world! {i}" for i in range(10)]
    assert any("/topic: offered QoS in metadata.yaml differs from the storage's" in n for n in r.notes)
    # its stored definition of rcl_interfaces/msg/Log is one line ('uint8 level'): the typestore decodes
    s = r.statuses()["/rosout"]
    assert s.decodable and s.definition == "typestore" and s.replayable


def _rosidl_hash_of(store, name: str) -> str:
    """rosbags' RIHS01 with `char` hashed as rosidl hashes it (uint8)."""
    from exo_bag.decoding import store_of

    def fix(node):
        if node == ("char", 0):
            return ("uint8", 0)
        return tuple(fix(v) for v in node) if isinstance(node, tuple) else (
            [fix(v) for v in node] if isinstance(node, list) else node)
    types = {k: fix(v) for k, v in store.fielddefs.items()}
    return store_of({name: types[name], **{k: v for k, v in types.items() if k != name}}, store).hash_rihs01(name)


@pytest.mark.parametrize("storage", ["sqlite3", "mcap"])
def test_service_event_types_hash_as_rosbag2_recorded(storage):
    if ROOT is None:
        pytest.skip("no bags")
    r = BagReader(ROOT / "ros2_rosbag2" / f"rosbag2_tests_{storage}_bag_with_topics_and_service_events")
    topic = "/test_service1/_service_event"
    events = [m.decode() for m in r.messages([topic])]
    assert [e.info.sequence_number for e in events] == [1, 1, 2, 2]
    assert all(len(e.request) + len(e.response) == 1 for e in events)
    store = r.decoder.decodings("test_msgs/srv/BasicTypes_Event")[0][0].store
    assert _rosidl_hash_of(store, "test_msgs/srv/BasicTypes_Event") == r.type_hashes[topic]


def test_range_written_before_its_variance_field():
    if ROOT is None:
        pytest.skip("no bags")
    r = BagReader(ROOT / "geocamxyz_rosbags-rs" / "test_bag_sqlite3")
    s = r.statuses()["/test/sensor_msgs/range"]
    assert s.decodable and s.definition == "bag" and not s.replayable
    ranges = [m.decode() for m in r.messages(["/test/sensor_msgs/range"])]
    assert len(ranges) == 2 and not hasattr(ranges[0], "variance")
    standard = {"/test/sensor_msgs/imu", "/test/geometry_msgs/wrench_stamped", "/test/sensor_msgs/joint_state"}
    assert all(r.statuses()[t].replayable for t in standard)


def _fields(rec: dict) -> dict:
    return dict(rec["fields"])


@pytest.mark.parametrize("mcap", _conformance())
def test_conformance_files_list_their_expected_records(mcap):
    expected = json.loads(mcap.with_suffix(".json").read_text())["records"]
    by_type: dict[str, list] = {}
    for rec in expected:
        by_type.setdefault(rec["type"], []).append(_fields(rec))
    before = snapshot(mcap.parent)
    info = bag_info(mcap)
    (f,) = info["files"]
    (header,) = by_type["Header"]
    assert (f["profile"], f["library"]) == (header["profile"], header["library"])
    mf = McapFile(mcap)
    schemas = {int(s["id"]): s for s in by_type.get("Schema", [])}
    assert {sid: (s.name, s.encoding, list(s.data)) for sid, s in mf.schemas.items()} == {
        sid: (s["name"], s["encoding"], [int(b) for b in s["data"]]) for sid, s in schemas.items()}
    channels = {int(c["id"]): c for c in by_type.get("Channel", [])}
    listed = {t["mcap"]["channel_id"]: t for t in info["topics"]}
    assert set(listed) == set(channels)
    for cid, c in channels.items():
        t = listed[cid]
        assert (t["name"], t["mcap"]["message_encoding"], t["mcap"]["metadata"], t["mcap"]["schema_id"]) == (
            c["topic"], c["message_encoding"], c["metadata"], int(c["schema_id"]))
        assert not t["decodable"] and t["reason"]  # not ROS 2 CDR: said so
    msgs = [(m.topic, m.timestamp, m.publish_time, m.sequence, list(m.data)) for m in BagReader(mcap).messages()]
    assert msgs == [(channels[int(m["channel_id"])]["topic"], int(m["log_time"]), int(m["publish_time"]),
                     int(m["sequence"]), [int(b) for b in m["data"]]) for m in by_type.get("Message", [])]
    for st in by_type.get("Statistics", []):
        assert info["messages"] == int(st["message_count"])
        if int(st["message_count"]):
            assert (info["start_ns"], info["end_ns"]) == (int(st["message_start_time"]), int(st["message_end_time"]))
        assert {listed[int(k)]["name"]: int(v) for k, v in st["channel_message_counts"].items()} == {
            t["name"]: t["messages"] for t in info["topics"]}
    assert snapshot(mcap.parent) == before
