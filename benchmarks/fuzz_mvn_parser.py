"""Fuzz the MXTP datagram parser (never raises on arbitrary bytes, >= 100 000 inputs).

Run: python benchmarks/fuzz_mvn_parser.py [--examples 100000] [--seed 0]

Targets, for every generated input:
1. `parse_datagram` + `decode_message` raise nothing but `ParseError` (subclasses);
2. `FrameAssembler.push` raises nothing at all (errors are counted in its stats);
3. a decoded pose never carries a non-unit quaternion or a non-finite value.
Inputs (hypothesis): raw random bytes; "MXTP" + 2 digits + random header/payload; valid
datagrams of every supported type (split or not) with random byte flips, truncations,
extensions and header field overwrites.
"""
from __future__ import annotations

import argparse
import sys
import time

import numpy as np
from hypothesis import HealthCheck, given, settings, strategies as st

from exo_estimation.errors import ParseError
from exo_estimation.ingest import mvn_stream as mx
from exo_estimation.ingest.mvn_assembler import FrameAssembler


def valid_datagrams(seed: int = 0) -> list[bytes]:
    rng = np.random.default_rng(seed)
    ids = np.arange(1, 24)
    q = rng.normal(size=(23, 4))
    q /= np.linalg.norm(q, axis=1)[:, None]
    p = rng.normal(size=(23, 3))
    t = ids[:17]
    out = []
    for mi in (None, 7):
        out += mx.encode_pose_quaternion(5, 9, ids, p, q, max_items=mi)
        out += mx.encode_pose_euler(5, 9, ids, p, p, max_items=mi)
        out += mx.encode_linear_kinematics(5, 9, ids, p, p, p, max_items=mi)
        out += mx.encode_angular_kinematics(5, 9, ids, q, p, p, max_items=mi)
        out += mx.encode_tracker_kinematics(5, 9, t, q[:17], p[:17], p[:17], p[:17], p[:17], max_items=mi)
        out += mx.encode_tracker_kinematics(5, 9, t, q[:17], p[:17], p[:17], max_items=mi)
    out += mx.encode_center_of_mass(5, 9, [1, 2, 3], [0, 0, 0], [1, 1, 1])
    out += mx.encode_center_of_mass(5, 9, [1, 2, 3])
    out += mx.encode_time_code(5, 9, "01:02:03.004")
    out += mx.encode_datagrams("13", 5, 9, [b"\x00\x00\x00\x01"])
    return out


VALID = valid_datagrams()


@st.composite
def mutated(draw) -> bytes:
    base = bytearray(draw(st.sampled_from(VALID)))
    for _ in range(draw(st.integers(0, 6))):
        op = draw(st.integers(0, 4))
        if op == 0 and base:
            i = draw(st.integers(0, len(base) - 1))
            base[i] = draw(st.integers(0, 255))
        elif op == 1:
            base = base[:draw(st.integers(0, len(base)))]
        elif op == 2:
            base += draw(st.binary(max_size=64))
        elif op == 3 and len(base) >= 24:
            off = draw(st.sampled_from([6, 10, 11, 12, 16, 17, 22]))
            width = {6: 4, 12: 4, 22: 2}.get(off, 1)
            base[off:off + width] = draw(st.binary(min_size=width, max_size=width))
        elif op == 4 and len(base) >= 28:
            i = draw(st.integers(24, len(base) - 4))
            base[i:i + 4] = draw(st.sampled_from([b"\x7f\xc0\x00\x00", b"\x7f\x80\x00\x00", b"\x00\x00\x00\x00",
                                                  b"\x41\x20\x00\x00"]))
    return bytes(base)


def headerish() -> st.SearchStrategy[bytes]:
    return st.builds(lambda d, rest: b"MXTP" + d + rest,
                     st.sampled_from([b"01", b"02", b"21", b"22", b"23", b"24", b"25", b"99", b"13"]),
                     st.binary(min_size=0, max_size=300))


INPUTS = st.one_of(st.binary(max_size=2100), headerish(), mutated())


def check(data: bytes, assembler: FrameAssembler) -> str:
    """The fuzz target; returns the outcome kind (for the summary)."""
    try:
        dg = mx.parse_datagram(data)
        msg = mx.decode_message(dg)
        kind = type(msg).__name__
        if isinstance(msg, mx.PoseMessage) and msg.orientation_xyzw is not None:
            n = np.linalg.norm(msg.orientation_xyzw, axis=1)
            assert np.all(np.abs(n - 1) < 1e-9), "non-unit quaternion accepted"
            assert np.all(np.isfinite(msg.position)), "non-finite position accepted"
    except ParseError as exc:
        kind = type(exc).__name__
    assembler.push(data)  # must never raise
    return kind


def run(examples: int, seed: int) -> dict:
    counts: dict[str, int] = {}
    assembler = FrameAssembler()

    @settings(max_examples=examples, database=None, deadline=None, derandomize=False,
              suppress_health_check=list(HealthCheck))
    @given(INPUTS)
    def target(data):
        k = check(data, assembler)
        counts[k] = counts.get(k, 0) + 1

    import random
    random.seed(seed)
    target()
    counts["_assembler_parse_errors"] = assembler.stats.parse_errors
    counts["_assembler_frames"] = assembler.stats.frames
    return counts


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--examples", type=int, default=100_000)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    counts = run(args.examples, args.seed)
    dt = time.perf_counter() - t0
    total = sum(v for k, v in counts.items() if not k.startswith("_"))
    print(f"fuzz_mvn_parser: {total} inputs in {dt:.1f} s ({total / dt:.0f}/s), no exception other than ParseError")
    for k in sorted(counts):
        print(f"  {k:28s} {counts[k]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
