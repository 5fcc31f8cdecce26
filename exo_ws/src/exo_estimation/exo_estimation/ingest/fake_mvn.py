"""A fake Xsens MVN network streamer: model motion -> MvnFrame -> MXTP datagrams -> UDP.

Library API (used by tests and by the simulation bridge to stream its own subject):
- `frame_from_model(model, q, v, a, sample_counter, time_code_ms)`: the `MvnFrame` of the
  model's state (Pinocchio q, v, a; base twist LOCAL). Segment poses are the URDF link frames
  of the same name (mvn_segments decision); segment velocities/accelerations in world axes
  (classical acceleration of the link origin, m/s^2); trackers at the model's IMU placements:
  orientation sensor -> world, free acceleration (world, m/s^2, gravity removed), the 68-byte
  extras (sensor-frame proper acceleration R^T (a - g) and gyro, rad/s) and a synthetic
  magnetic field `R^T m` with `m = [0.4, 0, -0.9]` a.u.; CoM position/velocity/acceleration.
- `encode_frame(frame, types, max_items)`: the datagrams of one sample (one per type, or split).
- `builtin_motion(model, rate_hz, duration_s)`: a periodic whole-body motion (q, v, a) inside
  the joint limits, analytic derivatives.
- `FakeMvnSender(host, port, rate_hz)`: `send(frame)` / `send_datagrams(list)` /
  `stream(frames, duration)` paced at the rate (absolute schedule, no drift).
- `periodic_stream(model, rate, duration)`: the built-in motion's datagrams, one period computed
  and repeated with running counters (`restamp`), so that the sender costs little CPU.
Command: `fake_mvn_sender --port 9763 --rate 240 --duration 10 [--urdf F] [--host 127.0.0.1]
[--types 02,21,22,23,24,25] [--max-items N]` sends the built-in motion.
"""
from __future__ import annotations

import argparse
import socket
import sys
import time
from typing import Iterable, Iterator, Sequence

import numpy as np
import pinocchio as pin

from exo_estimation.ingest import mvn_stream as mx
from exo_estimation.ingest.imu_from_mvn import GRAVITY
from exo_estimation.ingest.mvn_frame import MvnFrame
from exo_estimation.ingest.mvn_segments import N_SEGMENTS, SEGMENT_NAMES, segment_id

ALL_TYPES = ("02", "21", "22", "23", "24", "25")
MAGNETIC_FIELD = np.array([0.4, 0.0, -0.9])
DEFAULT_URDF = "exoSubject01"  # the project's default subject (exo_estimation.model.resolve.DEFAULT_SUBJECT)


def _xyzw(R: np.ndarray) -> np.ndarray:
    return pin.Quaternion(R).coeffs().copy()  # Eigen coeffs are x, y, z, w


class _ModelFrames:
    """Per-model cache: link frame ids of the 23 segments and the IMU placements."""

    def __init__(self, model):
        self.model = model
        self.data = model.create_data()
        self.seg_frames = [model.link_frame_id(n) for n in SEGMENT_NAMES]
        self.imus = sorted(model.imus, key=lambda imu: segment_id(imu.link))


_CACHE: dict[int, _ModelFrames] = {}


def frame_from_model(model, q, v, a, sample_counter: int = 0, time_code_ms: int = 0,
                     time_code: str | None = None) -> MvnFrame:
    """The MvnFrame an ideal suit would stream for the model state (q, v, a); see module docstring."""
    mf = _CACHE.get(id(model))
    if mf is None or mf.model is not model:
        mf = _CACHE[id(model)] = _ModelFrames(model)
    pm, d = model.model, mf.data
    pin.forwardKinematics(pm, d, q, v, a)
    pin.updateFramePlacements(pm, d)
    LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
    S = N_SEGMENTS
    pos, quat = np.empty((S, 3)), np.empty((S, 4))
    vel, acc, om, dom = (np.empty((S, 3)) for _ in range(4))
    for k, fid in enumerate(mf.seg_frames):
        M = d.oMf[fid]
        pos[k], quat[k] = M.translation, _xyzw(M.rotation)
        tw = pin.getFrameVelocity(pm, d, fid, LWA)
        vel[k], om[k] = tw.linear, tw.angular
        acc[k] = pin.getFrameClassicalAcceleration(pm, d, fid, LWA).linear
        dom[k] = pin.getFrameAcceleration(pm, d, fid, LWA).angular
    n = len(mf.imus)
    tq, tfree, tacc, tgyr, tmag = np.empty((n, 4)), np.empty((n, 3)), np.empty((n, 3)), np.empty((n, 3)), np.empty((n, 3))
    for k, imu in enumerate(mf.imus):
        X = imu.joint_H_sensor
        M = d.oMi[imu.joint_id] * X
        vs = X.actInv(d.v[imu.joint_id])
        as_ = X.actInv(d.a[imu.joint_id])
        a_cl = as_.linear + np.cross(vs.angular, vs.linear)  # classical acc, sensor frame
        R = M.rotation
        tq[k] = _xyzw(R)
        tfree[k] = R @ a_cl
        tacc[k] = R.T @ (tfree[k] - GRAVITY)
        tgyr[k] = vs.angular
        tmag[k] = R.T @ MAGNETIC_FIELD
    pin.centerOfMass(pm, d, q, v, a)
    return MvnFrame(sample_counter=sample_counter, time_code_ms=time_code_ms,
                    segment_ids=np.arange(1, S + 1), position=pos, orientation_xyzw=quat, velocity=vel,
                    acceleration=acc, angular_velocity=om, angular_acceleration=dom,
                    tracker_segment_ids=np.array([segment_id(i.link) for i in mf.imus]),
                    tracker_orientation_xyzw=tq, tracker_free_acceleration=tfree, tracker_acceleration=tacc,
                    tracker_angular_velocity=tgyr, tracker_magnetic_field=tmag,
                    com_position=d.com[0].copy(), com_velocity=d.vcom[0].copy(), com_acceleration=d.acom[0].copy(),
                    time_code=time_code if time_code is not None else mx.format_time_code(time_code_ms / 1000.0),
                    message_types=ALL_TYPES)


def encode_frame(frame: MvnFrame, types: Sequence[str] = ALL_TYPES, max_items: int | None = None) -> list[bytes]:
    """All datagrams of one sample (note §1.8 checklist), types in the given order."""
    n, tc, ids = frame.sample_counter, frame.time_code_ms, frame.segment_ids
    kw = dict(character_id=frame.character_id, max_items=max_items)
    out: list[bytes] = []
    for t in types:
        if t == "02":
            out += mx.encode_pose_quaternion(n, tc, ids, frame.position, frame.orientation_xyzw, **kw)
        elif t == "21":
            out += mx.encode_linear_kinematics(n, tc, ids, frame.position, frame.velocity, frame.acceleration, **kw)
        elif t == "22":
            out += mx.encode_angular_kinematics(n, tc, ids, frame.orientation_xyzw, frame.angular_velocity,
                                                frame.angular_acceleration, **kw)
        elif t == "23":
            out += mx.encode_tracker_kinematics(n, tc, frame.tracker_segment_ids, frame.tracker_orientation_xyzw,
                                                frame.tracker_free_acceleration, frame.tracker_magnetic_field,
                                                frame.tracker_acceleration, frame.tracker_angular_velocity, **kw)
        elif t == "24":
            out += mx.encode_center_of_mass(n, tc, frame.com_position, frame.com_velocity, frame.com_acceleration,
                                            character_id=frame.character_id)
        elif t == "25":
            out += mx.encode_time_code(n, tc, frame.time_code or mx.format_time_code(tc / 1000.0),
                                       character_id=frame.character_id)
        else:
            raise ValueError(f"fake sender cannot encode message type {t!r} (supported: {ALL_TYPES})")
    return out


def motion_amplitudes(model) -> tuple[np.ndarray, np.ndarray]:
    """Centre and amplitude (rad) of the built-in joint motion, inside the limits with a 0.05 rad margin."""
    lo, hi = model.joint_lower_limits(), model.joint_upper_limits()
    amp = np.minimum(0.35, 0.2 * (hi - lo))
    centre = np.clip(0.0, lo + amp + 0.05, hi - amp - 0.05)
    return centre, amp


def builtin_motion(model, rate_hz: float = 240.0, duration_s: float = 10.0, period_s: float = 4.0,
                   t0: float = 0.0) -> Iterator[tuple[float, np.ndarray, np.ndarray, np.ndarray]]:
    """(t, q, v, a) of a periodic whole-body motion: each joint `c + A sin(2 pi k t / T + phi)`,
    pelvis at ~1 m height swaying by 3 cm and turning about z by +-0.3 rad, tilted 0.1 rad."""
    n = model.n_joints
    c, A = motion_amplitudes(model)
    rng = np.random.default_rng(7)
    w = 2 * np.pi * rng.integers(1, 4, size=n) / period_s
    phi = rng.uniform(0, 2 * np.pi, size=n)
    wb = 2 * np.pi / period_s
    R0 = pin.rpy.rpyToMatrix(0.1, -0.05, 0.0)
    steps = int(round(duration_s * rate_hz))
    for i in range(steps):
        t = t0 + i / rate_hz
        s = c + A * np.sin(w * t + phi)
        ds = A * w * np.cos(w * t + phi)
        dds = -A * w * w * np.sin(w * t + phi)
        p = np.array([0.03 * np.sin(wb * t), 0.03 * np.sin(2 * wb * t), 1.0 + 0.02 * np.sin(wb * t)])
        dp = np.array([0.03 * wb * np.cos(wb * t), 0.06 * wb * np.cos(2 * wb * t), 0.02 * wb * np.cos(wb * t)])
        ddp = np.array([-0.03 * wb**2 * np.sin(wb * t), -0.12 * wb**2 * np.sin(2 * wb * t), -0.02 * wb**2 * np.sin(wb * t)])
        yaw, dyaw, ddyaw = 0.3 * np.sin(wb * t), 0.3 * wb * np.cos(wb * t), -0.3 * wb**2 * np.sin(wb * t)
        R = pin.rpy.rpyToMatrix(0, 0, yaw) @ R0
        om_w, dom_w = np.array([0, 0, dyaw]), np.array([0, 0, ddyaw])
        om_l = R.T @ om_w
        v_l = R.T @ dp
        q = model.configuration(p, _xyzw(R), s)
        v = model.velocity(np.concatenate([v_l, om_l]), ds)
        a = model.velocity(np.concatenate([R.T @ ddp - np.cross(om_l, v_l), R.T @ dom_w]), dds)
        yield t, q, v, a


def model_frames(model, motion: Iterable[tuple[float, np.ndarray, np.ndarray, np.ndarray]],
                 first_sample: int = 0) -> Iterator[MvnFrame]:
    """MvnFrames of a (t, q, v, a) motion; sample counters from `first_sample` (wrapping at 2^32)."""
    for k, (t, q, v, a) in enumerate(motion):
        yield frame_from_model(model, q, v, a, (first_sample + k) & 0xFFFFFFFF, int(round(t * 1000.0)))


def restamp(datagrams: Sequence[bytes], sample_counter: int, time_code_ms: int) -> list[bytes]:
    """The same datagrams with another sample counter and time code (header bytes 6-9, 12-15);
    a type-25 datagram gets the matching "HH:MM:SS.mmm" string."""
    out = []
    for dg in datagrams:
        b = bytearray(dg)
        mx.struct.pack_into(">I", b, 6, sample_counter & 0xFFFFFFFF)
        mx.struct.pack_into(">I", b, 12, time_code_ms & 0xFFFFFFFF)
        if b[4:6] == b"25":
            b[28:40] = mx.format_time_code(time_code_ms / 1000.0).encode("ascii")
        out.append(bytes(b))
    return out


def periodic_stream(model, rate_hz: float, duration_s: float, period_s: float = 4.0, first_sample: int = 0,
                    types: Sequence[str] = ALL_TYPES, max_items: int | None = None) -> Iterator[list[bytes]]:
    """Datagrams of the built-in motion, one list per frame: one period is computed with the
    model and then repeated with running counters (the motion has period `period_s`)."""
    n_period = int(round(period_s * rate_hz))
    cycle = [encode_frame(f, types, max_items)
             for f in model_frames(model, builtin_motion(model, rate_hz, min(period_s, duration_s), period_s))]
    for k in range(int(round(duration_s * rate_hz))):
        yield restamp(cycle[k % n_period], first_sample + k, int(round(k / rate_hz * 1000.0)))


class FakeMvnSender:
    """Sends MvnFrames as MXTP datagrams over UDP to (host, port) at `rate_hz`."""

    def __init__(self, host: str = "127.0.0.1", port: int = 9763, rate_hz: float = 240.0,
                 types: Sequence[str] = ALL_TYPES, max_items: int | None = None):
        self.addr = (host, int(port))
        self.rate = float(rate_hz)
        self.types, self.max_items = tuple(types), max_items
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sent_frames = 0
        self.sent_datagrams = 0

    def send(self, frame: MvnFrame) -> None:
        for dg in encode_frame(frame, self.types, self.max_items):
            self.sock.sendto(dg, self.addr)
            self.sent_datagrams += 1
        self.sent_frames += 1

    def send_datagrams(self, datagrams: Sequence[bytes]) -> None:
        for dg in datagrams:
            self.sock.sendto(dg, self.addr)
            self.sent_datagrams += 1
        self.sent_frames += 1

    def stream(self, frames: Iterable[MvnFrame | Sequence[bytes]], duration_s: float | None = None) -> int:
        """Send frames (MvnFrames, or the datagram lists of `periodic_stream`) on an absolute
        schedule (frame k at start + k / rate); returns frames sent."""
        start = None
        for k, frame in enumerate(frames):
            if start is None:  # the schedule starts with the first frame (a generator may compute first)
                start = time.perf_counter()
            due = start + k / self.rate
            if duration_s is not None and due - start >= duration_s:
                break
            delay = due - time.perf_counter()
            if delay > 0:
                time.sleep(delay)
            if isinstance(frame, MvnFrame):
                self.send(frame)
            else:
                self.send_datagrams(frame)
        return self.sent_frames

    def close(self) -> None:
        self.sock.close()


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="fake_mvn_sender", description="Send a built-in whole-body motion as an Xsens MVN stream (UDP).")
    ap.add_argument("--host", default="127.0.0.1")
    ap.add_argument("--port", type=int, default=9763)
    ap.add_argument("--rate", type=float, default=240.0, help="frames per second")
    ap.add_argument("--duration", type=float, default=10.0, help="seconds")
    ap.add_argument("--urdf", default=DEFAULT_URDF, help="URDF path, package:// URI or subject name (exoSubject01)")
    ap.add_argument("--types", default=",".join(ALL_TYPES), help="comma-separated MXTP types")
    ap.add_argument("--max-items", type=int, default=0, help="split messages into datagrams of at most N items (0: no split)")
    ap.add_argument("--first-sample", type=int, default=0, help="first sample counter (test wrap-around)")
    args = ap.parse_args(argv)
    from exo_estimation.errors import ModelError
    from exo_estimation.model.human_model import HumanModel
    try:
        model = HumanModel.from_urdf(args.urdf)
    except ModelError as exc:
        print(f"fake_mvn_sender: {exc}", file=sys.stderr)
        return 2
    sender = FakeMvnSender(args.host, args.port, args.rate, args.types.split(","), args.max_items or None)
    types = args.types.split(",")
    for t in types:
        if t not in ALL_TYPES:
            print(f"fake_mvn_sender: --types: {t!r} is not one of {','.join(ALL_TYPES)}", file=sys.stderr)
            return 2
    frames = periodic_stream(model, args.rate, args.duration, first_sample=args.first_sample, types=types,
                             max_items=args.max_items or None)
    try:
        n = sender.stream(frames, args.duration)
    except KeyboardInterrupt:
        n = sender.sent_frames
    except OSError as exc:
        print(f"fake_mvn_sender: cannot send to {args.host}:{args.port}: {exc}", file=sys.stderr)
        return 2
    finally:
        sender.close()
    print(f"fake_mvn_sender: sent {n} frames ({sender.sent_datagrams} datagrams) to {args.host}:{args.port}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
