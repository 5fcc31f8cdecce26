"""ftShoes: wrench combination (hand computation), protocol and CSV round trips, assembly."""
import os

import numpy as np
import pytest

from exo_estimation.errors import ParseError
from exo_estimation.ingest import shoe_stream as ss
from exo_estimation.ingest.shoes import (Decimator, SensorPose, ShoeGeometry, WrenchLowPass, combine_feet,
                                         combine_foot_wrench, split_foot_wrench)


def test_combination_against_a_hand_computation():
    # front sensor at (0.1, 0, -0.1) rotated 90 deg about z; rear sensor at (-0.05, 0.02, -0.1), identity
    g = ShoeGeometry({("LeftFoot", "front"): SensorPose.from_xyz_rpy((0.1, 0.0, -0.1), (0, 0, np.pi / 2)),
                      ("LeftFoot", "rear"): SensorPose.from_xyz_rpy((-0.05, 0.02, -0.1))})
    front = np.array([1.0, 0.0, 100.0, 0.0, 0.0, 0.5])    # sensor frame
    rear = np.array([0.0, 0.0, 200.0, 1.0, 0.0, 0.0])
    # by hand: front force in foot axes Rz(90) [1,0,100] = [0,1,100]; torque Rz(90)[0,0,0.5] = [0,0,0.5]
    #   p x f = (0.1,0,-0.1) x (0,1,100) = (0*100 - (-0.1)*1, (-0.1)*0 - 0.1*100, 0.1*1 - 0) = (0.1, -10, 0.1)
    # rear: p x f = (-0.05,0.02,-0.1) x (0,0,200) = (0.02*200, 0.05*200, 0) = (4, 10, 0); + tau (1,0,0)
    expected = np.array([0.0, 1.0, 300.0, 0.1 + 4 + 1, -10 + 10, 0.5 + 0.1])
    assert np.allclose(combine_foot_wrench(g, "LeftFoot", front, rear), expected, atol=1e-12)


def test_both_feet_in_one_product_equal_each_foot_alone():
    # combine_feet (the assembler's, one (12, 24) product) against combine_foot_wrench (checked by
    # hand above), on a geometry whose four sensors all differ
    g = ShoeGeometry({("LeftFoot", "front"): SensorPose.from_xyz_rpy((0.1, 0.0, -0.1), (0, 0, np.pi / 2)),
                      ("LeftFoot", "rear"): SensorPose.from_xyz_rpy((-0.05, 0.02, -0.1)),
                      ("RightFoot", "front"): SensorPose.from_xyz_rpy((0.12, -0.01, -0.09), (0.1, 0, -0.3)),
                      ("RightFoot", "rear"): SensorPose.from_xyz_rpy((-0.06, -0.02, -0.1), (0, 0.2, 0))})
    raw = {k: np.random.default_rng(i).normal(size=6) * [20, 20, 400, 5, 5, 2]
           for i, k in enumerate(sorted(g.poses))}
    feet = combine_feet(g, raw)
    assert list(feet) == ["LeftFoot", "RightFoot"]
    for foot in feet:
        assert np.allclose(feet[foot], combine_foot_wrench(g, foot, raw[(foot, "front")], raw[(foot, "rear")]),
                           rtol=1e-14, atol=1e-12)


def test_split_then_combine_is_the_identity():
    g = ShoeGeometry()
    w = np.array([3.0, -2.0, 400.0, 5.0, 12.0, -1.0])
    front, rear = split_foot_wrench(g, "RightFoot", w, 0.3)
    assert np.allclose(combine_foot_wrench(g, "RightFoot", front, rear), w)
    assert front[2] == pytest.approx(0.3 * 400)


def test_protocol_line_and_csv_round_trip(tmp_path):
    g = ShoeGeometry()
    feet = ss.standing_wrenches(0.3)
    readings = ss.readings_of_foot_wrenches(g, 41, 0.041, feet)
    data = "".join(ss.format_line(r) for r in readings).encode()
    back, errors = ss.parse_datagram(data + b"FTS 1 x LeftFoot front 0 0 0 0 0 0\ngarbage\n")
    assert len(back) == 4 and len(errors) == 2 and "t 'x' is not a number" in errors[0]
    asm = ss.ShoeSampleAssembler(g)
    (sample,) = sum((asm.push(r) for r in back), [])
    for foot in feet:
        assert np.allclose(sample.feet[foot], feet[foot], atol=1e-6)
    path = os.fspath(tmp_path / "shoes.csv")
    ss.write_csv(path, readings)
    again = list(ss.read_csv(path))
    assert [(r.seq, r.foot, r.sensor) for r in again] == [(r.seq, r.foot, r.sensor) for r in readings]
    assert np.allclose([r.wrench for r in again], [r.wrench for r in readings], rtol=1e-8)
    with open(path, "a", encoding="utf-8") as fh:
        fh.write("42,0.042,LeftHand,front,0,0,0,0,0,0\n")
    with pytest.raises(ParseError, match=r"shoes.csv:6: foot 'LeftHand'"):
        list(ss.read_csv(path))


def test_assembler_reports_gaps_and_incomplete_samples():
    g = ShoeGeometry()
    asm = ss.ShoeSampleAssembler(g)
    out = []
    for seq in (0xFFFFFFFF, 0, 3):
        out += sum((asm.push(r) for r in ss.readings_of_foot_wrenches(g, seq, 0.0, ss.standing_wrenches(0))), [])
    partial = ss.readings_of_foot_wrenches(g, 4, 0.0, ss.standing_wrenches(0))[:3]
    for r in partial:
        asm.push(r)
    out += sum((asm.push(r) for r in ss.readings_of_foot_wrenches(g, 5, 0.0, ss.standing_wrenches(0))), [])
    assert [s.seq for s in out] == [0xFFFFFFFF, 0, 3, 5]
    assert asm.stats.gaps == 2 and asm.stats.gap_samples == 3 and asm.stats.incomplete == 1


def test_lowpass_keeps_dc_and_attenuates_above_cutoff_and_decimation():
    lp = WrenchLowPass(1000.0, 20.0, 2)
    t = np.arange(2000) / 1000.0
    x = 100.0 + 10.0 * np.sin(2 * np.pi * 200.0 * t)
    y = np.array([lp.update(np.full(6, v))[0] for v in x])
    assert abs(y[-500:].mean() - 100.0) < 0.05 and np.ptp(y[-500:]) < 0.3  # 200 Hz: -40 dB
    d = Decimator(4)
    assert [d.keep() for _ in range(9)] == [True, False, False, False, True, False, False, False, True]


def test_arrival_clock_takes_the_smallest_delay_and_restarts():
    from exo_estimation.ingest.arrival_clock import ArrivalClock

    c = ArrivalClock()
    # first sample processed 8 s late (a start-up backlog): the offset is wrong by 8 s ...
    assert c.stamp(100.0, 1008.0) == 1008.0
    # ... until samples arrive with their real delay (0.5 ms): the offset drops to it
    assert c.stamp(100.001, 1000.0015) == pytest.approx(1000.0015)
    assert c.stamp(100.002, 1000.004) == pytest.approx(1000.0025)  # a later, slower one keeps the offset
    assert c.offset == pytest.approx(900.0005)
    # the sender restarts (its clock back to 0): a new origin, counted
    assert c.stamp(0.0, 2000.0) == 2000.0 and c.restarts == 1


@pytest.mark.parametrize("ppm", [-100.0, 100.0])
def test_arrival_clock_follows_a_drifting_sender_clock(ppm):
    """An hour of 100 Hz shoe samples whose sender clock runs `ppm` off the PC's (a slow clock
    raises the delay, which a minimum over all time never follows): within 1.5 ms throughout."""
    from exo_estimation.ingest.arrival_clock import ArrivalClock

    rng = np.random.default_rng(2)
    n = 360_000
    t = np.arange(n) / 100.0                      # the sender's clock
    send = 1000.0 + t * (1.0 + ppm * 1e-6)        # the same instants on the receiver's clock
    recv = send + 2e-4 + rng.exponential(5e-4, n)
    c = ArrivalClock()
    stamps = np.array([c.stamp(float(a), float(b)) for a, b in zip(t, recv)])
    assert np.max(np.abs(stamps - send)[100:]) < 1.5e-3


def _datagram(g, seq, t, order=None):
    rs = ss.readings_of_foot_wrenches(g, seq, t, ss.standing_wrenches(t))
    if order is not None:
        rs = [rs[k] for k in order]
    return "".join(ss.format_line(r) for r in rs).encode("ascii")


def _mutations(g, rng, seq, t):
    """One sample's datagram as the sender writes it, and ways of getting it wrong or unusual."""
    good = _datagram(g, seq, t)
    lines = good.decode().splitlines(keepends=True)
    yield good
    yield _datagram(g, seq, t, order=[1, 0, 2, 3])                       # valid, other order
    yield ("\n" + good.decode() + "\n\n").encode()                        # blank lines
    yield good.replace(b"\n", b"\r\n")                                    # CRLF
    yield "".join(lines[:3]).encode()                                     # 3 readings
    yield "".join(lines[:2]).replace("\n", " ", 1).encode() + "".join(lines[2:]).encode()  # two on one line
    yield good.replace(b" 0 ", b" nan ", 1)                               # not finite
    yield good.replace(b"LeftFoot", b"LeftFut", 1)
    yield good.replace(b"FTS", b"FTX", 1)
    yield lines[0].encode() + "".join(lines[1:]).replace(f"FTS {seq} ", f"FTS {seq + 1} ", 1).encode()  # mixed seqs
    yield good.replace(b"front", "fr\u00f6nt".encode(), 1)               # not ASCII
    yield good[:-7]                                                       # cut short
    yield good.replace(f"FTS {seq} ".encode(), f"FTS {seq:03d} ".encode(), 1)  # same number, other text
    yield bytes(rng.integers(32, 127, 60, dtype=np.uint8))


def test_the_short_path_of_a_whole_sample_gives_what_the_readings_give():
    """`parse_sample_datagram` + `push_sample` against `parse_datagram` + `push` on a stream with
    mutated datagrams, late, repeated and skipped seqs and a restart: the same samples (bit for bit)
    and the same counts; and the short path is taken for the sender's own datagrams."""
    g = ShoeGeometry()
    rng = np.random.default_rng(3)
    # a wrap, a repeat, a gap, a late one, a jump ahead and back (a restart), another restart
    seqs = [2**32 - 3, 2**32 - 2, 2**32 - 2, 1, 0, 2, 3, 40, 4, 5, 6, *range(7, 30), 0, 1, 3]
    datagrams = []
    for k, seq in enumerate(seqs):
        muts = list(_mutations(g, rng, seq, 0.001 * k))
        picked = [muts[j] for j in rng.choice(len(muts), 3)]
        datagrams += picked + [muts[0]] if k % 4 else [muts[4]] + picked  # one in 4: no good datagram
    general, short = ss.ShoeSampleAssembler(g), ss.ShoeSampleAssembler(g)
    a, b, taken = [], [], 0
    for d in datagrams:
        readings, errors = ss.parse_datagram(d)
        for r in readings:
            a += general.push(r)
        sample = ss.parse_sample_datagram(d)
        if sample is None:
            for r in ss.parse_datagram(d)[0]:
                b += short.push(r)
        else:
            taken += 1
            assert len(readings) == 4 and not errors
            b += short.push_sample(*sample)
    assert taken >= 0.75 * len(seqs)
    assert general.stats == short.stats
    st = general.stats
    assert st.samples > 20 and st.out_of_order > 0 and st.incomplete > 0 and st.gaps > 0 and st.restarts == 2
    assert len(a) == len(b)
    for x, y in zip(a, b):
        assert (x.seq, x.t, list(x.raw)) == (y.seq, y.t, list(y.raw))
        for key in x.raw:
            assert np.array_equal(x.raw[key], y.raw[key])
        for foot in x.feet:
            assert x.feet[foot].tobytes() == y.feet[foot].tobytes()


def test_a_restarted_sender_is_followed_and_a_late_sample_is_dropped():
    """The sender's seq back to 0 after 100 samples (a restart): its samples are kept, counted once
    in `restarts`; a sample a few seqs behind is late (out of order), not a restart."""
    g = ShoeGeometry()
    asm = ss.ShoeSampleAssembler(g)
    out = []
    for seq in list(range(100)) + [97] + list(range(50)):
        out += asm.push_sample(*ss.parse_sample_datagram(_datagram(g, seq, 0.001 * seq)))
    assert [s.seq for s in out] == list(range(100)) + list(range(50))
    assert asm.stats.restarts == 1 and asm.stats.last_restart == "seq 99 -> 0"
    assert asm.stats.out_of_order == 4 and asm.stats.gaps == 0
    # by readings, a restart in the middle of a pending sample drops that sample (incomplete)
    asm2 = ss.ShoeSampleAssembler(g)
    for seq in range(30):
        for r in ss.readings_of_foot_wrenches(g, seq, 0.0, ss.standing_wrenches(0)):
            asm2.push(r)
    for r in ss.readings_of_foot_wrenches(g, 30, 0.0, ss.standing_wrenches(0))[:2]:
        asm2.push(r)
    restarted = sum((asm2.push(r) for r in ss.readings_of_foot_wrenches(g, 0, 0.0, ss.standing_wrenches(0))), [])
    assert [s.seq for s in restarted] == [0] and asm2.stats.restarts == 1 and asm2.stats.incomplete == 1
