"""Bag writer/reader core: self-describing MCAP, metadata, split, named errors, recovery."""
import os
from pathlib import Path

import pytest
from mcap.reader import make_reader
from rosbags.rosbag2 import Reader as RosbagsReader, StoragePlugin, Writer as RosbagsWriter

from exo_bag.reader import BagReader, recover_bag
from exo_bag.typestore import exo_msgtypes, exo_typestore, message_definition
from exo_bag.writer import BagWriter
from exo_bag.errors import (BagCorruptError, BagExistsError, BagTruncatedError,
                                   MissingDefinitionError, UnknownTopicError)

TS = exo_typestore()


def status(i):
    H, T = TS.types["std_msgs/msg/Header"], TS.types["builtin_interfaces/msg/Time"]
    return TS.types["exo_msgs/msg/GameStatus"](
        header=H(stamp=T(sec=i, nanosec=7), frame_id=f"f{i}"), game="overhead", session="WE",
        block=i % 5 + 1, trial=i, phase=2, result=1, target_id=3 * i, trial_time=0.25 * i)


def wrench(i):
    TS_ = TS.types
    w = TS_["geometry_msgs/msg/Wrench"](force=TS_["geometry_msgs/msg/Vector3"](x=i, y=2.0, z=-9.81 * i),
                                         torque=TS_["geometry_msgs/msg/Vector3"](x=0.5, y=-0.5, z=float(i)))
    return TS_["geometry_msgs/msg/WrenchStamped"](
        header=TS_["std_msgs/msg/Header"](stamp=TS_["builtin_interfaces/msg/Time"](sec=i, nanosec=0),
                                          frame_id="LeftFoot"), wrench=w)


def write_bag(path, n=40, **kw):
    with BagWriter(path, custom_data={"subject": "S07", "session": "WE", "profile": "p", "git_revision": "abc"},
                   **kw) as w:
        for i in range(n):
            w.write_message("game/status", (i + 1) * 10**7, status(i))
            w.write_message("shoes/left", (i + 1) * 10**7 + 1, wrench(i))
    return Path(path)


def test_type_hashes_match_rosidl_generated(tmp_path):
    # rosbags' RIHS01 of every exo_msgs type equals the hash rosidl wrote into the installed .json
    import json
    from exo_bag.typestore import exo_msg_dir
    for t in exo_msgtypes():
        doc = json.loads((exo_msg_dir() / (t.split("/")[-1] + ".json")).read_text())
        assert message_definition(TS, t)[1] == doc["type_hashes"][0]["hash_string"], t


def test_round_trip_own_reader_rosbags_and_mcap(tmp_path):
    bag = write_bag(tmp_path / "b")
    r = BagReader(bag)
    assert r.custom_data == {"subject": "S07", "session": "WE", "profile": "p", "git_revision": "abc"}
    assert r.counts == {"/game/status": 40, "/shoes/left": 40}
    got = [m.decode() for m in r.messages(["game/status"])]
    assert [g.trial for g in got] == list(range(40)) and got[3].trial_time == 0.75 and got[3].header.frame_id == "f3"
    with RosbagsReader(bag) as rr:
        assert rr.message_count == 80
        msgs = [TS.deserialize_cdr(d, c.msgtype) for c, _, d in rr.messages() if c.topic == "/shoes/left"]
        assert msgs[5].wrench.force.z == pytest.approx(-9.81 * 5)
    with open(next(bag.glob("*.mcap")), "rb") as fh:
        summary = make_reader(fh).get_summary()
    schemas = {s.id: s for s in summary.schemas.values()}
    for ch in summary.channels.values():  # a schema with the full ros2msg definition per channel
        sc = schemas[ch.schema_id]
        assert sc.encoding == "ros2msg" and ch.message_encoding == "cdr"
        assert sc.data.decode() == message_definition(TS, sc.name)[0]
        assert "reliability" in ch.metadata["offered_qos_profiles"]


def test_refuses_to_overwrite(tmp_path):
    (tmp_path / "b").mkdir()
    with pytest.raises(BagExistsError, match="b exists"):
        BagWriter(tmp_path / "b")


def test_split_by_size_and_duration(tmp_path):
    bag = write_bag(tmp_path / "s", split_size=2000)
    files = sorted(bag.glob("*.mcap"))
    assert len(files) > 2
    assert [m.decode().trial for m in BagReader(bag).messages(["game/status"])] == list(range(40))
    with RosbagsReader(bag) as rr:
        assert rr.message_count == 80
    bag2 = write_bag(tmp_path / "d", split_duration=0.1)  # messages span 0.4 s
    assert len(list(bag2.glob("*.mcap"))) == 4


def test_unknown_topic_named(tmp_path):
    r = BagReader(write_bag(tmp_path / "b"))
    with pytest.raises(UnknownTopicError, match="/nope"):
        list(r.messages(["nope"]))


def test_missing_definition_named(tmp_path):
    with BagWriter(tmp_path / "m") as w:
        w.add_topic("mystery", "foo_msgs/msg/Bar", msgdef="", rihs01="")
        w.write("mystery", 5, b"\x00\x01\x00\x00\x01\x02")
    r = BagReader(tmp_path / "m")
    (m,) = list(r.messages())
    assert m.data == b"\x00\x01\x00\x00\x01\x02"  # what can be read is read
    with pytest.raises(MissingDefinitionError, match="foo_msgs/msg/Bar.*mystery"):
        m.decode()


def test_self_describing_type_unknown_to_typestore(tmp_path):
    text = "float64 x\nstring name\n"
    store = exo_typestore()
    with BagWriter(tmp_path / "c") as w:
        w.add_topic("custom", "lab_msgs/msg/Thing", msgdef=text, rihs01="RIHS01_00")
        from rosbags.typesys import get_types_from_msg, get_typestore, Stores
        ts2 = get_typestore(Stores.EMPTY)
        ts2.register(get_types_from_msg(text, "lab_msgs/msg/Thing"))
        w.write("custom", 1, ts2.serialize_cdr(ts2.types["lab_msgs/msg/Thing"](x=2.5, name="ok"), "lab_msgs/msg/Thing"))
    assert "lab_msgs/msg/Thing" not in store.fielddefs
    (m,) = list(BagReader(tmp_path / "c").messages())
    assert m.decode().x == 2.5 and m.decode().name == "ok"


def _kill_copy(bag: Path, keep_fraction: float) -> Path:
    """Simulate SIGKILL: no metadata.yaml, storage file cut."""
    f = next(bag.glob("*.mcap"))
    os.truncate(f, int(os.path.getsize(f) * keep_fraction))
    (bag / "metadata.yaml").unlink()
    return f


def test_truncated_bag_error_names_file_and_recovery(tmp_path):
    bag = write_bag(tmp_path / "k", n=400, chunk_size=4000)
    f = _kill_copy(bag, 0.6)
    with pytest.raises(BagTruncatedError, match="recover_bag"):
        BagReader(bag)
    lenient = BagReader(bag, strict=False)
    n_prefix = sum(1 for _ in lenient.messages())
    assert 0.4 * 800 < n_prefix < 0.6 * 800 and any(str(f) in p for p in lenient.problems)
    rep = recover_bag(bag)
    assert rep.message_count == n_prefix and rep.rewritten == [f]
    r = BagReader(bag)  # strict now passes
    trials = [m.decode().trial for m in r.messages(["game/status"])]
    assert trials == list(range(len(trials)))  # an intact prefix, in order
    assert r.custom_data["subject"] == "S07"
    with RosbagsReader(bag) as rr:
        assert rr.message_count == n_prefix
    with open(f, "rb") as fh:
        assert make_reader(fh).get_summary().statistics.message_count == n_prefix


def test_cut_footer_only_is_named(tmp_path):
    bag = write_bag(tmp_path / "t")
    f = next(bag.glob("*.mcap"))
    os.truncate(f, os.path.getsize(f) - 3)
    with pytest.raises(BagTruncatedError, match=str(f)):
        BagReader(bag)


def test_corrupt_chunk_named_and_skipped(tmp_path):
    bag = write_bag(tmp_path / "c", n=400, chunk_size=4000)
    f = next(bag.glob("*.mcap"))
    data = bytearray(f.read_bytes())
    mid = len(data) // 3
    data[mid:mid + 64] = bytes(64)  # zero some bytes inside a chunk (CRC no longer matches)
    f.write_bytes(bytes(data))
    with pytest.raises(BagCorruptError, match=str(f)) as exc:
        list(BagReader(bag).messages())
    assert exc.value.messages_read > 0
    lenient = BagReader(bag, strict=False)
    n = sum(1 for _ in lenient.messages())
    assert exc.value.messages_read < n < 800 and lenient.problems


def test_reads_rosbags_sqlite3_bag(tmp_path):
    bag = tmp_path / "sq"
    with RosbagsWriter(bag, version=9, storage_plugin=StoragePlugin.SQLITE3) as w:
        c = w.add_connection("/shoes/left", "geometry_msgs/msg/WrenchStamped", typestore=TS)
        for i in range(5):
            w.write(c, i * 1000, TS.serialize_cdr(wrench(i), c.msgtype))
    r = BagReader(bag)
    assert r.storage == "sqlite3" and r.counts == {"/shoes/left": 5}
    assert [m.decode().wrench.torque.z for m in r.messages()] == [0.0, 1.0, 2.0, 3.0, 4.0]


# keys of metadata.yaml version 9 as rosbag2 (Jazzy) writes them (rosbag2_storage yaml.hpp)
JAZZY_V9_KEYS = {"version", "storage_identifier", "duration", "starting_time", "message_count",
                 "topics_with_message_count", "compression_format", "compression_mode", "relative_file_paths",
                 "files", "custom_data", "ros_distro"}


def test_written_bag_passes_the_reader_and_the_mcap_librarys_crc_checked_reading(tmp_path):
    import yaml
    from mcap.records import DataEnd, Message
    from mcap.stream_reader import StreamReader
    bag = write_bag(tmp_path / "w", split_size=3000, compression="zstd")
    r = BagReader(bag)
    assert r.version == 9 and r.notes == [] and r.problems == []  # metadata and storage agree in every detail
    assert all(s.replayable and s.definition == "bag" for s in r.statuses().values())
    info = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert set(info) == JAZZY_V9_KEYS and info["version"] == 9 and info["ros_distro"] == "jazzy"
    for t in info["topics_with_message_count"]:
        tm = t["topic_metadata"]
        assert set(tm) == {"name", "type", "serialization_format", "offered_qos_profiles", "type_description_hash"}
        assert isinstance(tm["offered_qos_profiles"], list) and tm["offered_qos_profiles"][0]["reliability"] == "reliable"
    files = sorted(bag.glob("*.mcap"))
    assert len(files) > 2 and info["relative_file_paths"] == [f.name for f in sorted(files, key=lambda p: int(p.stem.rsplit("_", 1)[1]))]
    total = 0
    for f in files:
        with open(f, "rb") as fh:
            recs = list(StreamReader(fh, validate_crcs=True).records)  # chunk and data-section CRCs checked
        (end,) = [x for x in recs if isinstance(x, DataEnd)]
        assert end.data_section_crc != 0
        streamed = [(x.channel_id, x.log_time, x.data) for x in recs if isinstance(x, Message)]
        with open(f, "rb") as fh:
            rd = make_reader(fh, validate_crcs=True)
            indexed = [(c.id, m.log_time, m.data) for _, c, m in rd.iter_messages(log_time_order=False)]
            summary = rd.get_summary()
            meta = {m.name: m.metadata for m in rd.iter_metadata()}
        assert sorted(indexed) == sorted(streamed) and summary.statistics.message_count == len(streamed)
        assert yaml.safe_load(meta["rosbag2"]["serialized_metadata"])["version"] == 9
        assert meta["exo_session"]["subject"] == "S07"
        total += len(streamed)
    assert total == 80 == sum(r.counts.values())
