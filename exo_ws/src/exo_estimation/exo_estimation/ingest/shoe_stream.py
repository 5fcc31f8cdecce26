"""The ftShoes stream: a UDP line protocol, a CSV file format, sample assembly, a fake sender.

**Protocol** (our design; ASCII, one reading per line, `\\n`-terminated; a UDP datagram carries
one or more lines, the fake sends the 4 readings of one sample in one datagram):

    FTS <seq> <t> <foot> <sensor> <fx> <fy> <fz> <tx> <ty> <tz>

- `seq`: u32 sample counter (all 4 sensors of one instant share it; wraps at 2^32);
- `t`: sender time of the sample, s (float);
- `foot`: `LeftFoot` | `RightFoot`; `sensor`: `front` | `rear`;
- wrench the ground exerts on the shoe, in the sensor frame about its origin: N, N m.

**CSV**: header `seq,t,foot,sensor,fx,fy,fz,tx,ty,tz`, then one reading per row, same meaning.

A line that does not follow this raises `ParseError` naming the field; the node counts and
drops it. `ShoeSampleAssembler` groups the 4 readings of a `seq` (and drops an incomplete
sample when a newer seq arrives, counted; skipped seqs counted as gaps, not interpolated). A seq
at most `REORDER_WINDOW` (16) samples behind the last sample is late (`out_of_order`, dropped);
one further behind means the sender restarted (its counter back to 0): a new stream begins there,
counted in `restarts` (before 2026-12-17 every later sample of a restarted sender was dropped as
out of order, the defect MVN's `ContinuityRule` mended for the suit).

A datagram that is exactly one sample (the 4 readings of one seq and t, in `READINGS` order, as the
fake and `FakeShoeSender` send them) takes a shorter path, `parse_sample_datagram` and
`ShoeSampleAssembler.push_sample`, with the same result as its 4 readings one by one (tested on
mutated datagrams); anything else takes the general one. Measured 2026-12-17 in the node at
1 kHz (thread CPU time per datagram, live): parsing 40 us and assembling 32 us by the general
path, insole_ingest's receive thread 15-20 % of a core in all.
"""
from __future__ import annotations

import csv
import math
import socket
import time
from dataclasses import dataclass
from typing import Iterable, Iterator

import numpy as np

from exo_estimation.errors import ParseError
from exo_estimation.ingest.mvn_assembler import REORDER_WINDOW, counter_delta
from exo_estimation.ingest.shoes import (FEET, READINGS, SENSORS, ShoeGeometry, combine_feet, feet_of_readings,
                                         split_foot_wrench)

CSV_HEADER = ("seq", "t", "foot", "sensor", "fx", "fy", "fz", "tx", "ty", "tz")


class ShoeReading:
    """One sensor's reading: `seq`, sender time `t` (s), `foot`, `sensor`, `wrench` ((6,) [f; tau]
    sensor frame, N, N m). A plain slotted class: 4000 are made a second at 1 kHz (a frozen
    dataclass's __init__ took 3 times as long)."""

    __slots__ = ("seq", "t", "foot", "sensor", "wrench")

    def __init__(self, seq: int, t: float, foot: str, sensor: str, wrench: np.ndarray):
        self.seq, self.t, self.foot, self.sensor, self.wrench = seq, t, foot, sensor, wrench

    def __repr__(self) -> str:
        return f"ShoeReading(seq={self.seq}, t={self.t}, foot={self.foot!r}, sensor={self.sensor!r}, wrench={self.wrench})"


@dataclass
class ShoeSample:
    """The 4 sensor readings of one instant and the combined foot wrenches (foot frames)."""

    seq: int
    t: float
    raw: dict            # (foot, sensor) -> (6,)
    feet: dict           # foot -> (6,) foot frame about the foot origin


def _reading(seq: str, t: str, foot: str, sensor: str, values: list[str], where: str) -> ShoeReading:
    try:
        n = int(seq)
    except ValueError:
        raise ParseError(f"{where}: seq {seq!r} is not an integer") from None
    if not 0 <= n < 1 << 32:
        raise ParseError(f"{where}: seq {n} outside the u32 range")
    try:
        tt = float(t)
    except ValueError:
        raise ParseError(f"{where}: t {t!r} is not a number") from None
    if foot not in FEET:
        raise ParseError(f"{where}: foot {foot!r} is not one of {FEET}")
    if sensor not in SENSORS:
        raise ParseError(f"{where}: sensor {sensor!r} is not one of {SENSORS}")
    try:
        vals = [float(v) for v in values]
    except ValueError:
        for name, v in zip(CSV_HEADER[4:], values):  # name the field
            try:
                float(v)
            except ValueError:
                raise ParseError(f"{where}: {name} {v!r} is not a number") from None
        raise
    w = np.array(vals)
    if not (math.isfinite(tt) and all(map(math.isfinite, vals))):
        raise ParseError(f"{where}: t or wrench not finite")
    return ShoeReading(n, tt, foot, sensor, w)


def parse_line(line: str, where: str = "line") -> ShoeReading:
    """One protocol line (see module docstring); ParseError naming the bad field."""
    parts = line.split()
    if len(parts) != 11 or parts[0] != "FTS":
        raise ParseError(f"{where}: expected 'FTS seq t foot sensor fx fy fz tx ty tz', got {line[:80]!r}")
    return _reading(parts[1], parts[2], parts[3], parts[4], parts[5:], where)


def parse_datagram(data: bytes) -> tuple[list[ShoeReading], list[str]]:
    """All readings of a datagram and the error messages of its bad lines (never raises)."""
    try:
        text = data.decode("ascii")
    except UnicodeDecodeError:
        return [], ["datagram is not ASCII"]
    readings, errors = [], []
    for k, line in enumerate(text.splitlines()):
        if not line.strip():
            continue
        try:
            readings.append(parse_line(line, f"line {k}"))
        except ParseError as exc:
            errors.append(str(exc))
    return readings, errors


def parse_sample_datagram(data: bytes) -> tuple[int, float, np.ndarray] | None:
    """(seq, t, (4, 6) wrenches in `READINGS` order) of a datagram that is exactly one valid
    sample in canonical order (module docstring); None for anything else (then `parse_datagram`
    gives the readings and the errors). The same checks and conversions as `parse_line`: a
    datagram this accepts gives what `parse_datagram` gives."""
    if not data.isascii():
        return None
    lines = [line for line in data.decode("ascii").splitlines() if line.strip()]
    if len(lines) != len(READINGS):
        return None
    rows = [line.split() for line in lines]
    first = rows[0]
    if len(first) != 11:
        return None
    seq, t = first[1], first[2]
    for parts, (foot, sensor) in zip(rows, READINGS):
        if (len(parts) != 11 or parts[0] != "FTS" or parts[1] != seq or parts[2] != t
                or parts[3] != foot or parts[4] != sensor):
            return None
    try:
        n, tt = int(seq), float(t)
        w = np.array([[float(v) for v in parts[5:]] for parts in rows])
    except ValueError:
        return None
    if not (0 <= n < 1 << 32 and math.isfinite(tt) and np.isfinite(w).all()):
        return None
    return n, tt, w


def format_line(r: ShoeReading) -> str:
    w = r.wrench
    return (f"FTS {r.seq & 0xFFFFFFFF} {r.t:.6f} {r.foot} {r.sensor} "
            + " ".join(f"{x:.9g}" for x in w) + "\n")


def read_csv(path: str) -> Iterator[ShoeReading]:
    """Readings of a CSV file (module docstring); ParseError with the row number on a bad row."""
    with open(path, newline="", encoding="utf-8") as fh:
        rows = csv.reader(fh)
        header = next(rows, None)
        if header is None or tuple(h.strip() for h in header) != CSV_HEADER:
            raise ParseError(f"{path}: header must be {','.join(CSV_HEADER)}, got {header}")
        for k, row in enumerate(rows, start=2):
            if not row:
                continue
            if len(row) != len(CSV_HEADER):
                raise ParseError(f"{path}:{k}: {len(row)} fields, expected {len(CSV_HEADER)}")
            yield _reading(row[0], row[1], row[2].strip(), row[3].strip(), row[4:], f"{path}:{k}")


def write_csv(path: str, readings: Iterable[ShoeReading]) -> None:
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(CSV_HEADER)
        for r in readings:
            w.writerow([r.seq, f"{r.t:.6f}", r.foot, r.sensor] + [f"{x:.9g}" for x in r.wrench])


@dataclass
class ShoeStats:
    readings: int = 0
    samples: int = 0
    bad_lines: int = 0
    incomplete: int = 0
    gaps: int = 0
    gap_samples: int = 0
    out_of_order: int = 0
    restarts: int = 0
    last_error: str = ""
    last_restart: str = ""


class ShoeSampleAssembler:
    """Readings -> complete `ShoeSample`s (all 4 sensors of one seq), combined per foot."""

    def __init__(self, geometry: ShoeGeometry | None = None, window: int = REORDER_WINDOW):
        self.geometry = geometry or ShoeGeometry()
        self.window = int(window)
        self.stats = ShoeStats()
        self._seq: int | None = None
        self._raw: dict = {}
        self._last: int | None = None

    def push(self, r: ShoeReading) -> list[ShoeSample]:
        self.stats.readings += 1
        if not self._admit(r.seq):
            self.stats.out_of_order += 1
            return []
        self._seq = r.seq
        self._raw[(r.foot, r.sensor)] = r.wrench
        if len(self._raw) < len(READINGS):
            return []
        raw = self._raw
        return self._complete(r.t, raw, combine_feet(self.geometry, raw))

    def push_sample(self, seq: int, t: float, wrenches: np.ndarray) -> list[ShoeSample]:
        """The 4 readings of one sample at once ((4, 6) in `READINGS` order, checked by
        `parse_sample_datagram`): what pushing them one by one gives, with one check instead of four.
        Behind a pending partial sample of the same seq, the readings go one by one (the sample is
        then completed by the first missing one, and the rest are late)."""
        if self._raw and self._seq == seq:
            return sum((self.push(ShoeReading(seq, t, f, s, w)) for (f, s), w in zip(READINGS, wrenches)), [])
        self.stats.readings += len(READINGS)
        if not self._admit(seq):
            self.stats.out_of_order += len(READINGS)
            return []
        self._seq = seq
        return self._complete(t, dict(zip(READINGS, wrenches)), feet_of_readings(self.geometry, wrenches.reshape(-1)))

    def _admit(self, seq: int) -> bool:
        """Whether a reading of `seq` joins the stream: False when it is late (at most `window`
        behind the last sample, or behind the pending one); a seq further behind starts a new stream
        (the sender restarted). A pending sample that a newer seq leaves incomplete is dropped, counted."""
        for ref in (self._last, self._seq):
            if ref is not None and counter_delta(seq, ref) < -self.window:
                self._restart(seq)
                break
        if self._last is not None and counter_delta(seq, self._last) <= 0:
            return False
        if self._seq is not None and seq != self._seq:
            if counter_delta(seq, self._seq) < 0:
                return False
            self.stats.incomplete += 1
            self._raw = {}
        return True

    def _restart(self, seq: int) -> None:
        st = self.stats
        if self._raw:
            st.incomplete += 1
        st.restarts += 1
        st.last_restart = f"seq {self._last if self._last is not None else self._seq} -> {seq}"
        self._seq, self._raw, self._last = None, {}, None

    def _complete(self, t: float, raw: dict, feet: dict) -> list[ShoeSample]:
        st, seq = self.stats, self._seq
        self._raw, self._seq = {}, None
        if self._last is not None:
            d = counter_delta(seq, self._last)
            if d > 1:
                st.gaps += 1
                st.gap_samples += d - 1
        self._last = seq
        st.samples += 1
        return [ShoeSample(seq, t, raw, feet)]


def readings_of_foot_wrenches(geometry: ShoeGeometry, seq: int, t: float, feet: dict,
                              front_share: float = 0.5) -> list[ShoeReading]:
    """The 4 sensor readings whose combination is the given foot wrenches (foot -> (6,))."""
    out = []
    for foot in FEET:
        front, rear = split_foot_wrench(geometry, foot, feet[foot], front_share)
        out += [ShoeReading(seq, t, foot, "front", front), ShoeReading(seq, t, foot, "rear", rear)]
    return out


def standing_wrenches(t: float, mass_kg: float = 75.0, g: float = 9.81) -> dict:
    """Built-in fake: quiet standing, weight shifting between the feet at 0.25 Hz (foot frames)."""
    share = 0.5 + 0.2 * math.sin(2 * math.pi * 0.25 * t)
    w = mass_kg * g
    out = {}
    for foot, s in (("LeftFoot", share), ("RightFoot", 1.0 - share)):
        f = np.array([2.0 * math.sin(2 * math.pi * 0.5 * t), 0.0, s * w])
        out[foot] = np.concatenate([f, [0.0, 0.05 * f[2], 0.0]])  # centre of pressure 5 cm ahead of the ankle
    return out


class FakeShoeSender:
    """Sends foot wrenches (split over the 4 sensors) as protocol datagrams to (host, port)."""

    def __init__(self, host: str = "127.0.0.1", port: int = 9764, geometry: ShoeGeometry | None = None):
        self.addr = (host, int(port))
        self.geometry = geometry or ShoeGeometry()
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sent = 0

    def send(self, seq: int, t: float, feet: dict, front_share: float = 0.5) -> None:
        lines = "".join(format_line(r) for r in readings_of_foot_wrenches(self.geometry, seq, t, feet, front_share))
        self.sock.sendto(lines.encode("ascii"), self.addr)
        self.sent += 1

    def stream_standing(self, rate_hz: float = 1000.0, duration_s: float = 10.0, mass_kg: float = 75.0,
                        period_s: float = 4.0) -> int:
        """The built-in standing motion (period 4 s) at `rate_hz`; one period of wrench text is
        formatted in advance, each datagram only gets its seq and t."""
        n_period = int(round(period_s * rate_hz))
        cycle = []
        for k in range(n_period):
            rs = readings_of_foot_wrenches(self.geometry, 0, 0.0, standing_wrenches(k / rate_hz, mass_kg))
            cycle.append([f"{r.foot} {r.sensor} " + " ".join(f"{x:.9g}" for x in r.wrench) + "\n" for r in rs])
        start = time.perf_counter()
        for k in range(int(round(duration_s * rate_hz))):
            delay = start + k / rate_hz - time.perf_counter()
            if delay > 0:
                time.sleep(delay)
            prefix = f"FTS {k & 0xFFFFFFFF} {k / rate_hz:.6f} "
            self.sock.sendto("".join(prefix + line for line in cycle[k % n_period]).encode("ascii"), self.addr)
            self.sent += 1
        return self.sent

    def close(self) -> None:
        self.sock.close()


def main(argv: list[str] | None = None) -> int:
    """`fake_shoe_sender --port 9764 --rate 1000 --duration 10 [--mass 75]`: the built-in
    quiet-standing wrenches in the line protocol over UDP (module docstring)."""
    import argparse
    import sys

    ap = argparse.ArgumentParser(prog="fake_shoe_sender", description="Send fake ftShoes readings (UDP line protocol).")
    ap.add_argument("--host", default="127.0.0.1")
    ap.add_argument("--port", type=int, default=9764)
    ap.add_argument("--rate", type=float, default=1000.0)
    ap.add_argument("--duration", type=float, default=10.0)
    ap.add_argument("--mass", type=float, default=75.0, help="kg")
    args = ap.parse_args(argv)
    sender = FakeShoeSender(args.host, args.port)
    print(f"fake_shoe_sender: streaming to {args.host}:{args.port} at {args.rate:g} Hz for {args.duration:g} s",
          flush=True)
    try:
        n = sender.stream_standing(args.rate, args.duration, args.mass)
    except KeyboardInterrupt:
        n = sender.sent
    except OSError as exc:
        print(f"fake_shoe_sender: cannot send to {args.host}:{args.port}: {exc}", file=sys.stderr)
        return 2
    finally:
        sender.close()
    print(f"fake_shoe_sender: sent {n} samples to {args.host}:{args.port}")
    return 0
