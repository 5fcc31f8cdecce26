"""Bags laid out as other rosbag2 writers lay them out: every message read, decoded or named.

The files are written here in the formats of the rosbag2 C++ writers (``rosbag2_files``) and
read back; the truth is what was written (payloads serialized by rosbags) and the SQLite
``messages`` table itself.
"""
import os
import sqlite3
from pathlib import Path

import numpy as np
import pytest
import zstandard
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from exo_bag.decoding import store_of
from exo_bag.errors import BagNotFoundError, MissingDefinitionError, UndecodableError
from exo_bag.reader import BagReader
from rosbag2_files import QOS_INT, QOS_NAMES, Topic, snapshot, write_db3, write_metadata

JAZZY = get_typestore(Stores.ROS2_JAZZY)
T = JAZZY.types


def string(i: int) -> bytes:
    return bytes(JAZZY.serialize_cdr(T["std_msgs/msg/String"](data=f"Hello World: {i}"), "std_msgs/msg/String"))


def wrench(i: int) -> bytes:
    V = T["geometry_msgs/msg/Vector3"]
    h = T["std_msgs/msg/Header"](stamp=T["builtin_interfaces/msg/Time"](sec=i, nanosec=5), frame_id="LeftFoot")
    w = T["geometry_msgs/msg/WrenchStamped"](header=h, wrench=T["geometry_msgs/msg/Wrench"](
        force=V(x=1.0 * i, y=2.0, z=-9.81), torque=V(x=0.0, y=0.5, z=float(i))))
    return bytes(JAZZY.serialize_cdr(w, "geometry_msgs/msg/WrenchStamped"))


def stored_count(db3: Path, topic: str) -> int:
    db = sqlite3.connect(f"file:{db3}?mode=ro&immutable=1", uri=True)
    return db.execute("SELECT COUNT(*) FROM messages JOIN topics ON topics.id = messages.topic_id "
                      "WHERE topics.name = ?", (topic,)).fetchone()[0]


def talker_bag(folder: Path, version: int = 4, n: int = 10, **meta) -> Path:
    """A ros2-bag-like SQLite3 bag: /topic String + /chatter WrenchStamped, 2 split files."""
    folder.mkdir(parents=True)
    topics = [Topic("/topic", "std_msgs/msg/String"), Topic("/wrench", "geometry_msgs/msg/WrenchStamped")]
    files = []
    for k in range(2):
        msgs = [(j % 2, 10**9 * (k * n + j), string(k * n + j) if j % 2 == 0 else wrench(k * n + j)) for j in range(n)]
        files.append(write_db3(folder / f"{folder.name}_{k}.db3", topics, msgs).name)
    write_metadata(folder, version, "sqlite3", files, topics, {"/topic": n, "/wrench": n},
                   start_ns=0, duration_ns=10**9 * (2 * n - 1), **meta)
    return folder


def test_metadata_qos_and_type_spelling_differ_from_the_topics_table(tmp_path):
    # what `ros2 bag` bags look like when metadata.yaml and the .db3 disagree: rosbags'
    # DirectoryReader returns no message of them; here every message is read and the difference noted
    bag = talker_bag(tmp_path / "talker", qos_override={"/topic": [dict(QOS_INT, depth=0, history=3)]},
                     type_override={"/wrench": "geometry_msgs/WrenchStamped"})
    r = BagReader(bag)
    assert r.counts == {"/topic": 10, "/wrench": 10}
    assert r.counts["/topic"] == sum(stored_count(f, "/topic") for f in r.files)
    got = [m.decode().data for m in r.messages(["/topic"])]
    assert got == [f"Hello World: {i}" for i in range(0, 20, 2)]
    assert [m.decode().wrench.torque.z for m in r.messages(["/wrench"])] == [float(i) for i in range(1, 20, 2)]
    notes = "\n".join(r.notes)
    assert "/topic: offered QoS in metadata.yaml differs" in notes and "depth: 0 vs 10" in notes
    assert r.qos["/topic"][0]["depth"] == 0 and r.qos["/topic"][0]["history"] == "unknown"  # metadata's, named
    assert r.topics["/wrench"] == "geometry_msgs/msg/WrenchStamped"
    assert not [n for n in r.notes if "/wrench: type" in n]  # pkg/Name and pkg/msg/Name are one spelling


def test_counts_differing_from_metadata_are_noted_not_trusted(tmp_path):
    bag = talker_bag(tmp_path / "b")
    meta = (bag / "metadata.yaml").read_text().replace("message_count: 10", "message_count: 12", 1)
    (bag / "metadata.yaml").write_text(meta)
    r = BagReader(bag)
    assert r.counts["/topic"] == 10 and r.metadata_counts["/topic"] == 12
    assert any("metadata.yaml counts 12 messages, storage has 10" in n for n in r.notes)
    assert sum(1 for _ in r.messages(["/topic"])) == 10


@pytest.mark.parametrize("version", range(1, 10))
def test_every_metadata_version(tmp_path, version):
    bag = talker_bag(tmp_path / f"v{version}", version=version, custom={"subject": "S1"})
    r = BagReader(bag)
    assert r.version == version and r.counts == {"/topic": 10, "/wrench": 10}
    assert [m.timestamp for m in r.messages()] == [10**9 * i for i in range(20)]
    assert not r.notes, r.notes  # storage and metadata agree: nothing to say
    if version >= 4:
        assert r.qos["/topic"] == [QOS_NAMES]
    assert r.custom_data == ({"subject": "S1"} if version >= 6 else {})


def test_relative_file_paths_resolved_as_rosbag2(tmp_path):
    bag = tmp_path / "reindexed"
    bag.mkdir()
    (bag / "sub").mkdir()
    topics = [Topic("/topic", "std_msgs/msg/String")]
    write_db3(bag / "sub" / "x_0.db3", topics, [(0, 5, string(0))])
    write_db3(tmp_path / "elsewhere.db3", topics, [(0, 6, string(1))])
    write_metadata(bag, 5, "sqlite3", ["sub/x_0.db3", str(tmp_path / "elsewhere.db3")], topics, {"/topic": 2})
    r = BagReader(bag)
    assert r.files == [bag / "sub" / "x_0.db3", tmp_path / "elsewhere.db3"] and not r.notes
    assert [m.decode().data for m in r.messages()] == ["Hello World: 0", "Hello World: 1"]


def test_moved_file_found_by_name_and_missing_file_named(tmp_path):
    bag = tmp_path / "moved"
    bag.mkdir()
    topics = [Topic("/topic", "std_msgs/msg/String")]
    write_db3(bag / "x_0.db3", topics, [(0, 5, string(0))])
    write_metadata(bag, 9, "sqlite3", ["old_folder/x_0.db3"], topics, {"/topic": 1})
    r = BagReader(bag)
    assert r.files == [bag / "x_0.db3"]
    assert any("'old_folder/x_0.db3' resolved as" in n for n in r.notes)
    write_metadata(bag, 9, "sqlite3", ["x_0.db3", "x_1.db3"], topics, {"/topic": 1})
    with pytest.raises(BagNotFoundError, match=r"'x_1.db3' \(looked at .*moved/x_1.db3"):
        BagReader(bag)


def test_folder_of_split_files_without_metadata_and_lone_db3(tmp_path):
    bag = talker_bag(tmp_path / "split")
    (bag / "metadata.yaml").unlink()
    os.rename(bag / "split_1.db3", bag / "split_10.db3")  # split order by index, not by name
    write_db3(bag / "split_2.db3", [Topic("/topic", "std_msgs/msg/String")], [(0, 10**12, string(99))])
    r = BagReader(bag)
    assert [f.name for f in r.files] == ["split_0.db3", "split_2.db3", "split_10.db3"]
    assert r.version is None and any("no metadata.yaml" in n for n in r.notes)
    assert r.counts == {"/topic": 11, "/wrench": 10}
    lone = BagReader(bag / "split_0.db3")
    assert lone.counts == {"/topic": 5, "/wrench": 5}
    assert [m.decode().data for m in lone.messages(["/topic"])] == [f"Hello World: {i}" for i in range(0, 10, 2)]


def test_zstd_file_and_message_compression(tmp_path):
    plain = talker_bag(tmp_path / "plain")
    expected = [(m.topic, m.timestamp, m.data) for m in BagReader(plain).messages()]
    # FILE: each storage file zstd-compressed whole, in a subfolder (ros2 bag reindex's paths)
    fc = tmp_path / "file_compression"
    (fc / "data").mkdir(parents=True)
    names = []
    for f in sorted(plain.glob("*.db3")):
        out = fc / "data" / (f.name + ".zstd")
        out.write_bytes(zstandard.ZstdCompressor().compress(f.read_bytes()))
        names.append(f"data/{out.name}")
    topics = [Topic("/topic", "std_msgs/msg/String"), Topic("/wrench", "geometry_msgs/msg/WrenchStamped")]
    write_metadata(fc, 4, "sqlite3", names, topics, {"/topic": 10, "/wrench": 10}, compression=("zstd", "FILE"))
    before = snapshot(fc)
    r = BagReader(fc)
    tmp_copies = {Path(st.path).parent for st in r._storages}
    assert [(m.topic, m.timestamp, m.data) for m in r.messages()] == expected
    assert r.compression == ("zstd", "file")
    r.close()
    assert snapshot(fc) == before and not any(p.exists() for p in tmp_copies)  # nothing in the bag, temp removed
    # MESSAGE: every payload zstd-compressed
    mc = tmp_path / "message_compression"
    mc.mkdir()
    msgs = [(0 if t == "/topic" else 1, ts, zstandard.ZstdCompressor().compress(d)) for t, ts, d in expected]
    write_db3(mc / "mc_0.db3", topics, msgs)
    write_metadata(mc, 4, "sqlite3", ["mc_0.db3"], topics, {"/topic": 10, "/wrench": 10},
                   compression=("zstd", "MESSAGE"))
    assert [(m.topic, m.timestamp, m.data) for m in BagReader(mc).messages()] == expected


def test_read_only_open_writes_nothing(tmp_path):
    bag = talker_bag(tmp_path / "ro")
    for p in bag.iterdir():
        p.chmod(0o444)
    bag.chmod(0o555)
    try:
        before = snapshot(bag)
        r = BagReader(bag)
        assert sum(1 for m in r.messages() if m.decode() is not None) == 20
        r.close()
        assert snapshot(bag) == before
        assert not [p for p in bag.iterdir() if p.name.endswith(("-shm", "-wal", "-journal"))]
    finally:
        bag.chmod(0o755)


def test_wal_file_is_noted(tmp_path):
    bag = talker_bag(tmp_path / "wal")
    (bag / "wal_0.db3-wal").write_bytes(b"")
    assert any("wal_0.db3-wal exists" in n for n in BagReader(bag).notes)


def test_empty_definition_encoding_rosbag2_writes_for_unknown_types(tmp_path):
    # rosbag2 stores encoding '' and no text for a type it had no definition of; rosbags'
    # Sqlite3Reader refuses such a file (KeyError ''), here it reads and the typestore decodes
    bag = tmp_path / "nodef"
    bag.mkdir()
    topics = [Topic("/topic", "std_msgs/msg/String"), Topic("/mystery", "lab_msgs/msg/Thing")]
    write_db3(bag / "nodef_0.db3", topics, [(0, 1, string(3)), (1, 2, b"\x00\x01\x00\x00\x07\x00\x00\x00")],
              definitions=[("std_msgs/msg/String", "", ""), ("lab_msgs/msg/Thing", "", "")])
    write_metadata(bag, 8, "sqlite3", ["nodef_0.db3"], topics, {"/topic": 1, "/mystery": 1})
    r = BagReader(bag)
    s = r.statuses()
    assert s["/topic"].decodable and s["/topic"].definition == "typestore" and s["/topic"].replayable
    assert not s["/mystery"].decodable and "no definition of lab_msgs/msg/Thing" in s["/mystery"].reason
    msgs = {m.topic: m for m in r.messages()}
    assert msgs["/topic"].decode().data == "Hello World: 3"
    with pytest.raises(MissingDefinitionError, match=r"lab_msgs/msg/Thing.*/mystery") as exc:
        msgs["/mystery"].decode()
    assert exc.value.topic == "/mystery" and exc.value.msgtype == "lab_msgs/msg/Thing"


OLD_RANGE = """uint8 ULTRASOUND=0
uint8 INFRARED=1
std_msgs/Header header
uint8 radiation_type
float32 field_of_view
float32 min_range
float32 max_range
float32 range
================================================================================
MSG: std_msgs/Header
builtin_interfaces/Time stamp
string frame_id
================================================================================
MSG: builtin_interfaces/Time
int32 sec
uint32 nanosec
"""


def _old_range(i: int) -> tuple[bytes, object]:
    store = store_of(get_types_from_msg(OLD_RANGE, "sensor_msgs/msg/Range"), JAZZY)
    R = store.types["sensor_msgs/msg/Range"]
    h = store.types["std_msgs/msg/Header"](stamp=store.types["builtin_interfaces/msg/Time"](sec=i, nanosec=0),
                                            frame_id="sonar")
    msg = R(header=h, radiation_type=0, field_of_view=0.5, min_range=0.1, max_range=4.0, range=1.25 + i)
    return bytes(store.serialize_cdr(msg, "sensor_msgs/msg/Range")), msg


def test_bag_definition_older_than_jazzy_decodes_and_is_not_replayable(tmp_path):
    bag = tmp_path / "range"
    bag.mkdir()
    topics = [Topic("/range", "sensor_msgs/msg/Range")]
    write_db3(bag / "range_0.db3", topics, [(0, i, _old_range(i)[0]) for i in range(3)],
              definitions=[("sensor_msgs/msg/Range", "ros2msg", OLD_RANGE)])
    write_metadata(bag, 8, "sqlite3", ["range_0.db3"], topics, {"/range": 3})
    r = BagReader(bag)
    assert [m.decode().range for m in r.messages()] == [1.25, 2.25, 3.25]
    s = r.statuses()["/range"]
    assert s.decodable and s.definition == "bag" and not s.same_as_environment and not s.replayable
    assert "differs from this environment's sensor_msgs/msg/Range" in s.why_not_replayable
    assert not hasattr(next(r.messages()).decode(), "variance")


def test_older_distro_without_definitions_needs_typestore(tmp_path):
    # a humble-era bag (schema 2, no definitions) of the old Range: Jazzy's Range does not decode it,
    # the message is named; --typestore humble decodes it
    bag = tmp_path / "humble"
    bag.mkdir()
    topics = [Topic("/range", "sensor_msgs/msg/Range")]
    write_db3(bag / "humble_0.db3", topics, [(0, 1, _old_range(0)[0])], schema=2)
    write_metadata(bag, 4, "sqlite3", ["humble_0.db3"], topics, {"/range": 1})
    r = BagReader(bag)
    s = r.statuses()["/range"]
    assert not s.decodable and "does not decode" in s.reason and "typestore definition" in s.reason
    with pytest.raises(UndecodableError, match=r"/range \(sensor_msgs/msg/Range\) does not decode"):
        next(r.messages()).decode()
    r2 = BagReader(bag, typestore="humble")
    assert next(r2.messages()).decode().range == 1.25
    assert r2.statuses()["/range"].decodable and not r2.statuses()["/range"].replayable


def test_wrong_stored_definition_falls_back_to_the_typestore(tmp_path):
    # ros2 bag's own test bags store 'uint8 level' as the definition of rcl_interfaces/msg/Log
    Log = T["rcl_interfaces/msg/Log"]
    log = Log(stamp=T["builtin_interfaces/msg/Time"](sec=1, nanosec=2), level=20, name="talker",
              msg="Publishing: 'Hello World: 1'", file="talker.cpp", function="on_timer", line=42)
    bag = tmp_path / "log"
    bag.mkdir()
    topics = [Topic("/rosout", "rcl_interfaces/msg/Log")]
    write_db3(bag / "log_0.db3", topics, [(0, 1, bytes(JAZZY.serialize_cdr(log, "rcl_interfaces/msg/Log")))],
              definitions=[("rcl_interfaces/msg/Log", "ros2msg", "uint8 level")])
    write_metadata(bag, 8, "sqlite3", ["log_0.db3"], topics, {"/rosout": 1})
    r = BagReader(bag)
    m = next(r.messages())
    assert m.decode().msg == "Publishing: 'Hello World: 1'" and m.decode().line == 42
    s = r.statuses()["/rosout"]
    assert s.decodable and s.definition == "typestore" and s.replayable


def test_user_msg_folder(tmp_path):
    (tmp_path / "msgs" / "lab_msgs" / "msg").mkdir(parents=True)
    text = "float64 x\nstring name\n"
    (tmp_path / "msgs" / "lab_msgs" / "msg" / "Thing.msg").write_text(text)
    store = store_of(get_types_from_msg(text, "lab_msgs/msg/Thing"), JAZZY)
    data = bytes(store.serialize_cdr(store.types["lab_msgs/msg/Thing"](x=2.5, name="ok"), "lab_msgs/msg/Thing"))
    bag = tmp_path / "lab"
    bag.mkdir()
    topics = [Topic("/thing", "lab_msgs/msg/Thing")]
    write_db3(bag / "lab_0.db3", topics, [(0, 1, data)], schema=2)
    write_metadata(bag, 4, "sqlite3", ["lab_0.db3"], topics, {"/thing": 1})
    assert not BagReader(bag).statuses()["/thing"].decodable
    r = BagReader(bag, msg_dirs=[tmp_path / "msgs"])
    assert next(r.messages()).decode().name == "ok"
    assert r.statuses()["/thing"].definition == "msg-dir"


def test_service_event_from_the_stored_srv_definition(tmp_path):
    # Jazzy records service events as pkg/srv/X_Event and stores the .srv text under pkg/srv/X
    srv = "int64 a\nint64 b\n---\nint64 sum\n"
    from exo_bag.decoding import service_event_types
    store = store_of(service_event_types("lab_srvs/srv/AddTwo_Event", srv), JAZZY)
    E = store.types["lab_srvs/srv/AddTwo_Event"]
    info = store.types["service_msgs/msg/ServiceEventInfo"](
        event_type=0, stamp=T["builtin_interfaces/msg/Time"](sec=1, nanosec=0), client_gid=np.ones(16, np.uint8),
        sequence_number=7)
    ev = E(info=info, request=[store.types["lab_srvs/srv/AddTwo_Request"](a=2, b=3)], response=[])
    bag = tmp_path / "srv"
    bag.mkdir()
    topics = [Topic("/add/_service_event", "lab_srvs/srv/AddTwo_Event")]
    write_db3(bag / "srv_0.db3", topics, [(0, 1, bytes(store.serialize_cdr(ev, "lab_srvs/srv/AddTwo_Event")))],
              definitions=[("lab_srvs/srv/AddTwo", "ros2msg", srv)])
    write_metadata(bag, 8, "sqlite3", ["srv_0.db3"], topics, {"/add/_service_event": 1})
    got = next(BagReader(bag).messages()).decode()
    assert got.info.sequence_number == 7 and got.request[0].a == 2 and got.request[0].b == 3 and not got.response


def test_service_event_types_hash_as_rosidl_generates_them():
    # rosidl's generated hashes of the installed lifecycle_msgs/srv/GetState (*.json of the package);
    # rosbags' hash_rihs01 hashes `char` as char where rosidl hashes it as uint8 (ServiceEventInfo's
    # client_gid), so that one field type is mapped as rosidl does before hashing
    import json
    from exo_bag.decoding import service_event_types
    from exo_bag.typestore import exo_msg_dir
    share = None
    for prefix in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep):
        if prefix and (Path(prefix) / "share" / "lifecycle_msgs" / "srv" / "GetState.srv").is_file():
            share = Path(prefix) / "share"
            break
    if share is None:
        pytest.skip("lifecycle_msgs .srv/.json not installed (ROS 2 Jazzy wheels)")
    assert exo_msg_dir()  # the environment is set up
    text = ((share / "lifecycle_msgs/srv/GetState.srv").read_text() + "\n" + "=" * 80 + "\nMSG: lifecycle_msgs/State\n"
            + (share / "lifecycle_msgs/msg/State.msg").read_text())
    types = service_event_types("lifecycle_msgs/srv/GetState_Event", text)
    sei = JAZZY.fielddefs["service_msgs/msg/ServiceEventInfo"]
    types["service_msgs/msg/ServiceEventInfo"] = (sei[0], [
        (n, (d[0], ((d[1][0][0], ("uint8", 0)), d[1][1])) if n == "client_gid" else d) for n, d in sei[1]])
    store = store_of(types, JAZZY)
    want = {h["type_name"]: h["hash_string"] for h in
            json.loads((share / "lifecycle_msgs/srv/GetState.json").read_text())["type_hashes"]}
    for name in ("GetState_Request", "GetState_Response", "GetState_Event"):
        assert store.hash_rihs01(f"lifecycle_msgs/srv/{name}") == want[f"lifecycle_msgs/srv/{name}"], name


def test_service_event_stored_as_its_message_text():
    # a writer may store the X_Event message itself (fields, then the used types) instead of the .srv
    from exo_bag.decoding import parse_definition, service_event_types
    srv = "int64 a\nint64 b\n---\nint64 sum\n"
    want = service_event_types("lab_srvs/srv/AddTwo_Event", srv)
    text = ("service_msgs/ServiceEventInfo info\nAddTwo_Request[<=1] request\nAddTwo_Response[<=1] response\n"
            + "=" * 80 + "\nMSG: lab_srvs/AddTwo_Request\nint64 a\nint64 b\n"
            + "=" * 80 + "\nMSG: lab_srvs/AddTwo_Response\nint64 sum\n")
    got = parse_definition("lab_srvs/srv/AddTwo_Event", text, "ros2msg")
    for name in ("lab_srvs/srv/AddTwo_Event", "lab_srvs/srv/AddTwo_Request", "lab_srvs/srv/AddTwo_Response"):
        assert got[name][1] == want[name][1], name
