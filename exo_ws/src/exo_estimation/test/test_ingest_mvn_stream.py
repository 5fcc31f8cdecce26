"""MXTP parser/encoder, reassembly, frame assembly (docs/formats/mvn-stream.md)."""
import struct
import warnings

import numpy as np
import pytest

from exo_estimation.errors import ParseError
from exo_estimation.ingest import mvn_stream as mx
from exo_estimation.ingest.mvn_assembler import FrameAssembler, counter_delta
from exo_estimation.model.resolve import project_urdf

IDS = np.arange(1, 24)


def _pose(seed=0):
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(23, 4))
    q /= np.linalg.norm(q, axis=1)[:, None]
    return rng.normal(size=(23, 3)), q


def test_header_layout_and_sizes_match_the_note_checklist():
    p, q = _pose()
    (dg,) = mx.encode_pose_quaternion(7, 1234, IDS, p, q)
    assert len(dg) == 760
    # byte layout by hand (note §1.2): ASCII "MXTP02", counter, 0x80, 23 items, tc, char, 23, 0, 0, 0, payload
    assert dg[:6] == b"MXTP02" and struct.unpack(">I", dg[6:10])[0] == 7 and dg[10] == 0x80 and dg[11] == 23
    assert struct.unpack(">I", dg[12:16])[0] == 1234 and dg[17] == 23 and struct.unpack(">H", dg[22:24])[0] == 736
    # first item: id 1, position, then w first on the wire
    sid, x, y, z, w, qx, qy, qz = struct.unpack(">i7f", dg[24:56])
    assert sid == 1 and np.allclose([x, y, z], p[0], atol=1e-6) and np.allclose([qx, qy, qz, w], q[0], atol=1e-6)
    z3 = np.zeros((23, 3))
    assert len(mx.encode_linear_kinematics(0, 0, IDS, p, z3, z3)[0]) == 944
    assert len(mx.encode_angular_kinematics(0, 0, IDS, q, z3, z3)[0]) == 1036
    t = np.zeros((17, 3))
    assert len(mx.encode_tracker_kinematics(0, 0, IDS[:17], q[:17], t, t, t, t)[0]) == 1180
    assert len(mx.encode_tracker_kinematics(0, 0, IDS[:17], q[:17], t, t)[0]) == 772
    assert len(mx.encode_center_of_mass(0, 0, [1, 2, 3], [0, 0, 0], [0, 0, 0])[0]) == 60
    assert len(mx.encode_center_of_mass(0, 0, [1, 2, 3])[0]) == 36
    assert len(mx.encode_time_code(0, 0, "01:02:03.456")[0]) == 40


def test_pose_round_trip_float32():
    p, q = _pose(1)
    msg = mx.decode_message(mx.parse_datagram(mx.encode_pose_quaternion(1, 2, IDS, p, q)[0]))
    assert np.array_equal(msg.segment_ids, IDS)
    assert np.allclose(msg.position, p, atol=1e-6) and np.allclose(msg.orientation_xyzw, q, atol=1e-6)


def test_type01_is_converted_from_yup_cm():
    (dg,) = mx.encode_pose_euler(0, 0, [1], [[1.0, 2.0, 3.0]], [[10.0, 20.0, 30.0]])
    # Y-up cm on the wire: (y, z, x) * 100
    assert np.allclose(struct.unpack(">3f", dg[28:40]), [200.0, 300.0, 100.0])
    msg = mx.decode_message(mx.parse_datagram(dg))
    assert np.allclose(msg.position, [[1, 2, 3]], atol=1e-6) and np.allclose(msg.euler_deg, [[10, 20, 30]])


def test_time_code_and_tracker_44_byte_form():
    msg = mx.decode_message(mx.parse_datagram(mx.encode_time_code(0, 0, "12:34:56.789")[0]))
    assert msg.text == "12:34:56.789" and mx.parse_time_code(msg.text) == pytest.approx(45296.789)
    with pytest.raises(ParseError, match="time code"):
        mx.parse_time_code("12:34:56,789")
    _, q = _pose()
    t = np.ones((17, 3))
    m = mx.decode_message(mx.parse_datagram(mx.encode_tracker_kinematics(0, 0, IDS[:17], q[:17], 2 * t, 3 * t)[0]))
    assert m.acceleration is None and np.allclose(m.free_acceleration, 2) and np.allclose(m.magnetic_field, 3)


def test_legacy_header_without_payload_size():
    p, q = _pose()
    dg = bytearray(mx.encode_pose_quaternion(3, 0, IDS, p, q)[0])
    dg[17:24] = bytes(7)  # MVN <= 2018: bytes 17-23 reserved
    msg = mx.decode_message(mx.parse_datagram(bytes(dg)))
    assert np.allclose(msg.position, p, atol=1e-6)


def test_bad_inputs_raise_named_parse_errors():
    p, q = _pose()
    dg = mx.encode_pose_quaternion(3, 0, IDS, p, q)[0]
    with pytest.raises(mx.TruncatedDatagram):
        mx.parse_datagram(dg[:20])
    with pytest.raises(mx.TruncatedDatagram, match="payload_size 736"):
        mx.parse_datagram(dg[:-1])
    with pytest.raises(mx.BadHeader):
        mx.parse_datagram(b"MXTQ02" + dg[6:])
    bad = bytearray(dg)
    bad[11] = 22  # item count inconsistent with payload size
    with pytest.raises(mx.BadItems, match="item_count 22"):
        mx.decode_message(mx.parse_datagram(bytes(bad)))
    nan = bytearray(dg)
    nan[28:32] = struct.pack(">f", float("nan"))
    with pytest.raises(mx.BadValue):
        mx.decode_message(mx.parse_datagram(bytes(nan)))


@pytest.mark.parametrize("bits", [0x7FC00000, 0x7F800001, 0xFFA00000, 0x7F800000, 0xFF800000])
def test_every_nan_and_inf_is_rejected_by_name_without_a_numpy_warning(bits):
    # quiet NaN, signalling NaNs (a cast would raise numpy's "invalid value" warning), +-Inf: in the
    # 3rd float of item 5 of a type 02 (and in the centre of mass, type 24); the values are checked
    # on their bits before any cast, and the error names the item
    p, q = _pose()
    dg = bytearray(mx.encode_pose_quaternion(3, 0, IDS, p, q)[0])
    off = 24 + 5 * 32 + 4 + 2 * 4
    dg[off:off + 4] = struct.pack(">I", bits)
    com = bytearray(mx.encode_center_of_mass(3, 0, np.zeros(3), np.zeros(3), np.zeros(3))[0])
    com[24 + 4:24 + 8] = struct.pack(">I", bits)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(mx.BadValue, match=r"item 5 \(segment id 6\)"):
            mx.decode_message(mx.parse_datagram(bytes(dg)))
        with pytest.raises(mx.BadValue, match="type 24"):
            mx.decode_message(mx.parse_datagram(bytes(com)))


def test_non_unit_quaternions_normalized_within_tolerance_else_rejected():
    p, q = _pose()
    slightly = q.copy()
    slightly[4] *= 1.0005
    m = mx.decode_message(mx.parse_datagram(mx.encode_pose_quaternion(0, 0, IDS, p, slightly)[0]))
    assert np.allclose(np.linalg.norm(m.orientation_xyzw, axis=1), 1.0, atol=1e-12)
    assert np.allclose(m.orientation_xyzw[4], q[4], atol=1e-6)
    far = q.copy()
    far[4] *= 1.1
    with pytest.raises(mx.BadQuaternion, match="item 4"):
        mx.decode_message(mx.parse_datagram(mx.encode_pose_quaternion(0, 0, IDS, p, far)[0]))


def _datagrams(sample, types=("02", "21"), max_items=None, seed=0):
    p, q = _pose(seed)
    z = np.full((23, 3), float(sample % 1000))
    out = []
    if "02" in types:
        out += mx.encode_pose_quaternion(sample, sample, IDS, p, q, max_items=max_items)
    if "21" in types:
        out += mx.encode_linear_kinematics(sample, sample, IDS, p, z, z, max_items=max_items)
    return out


def test_split_datagrams_reassemble_in_any_order():
    parts = _datagrams(5, ("02",), max_items=10)
    assert [d[10] for d in parts] == [0x00, 0x01, 0x82]
    assert sum(d[11] for d in parts) == 23
    fa = FrameAssembler(expected_types=("02",))
    frames = []
    for d in (parts[2], parts[0], parts[1]):
        frames += fa.push(d)
    assert len(frames) == 1
    p, q = _pose(0)
    assert np.allclose(frames[0].position, p, atol=1e-6) and np.allclose(frames[0].orientation_xyzw, q, atol=1e-6)


def test_a_lost_part_drops_the_frame_and_is_counted():
    fa = FrameAssembler(expected_types=("02",))
    parts = _datagrams(1, ("02",), max_items=10)
    out = fa.push(parts[0]) + fa.push(parts[2])  # part 1 lost
    out += sum((fa.push(d) for d in _datagrams(2, ("02",), max_items=10)), [])
    assert [f.sample_counter for f in out] == [2]
    assert fa.stats.incomplete == 1 and fa.stats.gaps == 0


def test_counters_wrap_and_gaps_are_reported_not_interpolated():
    assert counter_delta(1, 0xFFFFFFFF) == 2 and counter_delta(0xFFFFFFFE, 3) == -5
    fa = FrameAssembler()  # expected types learned from the stream
    samples = [0xFFFFFFFD, 0xFFFFFFFE, 0xFFFFFFFF, 0, 1, 4, 5]
    frames = []
    for s in samples:
        for d in _datagrams(s):
            frames += fa.push(d)
    frames += fa.flush()
    assert [f.sample_counter for f in frames] == samples
    assert fa.stats.gaps == 1 and fa.stats.gap_samples == 2 and fa.stats.incomplete == 0
    # a late (out-of-order) sample after the wrap is dropped and counted
    for d in _datagrams(0xFFFFFFFF):
        assert fa.push(d) == []
    assert fa.stats.out_of_order >= 1


def test_unknown_types_other_characters_and_wrong_segment_counts_are_counted():
    fa = FrameAssembler(expected_types=("02",))
    unknown = mx.encode_datagrams("20", 0, 0, [bytes(20)] * 22)[0]
    assert fa.push(unknown) == [] and fa.stats.unknown_types == 1 and fa.stats.unknown_type_ids == {"20": 1}
    p, q = _pose()
    other = mx.encode_pose_quaternion(0, 0, IDS, p, q, character_id=1)[0]
    assert fa.push(other) == [] and fa.stats.other_character == 1
    short = mx.encode_pose_quaternion(1, 0, IDS[:22], p[:22], q[:22])[0]
    assert fa.push(short) == [] and fa.stats.wrong_segment_count == 1
    good = mx.encode_pose_quaternion(2, 0, IDS, p, q)[0]
    assert [f.sample_counter for f in fa.push(good)] == [2]
    assert fa.stats.frames == 1


def test_frame_holds_all_types_of_one_sample():
    from exo_estimation.ingest import fake_mvn
    from exo_estimation.ingest.mvn_frame import MvnFrame
    p, q = _pose(3)
    rng = np.random.default_rng(3)
    qt = q[[0, 4, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 19, 20, 21]]
    f = MvnFrame(9, 9000, IDS, p, q, *(rng.normal(size=(23, 3)) for _ in range(4)),
                 tracker_segment_ids=np.array([1, 5, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 20, 21, 22]),
                 tracker_orientation_xyzw=qt, tracker_free_acceleration=rng.normal(size=(17, 3)),
                 tracker_acceleration=rng.normal(size=(17, 3)), tracker_angular_velocity=rng.normal(size=(17, 3)),
                 tracker_magnetic_field=rng.normal(size=(17, 3)), com_position=np.array([0.1, 0.2, 0.9]),
                 com_velocity=np.zeros(3), com_acceleration=np.ones(3), time_code="00:00:09.000")
    fa = FrameAssembler(expected_types=fake_mvn.ALL_TYPES)
    (g,) = sum((fa.push(d) for d in fake_mvn.encode_frame(f)), [])
    for name in ("position", "orientation_xyzw", "velocity", "acceleration", "angular_velocity",
                 "angular_acceleration", "tracker_orientation_xyzw", "tracker_free_acceleration",
                 "tracker_acceleration", "tracker_angular_velocity", "tracker_magnetic_field",
                 "com_position", "com_acceleration"):
        assert np.allclose(getattr(g, name), getattr(f, name), atol=1e-6), name
    assert g.time_code == "00:00:09.000" and g.sample_counter == 9 and g.time_code_ms == 9000


def test_periodic_stream_equals_the_model_frames_with_running_counters():
    from exo_estimation.ingest import fake_mvn
    from exo_estimation.model.human_model import HumanModel
    model = HumanModel.from_urdf(str(project_urdf("exoSubject02")))
    rate, period = 20.0, 4.0
    stream = list(fake_mvn.periodic_stream(model, rate, 2 * period, period, first_sample=2**32 - 10))
    direct = list(fake_mvn.model_frames(model, fake_mvn.builtin_motion(model, rate, 2 * period, period), 2**32 - 10))
    fa = FrameAssembler(expected_types=fake_mvn.ALL_TYPES)
    got = [f for dgs in stream for d in dgs for f in fa.push(d)]
    assert [f.sample_counter for f in got] == [f.sample_counter for f in direct]
    assert [f.time_code_ms for f in got] == [f.time_code_ms for f in direct]
    for g, d in zip(got, direct):  # the second period repeats the first (the motion is periodic)
        assert np.allclose(g.orientation_xyzw, d.orientation_xyzw, atol=1e-6)
        assert np.allclose(g.tracker_acceleration, d.tracker_acceleration, atol=1e-5)
        assert g.time_code == mx.format_time_code(d.time_code_ms / 1000.0)


def test_props_and_fingers_are_left_out_of_the_body_segments():
    p, q = _pose(4)
    ids = np.r_[IDS, 24, 25, np.arange(26, 66)]  # 23 body + 2 props + 40 finger segments
    pp = np.vstack([p, np.ones((42, 3))])
    qq = np.vstack([q, np.tile([0, 0, 0, 1.0], (42, 1))])
    fa = FrameAssembler(expected_types=("02",))
    (f,) = sum((fa.push(d) for d in mx.encode_pose_quaternion(0, 0, ids, pp, qq, prop_count=2,
                                                                finger_segment_count=40, max_items=32)), [])
    assert np.array_equal(f.segment_ids, IDS) and np.allclose(f.position, p, atol=1e-6)


# ------------------------------------------------------------------ streams that restart or lie
def _stream(counters, rate=240.0, forged=None, t0=0.0):
    """Push one type-02 datagram per counter at `rate` receive times; `forged` {index: counter}
    datagrams are pushed before the real one at that index, at the same receive time."""
    p, q = _pose(5)
    fa = FrameAssembler(expected_types=("02",), rate_hz=rate)
    out = []
    for i, n in enumerate(counters):
        t = t0 + i / rate
        for fake in (forged or {}).get(i, ()):
            out += fa.push(mx.encode_pose_quaternion(fake, 0, IDS, p, q)[0], now=t)
        out += fa.push(mx.encode_pose_quaternion(n, n, IDS, p, q)[0], now=t)
    return fa, out + fa.flush()


def test_a_forged_counter_far_ahead_does_not_block_the_real_frames():
    """A datagram 2000 samples (8 s at 240 Hz) ahead of the stream: before, every real frame was
    out_of_order until the real counter caught up; now none is lost and it is reported."""
    real = list(range(1000, 1400))
    fa, out = _stream(real, forged={100: (1100 + 2000,)})
    assert [f.sample_counter for f in out] == real
    s = fa.stats
    assert s.out_of_order == 0 and s.rejected_counters == 1 and s.rejected_frames == 1 and s.stream_restarts == 0
    assert "3100" in s.last_stream_event and s.gaps == 0


def test_an_mvn_restart_starts_a_new_stream_at_once():
    before, after = list(range(52_000, 52_300)), list(range(0, 300))
    fa, out = _stream(before + after)
    assert [f.sample_counter for f in out] == before + after   # no frame lost, none waits
    assert fa.stats.stream_restarts == 1 and fa.stats.out_of_order == 0
    assert fa.stats.last_stream_event == "stream restarted: sample counter 52299 -> 0"
    # a late datagram of the old stream after the restart is not a new restart: it is ignored
    fa2, out2 = _stream(before + after, forged={350: (52_299,)})
    assert len(out2) == len(out) and fa2.stats.stream_restarts == 1 and fa2.stats.rejected_counters == 1


def test_a_forged_counter_behind_costs_at_most_the_confirmation_frames():
    real = list(range(5000, 5200))
    fa, out = _stream(real, forged={50: (10,)})
    got = [f.sample_counter for f in out]
    assert fa.stats.stream_restarts == 1 and fa.stats.counter_jumps == 1   # restarted, then followed the real one back
    assert set(real) - set(got) <= set(range(5050, 5050 + 3)) and got[-1] == real[-1]


def test_a_real_jump_is_followed_with_its_frames():
    """The stream jumps 10 000 samples ahead at once (not explained by the elapsed time): after 3
    frames confirm it, the stream follows and the held frames come out; an outage of 2 s (the
    counter advances with the time) is an ordinary gap."""
    fa, out = _stream(list(range(100, 200)) + list(range(10_200, 10_300)))
    assert [f.sample_counter for f in out] == list(range(100, 200)) + list(range(10_200, 10_300))
    assert fa.stats.counter_jumps == 1 and fa.stats.rejected_counters == 0
    p, q = _pose(5)
    fb = FrameAssembler(expected_types=("02",), rate_hz=240.0)
    got = []
    for i, n in enumerate(list(range(0, 50)) + list(range(530, 580))):
        t = i / 240.0 + (2.0 if n >= 530 else 0.0)
        got += fb.push(mx.encode_pose_quaternion(n, n, IDS, p, q)[0], now=t)
    assert len(got) == 100 and fb.stats.gaps == 1 and fb.stats.gap_samples == 480 and fb.stats.counter_jumps == 0


def test_positions_in_centimetres_are_refused():
    p, q = _pose(0)
    body = np.cumsum(np.abs(p), axis=0) * 0.05  # a plausible body in metres...
    fa = FrameAssembler(expected_types=("02",))
    assert len(fa.push(mx.encode_pose_quaternion(1, 0, IDS, body, q)[0])) == 1
    assert fa.push(mx.encode_pose_quaternion(2, 0, IDS, 100.0 * body, q)[0]) == []   # ...sent in cm
    assert fa.stats.parse_errors == 1 and "not in metres" in fa.stats.last_error and fa.stats.incomplete == 1


def test_scaling_messages_are_decoded_and_merged():
    origins = {"Pelvis": [0, 0, 0.9], "L5": [0, 0, 1.0]}
    points = [(1, 0, "jL5S1", 1, [0, 0, 0.1]), (1, 1, "jRightHip", 1, [0, -0.08, 0]), (2, 0, "jL4L3", 1, [0, 0, 0.1])]
    fa = FrameAssembler()
    for dg in mx.encode_scale(0, 0, origins, points, points_per_datagram=2):
        assert fa.push(dg) == []
    assert fa.stats.scale_messages == 3 and fa.stats.unknown_types == 0
    assert set(fa.scale.segment_origins) == {"Pelvis", "L5"} and fa.scale.points[(1, 1)][0] == "jRightHip"
    assert np.allclose(fa.scale.points[(2, 0)][2], [0, 0, 0.1], atol=1e-7)
    bad = mx.encode_datagrams("13", 0, 0, [b"\x00\x00\x00\x05abc"])[0]   # 5 segments announced, 3 bytes
    assert fa.push(bad) == [] and fa.stats.parse_errors == 1
