"""`exo bag info`: the documented JSON, the text form, MCAP files of other profiles, the command."""
import json
import struct
from pathlib import Path

import pytest
from mcap.writer import Writer as McapWriter
from rosbags.typesys import Stores, get_typestore

from exo_bag import bag_cli
from exo_bag.errors import UndecodableError
from exo_bag.info import INFO_SCHEMA, bag_info, format_info
from exo_bag.reader import BagReader
from exo_bag.writer import BagWriter
from rosbag2_files import Topic, write_db3, write_metadata

JAZZY = get_typestore(Stores.ROS2_JAZZY)
TOP_KEYS = {"schema", "path", "storage", "metadata", "version", "ros_distro", "compression", "files", "messages",
            "metadata_messages", "start_ns", "end_ns", "duration_ns", "start", "end", "custom_data", "topics",
            "decodable_topics", "notes", "problems"}
TOPIC_KEYS = {"name", "type", "messages", "metadata_messages", "serialization_format", "qos", "type_hash",
              "decodable", "reason", "definition", "same_as_environment", "checked"}


def string_cdr(text: str) -> bytes:
    return bytes(JAZZY.serialize_cdr(JAZZY.types["std_msgs/msg/String"](data=text), "std_msgs/msg/String"))


def mixed_mcap(path: Path) -> Path:
    """An MCAP file of no profile: a JSON channel, a schemaless channel, and CDR channels whose
    schemas are named without ``/msg/`` (``std_msgs/String``; ``lab_msgs/Thing``, not a Jazzy type)."""
    with open(path, "wb") as fh:
        w = McapWriter(fh)
        w.start(profile="", library="a test writer")
        js = w.register_schema("Point", "jsonschema", b'{"type": "object"}')
        cj = w.register_channel("/points", "json", js, {"k": "v"})
        cn = w.register_channel("/blobs", "raw", 0)
        ss = w.register_schema("std_msgs/String", "ros2msg", b"string data\n")
        cs = w.register_channel("/chatter", "cdr", ss)
        ls = w.register_schema("lab_msgs/Thing", "ros2msg", b"float64 x\n")  # not a Jazzy type
        cl = w.register_channel("/thing", "cdr", ls)
        for i in range(3):
            w.add_message(cl, log_time=40 + i, publish_time=40 + i, sequence=i,
                          data=b"\x00\x01\x00\x00" + struct.pack("<d", 0.5 * i))
            w.add_message(cj, log_time=10 + i, publish_time=9 + i, sequence=i, data=b'{"x": %d}' % i)
            w.add_message(cn, log_time=20 + i, publish_time=20 + i, sequence=i, data=bytes([i]))
            w.add_message(cs, log_time=30 + i, publish_time=30 + i, sequence=i, data=string_cdr(f"hi {i}"))
        w.finish()
    return path


def test_non_ros_mcap_listed_with_reasons(tmp_path):
    f = mixed_mcap(tmp_path / "mixed.mcap")
    info = bag_info(f)
    assert set(info) == TOP_KEYS and info["schema"] == INFO_SCHEMA
    assert info["storage"] == "mcap" and not info["metadata"] and info["version"] is None
    assert info["files"][0]["profile"] == "" and info["files"][0]["library"] == "a test writer"
    assert any("not a ROS 2 bag file" in n for n in info["notes"])
    t = {x["name"]: x for x in info["topics"]}
    assert {k: t[k]["messages"] for k in t} == {"/points": 3, "/blobs": 3, "/chatter": 3, "/thing": 3}
    assert not t["/points"]["decodable"] and "message encoding 'json'" in t["/points"]["reason"]
    assert t["/points"]["mcap"]["schema_encoding"] == "jsonschema" and t["/points"]["mcap"]["metadata"] == {"k": "v"}
    assert not t["/blobs"]["decodable"] and "schemaless channel" in t["/blobs"]["reason"]
    assert t["/chatter"]["decodable"] and t["/chatter"]["type"] == "std_msgs/msg/String"
    assert t["/thing"]["type"] == "lab_msgs/msg/Thing" and t["/thing"]["definition"] == "bag"
    assert info["decodable_topics"] == ["/chatter", "/thing"] and (info["start_ns"], info["end_ns"]) == (10, 42)
    r = BagReader(f)
    msgs = list(r.messages())
    assert [m.data for m in msgs if m.topic == "/points"] == [b'{"x": 0}', b'{"x": 1}', b'{"x": 2}']
    assert [(m.publish_time, m.sequence) for m in msgs if m.topic == "/points"] == [(9, 0), (10, 1), (11, 2)]
    assert [m.decode().data for m in msgs if m.topic == "/chatter"] == ["hi 0", "hi 1", "hi 2"]
    assert [m.decode().x for m in msgs if m.topic == "/thing"] == [0.0, 0.5, 1.0]
    with pytest.raises(UndecodableError, match="schemaless"):
        next(m for m in msgs if m.topic == "/blobs").decode()


def test_info_of_a_project_bag_and_decode_all(tmp_path):
    TS = JAZZY.types
    with BagWriter(tmp_path / "b", custom_data={"subject": "S3"}) as w:
        for i in range(5):
            w.write_message("chatter", 100 + i, TS["std_msgs/msg/String"](data=str(i)))
    info = bag_info(tmp_path / "b", decode_all=True)
    (t,) = info["topics"]
    assert set(t) >= TOPIC_KEYS | {"decoded", "undecodable", "undecodable_reasons", "mcap"}
    assert (t["name"], t["messages"], t["metadata_messages"], t["decoded"], t["undecodable"]) == ("/chatter", 5, 5, 5, 0)
    assert t["decodable"] and t["definition"] == "bag" and t["same_as_environment"] and t["checked"] == "all messages"
    assert t["qos"][0]["reliability"] == "reliable" and t["type_hash"].startswith("RIHS01_")
    assert info["version"] == 9 and info["custom_data"] == {"subject": "S3"} and info["duration_ns"] == 4
    assert info["notes"] == [] and info["problems"] == []
    text = format_info(info)
    assert "/chatter" in text and "decodable (bag definition, as here)" in text and "mcap (metadata.yaml version 9)" in text


def test_decode_all_counts_undecodable_messages(tmp_path):
    bag = tmp_path / "bad"
    bag.mkdir()
    topics = [Topic("/topic", "std_msgs/msg/String")]
    good = string_cdr("fine")
    write_db3(bag / "bad_0.db3", topics, [(0, 1, good), (0, 2, good[:-3] + b"\xff\xff\xff\xff\xff\xff"), (0, 3, good)])
    write_metadata(bag, 8, "sqlite3", ["bad_0.db3"], topics, {"/topic": 3})
    (t,) = bag_info(bag)["topics"]
    assert t["decodable"] and t["checked"] == "first message"  # the first message decodes
    (t,) = bag_info(bag, decode_all=True)["topics"]
    assert (t["decoded"], t["undecodable"]) == (2, 1) and not t["decodable"]
    assert "does not decode" in t["reason"] and sum(t["undecodable_reasons"].values()) == 1


def test_exo_bag_command(tmp_path, capsys):
    f = mixed_mcap(tmp_path / "m.mcap")
    assert bag_cli.main(["info", str(f), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["schema"] == INFO_SCHEMA and len(doc["topics"]) == 4
    assert bag_cli.main(["info", str(f)]) == 0
    out = capsys.readouterr().out
    assert "NOT decodable: schemaless channel" in out and "Topics (4, 2 decodable)" in out
    assert bag_cli.main(["info", str(tmp_path / "nope")]) == 1
    assert "no bag at" in capsys.readouterr().err
    assert bag_cli.main(["info", str(f), "--typestore", "kinetic"]) == 1
    assert "unknown typestore 'kinetic'" in capsys.readouterr().err
    assert bag_cli.main(["frobnicate"]) == 2
    from exo_bringup.cli import main as exo_main
    assert exo_main(["bag", "info", str(f), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["messages"] == 12
