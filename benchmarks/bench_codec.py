"""Benchmark: the message path per message type: ours (exo_estimation.convert) vs rclpy vs rosbags.

For each hot message of the graph, with realistic sizes (17 IMUs, 23 segments, 48 joints, the
estimate's link wrenches), in the same process and interleaved over `--rounds` rounds (the
machine is shared: medians are printed):

- build: `convert.*_to_msg` from the cores' arrays (rclpy classes; rosbags classes);
- rclpy: `serialize_message` / `deserialize_message` (what the nodes and DDS do);
- rosbags: `serialize_cdr` / `deserialize_cdr` (what the bag tools do, with the bag's definitions);
- read: `convert.*_from_msg` back to arrays (from the rclpy and the rosbags object).

Baseline (same run): the former ImuFrame of 17 nested sensor_msgs/Imu, i.e. 17 Imu messages
deserialized by rclpy and read back field by field; the ratio printed is the flat ImuFrame's
rclpy deserialize + read against it.
"""
from __future__ import annotations

import argparse
import statistics
import time

import numpy as np


def _timer(fn, n: int) -> float:
    fn()
    t0 = time.perf_counter()
    for _ in range(n):
        fn()
    return (time.perf_counter() - t0) / n * 1e6


def _samples():
    from types import SimpleNamespace

    from exo_estimation.ingest import fake_mvn
    from exo_estimation.ingest.imu_from_mvn import imu_frame_from_mvn
    from exo_estimation.kinematics.state_tracker import HumanStateData
    from exo_estimation.model.human_model import HumanModel

    model = HumanModel.from_urdf("exoSubject01")
    _, q, v, a = next(iter(fake_mvn.builtin_motion(model, 240.0, 0.1)))
    frame = fake_mvn.frame_from_model(model, q, v, a, sample_counter=7)
    imu = imu_frame_from_mvn(frame)
    rng = np.random.default_rng(0)
    n = model.n_joints
    state = HumanStateData(1.0, rng.normal(size=3), np.array([0.0, 0.0, 0.0, 1.0]), rng.normal(size=6),
                           rng.normal(size=6), rng.normal(size=n), rng.normal(size=n), rng.normal(size=n), 0.0)
    links = list(model.link_names)
    est = SimpleNamespace(joint_names=model.joint_names, tau=rng.normal(size=n), tau_var=rng.random(n),
                          body_area=[model.body_area[j] for j in model.joint_names], mode="sot", session="WE")
    return model, frame, imu, state, links, est


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--n", type=int, default=400, help="calls per measurement")
    args = ap.parse_args(argv)

    from rclpy.serialization import deserialize_message, serialize_message
    from sensor_msgs.msg import Imu

    from exo_bag.typestore import bag_kit, exo_typestore
    from exo_estimation import convert

    ts, kit = exo_typestore(), bag_kit()
    model, frame, imu, state, links, est = _samples()
    names = model.joint_names
    W = np.random.default_rng(1).normal(size=(len(links), 6))
    cases = {
        "ImuFrame (17 IMUs)": (lambda k=convert.RCLPY: convert.imu_frame_to_msg(imu, 1.0, k),
                               lambda m: convert.imu_frame_from_msg(m)),
        "SegmentKinematics (23)": (lambda k=convert.RCLPY: convert.segment_kinematics_to_msg(frame, 1.0, k),
                                   lambda m: convert.segment_kinematics_from_msg(m)),
        "HumanState (48 joints)": (lambda k=convert.RCLPY: convert.human_state_to_msg(state, names, "Pelvis", 1.0, k),
                                   lambda m: convert.human_state_from_msg(m)),
        "JointTorques (48)": (lambda k=convert.RCLPY: convert.joint_torques_to_msg(est, 1.0, k),
                              lambda m: convert.arr(m.torque)),
        "LinkWrenches (feet)": (lambda k=convert.RCLPY: convert.link_wrenches_to_msg(
            {"LeftFoot": W[0], "RightFoot": W[1]}, "shoes", 1.0, kit=k), lambda m: convert.link_wrench_arrays_from_msg(m)),
        f"LinkWrenches ({len(links)} links)": (lambda k=convert.RCLPY: convert.link_wrenches_to_msg(
            (links, W), "estimate", 1.0, kit=k), lambda m: convert.link_wrench_arrays_from_msg(m)),
    }
    imus = [Imu() for _ in range(17)]
    for m, q, w, acc in zip(imus, imu.orientation_xyzw, imu.angular_velocity, imu.proper_acceleration):
        m.orientation.x, m.orientation.y, m.orientation.z, m.orientation.w = map(float, q)
        m.linear_acceleration.x, m.linear_acceleration.y, m.linear_acceleration.z = map(float, acc)
    imu_raw = [serialize_message(m) for m in imus]

    def nested_baseline():
        out = [deserialize_message(r, Imu) for r in imu_raw]
        return np.array([[m.linear_acceleration.x, m.linear_acceleration.y, m.linear_acceleration.z] for m in out])

    results: dict[str, dict[str, list[float]]] = {}
    base: list[float] = []
    for _ in range(args.rounds):
        base.append(_timer(nested_baseline, args.n))
        for name, (build, read) in cases.items():
            msg = build()
            rb = build(kit)
            typ = rb.__msgtype__
            raw = serialize_message(msg)
            braw = bytes(ts.serialize_cdr(rb, typ))
            r = results.setdefault(name, {})
            for key, fn in (
                    ("build rclpy", build), ("build rosbags", lambda: build(kit)),
                    ("rclpy serialize", lambda: serialize_message(msg)),
                    ("rclpy deserialize", lambda: deserialize_message(raw, type(msg))),
                    ("rosbags serialize", lambda: ts.serialize_cdr(rb, typ)),
                    ("rosbags deserialize", lambda: ts.deserialize_cdr(braw, typ)),
                    ("read (rclpy msg)", lambda: read(msg)),
                    ("read (rosbags msg)", lambda: read(rb))):
                r.setdefault(key, []).append(_timer(fn, args.n))
            r.setdefault("bytes", []).append(float(len(braw)))
    med = {n: {k: statistics.median(v) for k, v in r.items()} for n, r in results.items()}
    cols = ["build rclpy", "rclpy serialize", "rclpy deserialize", "read (rclpy msg)", "build rosbags",
            "rosbags serialize", "rosbags deserialize", "read (rosbags msg)"]
    print(f"message path per type, median of {args.rounds} rounds x {args.n} calls, microseconds")
    print(f"{'message':<26}{'bytes':>7}" + "".join(f"{c:>21}" for c in cols))
    for n, r in med.items():
        print(f"{n:<26}{r['bytes']:>7.0f}" + "".join(f"{r[c]:>21.1f}" for c in cols))
    flat = med["ImuFrame (17 IMUs)"]["rclpy deserialize"] + med["ImuFrame (17 IMUs)"]["read (rclpy msg)"]
    b = statistics.median(base)
    print(f"\nbaseline: the former nested ImuFrame (17 sensor_msgs/Imu, rclpy deserialize + read): {b:.1f} us")
    print(f"flat ImuFrame rclpy deserialize + read: {flat:.1f} us; ratio {flat / b:.3f} (< 1: faster)")
    print("live path per 60 Hz frame (ours = build + rclpy serialize, and deserialize + read; publisher and"
          " subscriber sides):")
    for n in ("ImuFrame (17 IMUs)", "SegmentKinematics (23)", "HumanState (48 joints)"):
        r = med[n]
        print(f"  {n}: publish {r['build rclpy'] + r['rclpy serialize']:.1f} us, "
              f"receive {r['rclpy deserialize'] + r['read (rclpy msg)']:.1f} us")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
