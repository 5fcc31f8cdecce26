"""Benchmark: no message lost by bag_recorder ("Reliability").

Publishes, from one process, the study's recording load into a live bag_recorder process:
  /xsens/imu_frame   exo_msgs/ImuFrame with 17 sensor_msgs/Imu   240 Hz
  /shoes/left, /shoes/right   geometry_msgs/WrenchStamped       1 kHz each
  /joint_torques     exo_msgs/JointTorques, 48 joints              60 Hz
for --duration seconds (default 600 s = the issue's 10 minutes), then stops the recorder with
SIGINT and counts messages sent vs messages in the bag per topic (target: 0 lost). Prints the
write throughput, the recorder's CPU (psutil, % of one core) and, as baseline, the in-process
BagWriter throughput on the same message mix (ratio = load / writer capacity).

    python benchmarks/bench_bag_recorder.py --duration 60
"""
from __future__ import annotations

import argparse
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

RATES = {"/xsens/imu_frame": 240.0, "/shoes/left": 1000.0, "/shoes/right": 1000.0, "/joint_torques": 60.0}
TYPES = {"/xsens/imu_frame": "exo_msgs/msg/ImuFrame", "/shoes/left": "geometry_msgs/msg/WrenchStamped",
         "/shoes/right": "geometry_msgs/msg/WrenchStamped", "/joint_torques": "exo_msgs/msg/JointTorques"}


def make_messages():
    """One rclpy message per topic, realistic sizes."""
    from exo_msgs.msg import ImuFrame, JointTorques
    from geometry_msgs.msg import WrenchStamped
    from exo_estimation.convert import f64
    f = ImuFrame()
    f.sensor_names = [f"S{k}_imu" for k in range(17)]
    f.link_names = [f"S{k}" for k in range(17)]
    f.orientation = f64([0.0, 0.0, 0.0, 1.0] * 17)
    f.angular_velocity = f64([0.0] * 51)
    f.linear_acceleration = f64([0.0, 0.0, 9.81] * 17)
    jt = JointTorques()
    jt.joint_names = [f"jJoint{k:02d}_rotx" for k in range(48)]
    jt.torque = [0.1 * k for k in range(48)]
    jt.variance = [0.01] * 48
    jt.body_area = ["torso"] * 48
    jt.mode, jt.session = "sot", "WE"
    w = WrenchStamped()
    w.header.frame_id = "LeftFoot"
    w.wrench.force.z = 400.0
    return {"/xsens/imu_frame": f, "/shoes/left": w, "/shoes/right": w, "/joint_torques": jt}


def run_publisher(duration: float, depth: int) -> None:
    import rclpy
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    rclpy.init()
    node = rclpy.create_node("bench_publisher")
    msgs = make_messages()
    qos = QoSProfile(depth=depth, reliability=ReliabilityPolicy.RELIABLE)
    pubs = {t: node.create_publisher(type(m), t, qos) for t, m in msgs.items()}
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and not all(p.get_subscription_count() for p in pubs.values()):
        time.sleep(0.05)
    sent = {t: 0 for t in pubs}
    t0 = time.monotonic()
    end = t0 + duration
    while True:
        now = time.monotonic()
        if now >= end:
            break
        for t, rate in RATES.items():  # absolute schedule: catch up if late, never skip
            due = int((now - t0) * rate) + 1
            while sent[t] < due:
                m = msgs[t]
                m.header.stamp.sec, m.header.stamp.nanosec = divmod(time.time_ns(), 10**9)
                pubs[t].publish(m)
                sent[t] += 1
        time.sleep(max(0.0, 0.001 - (time.monotonic() - now)))
    elapsed = time.monotonic() - t0
    time.sleep(2.0)  # let reliable delivery finish
    print(json.dumps({"sent": sent, "elapsed": elapsed}), flush=True)
    node.destroy_node()
    rclpy.try_shutdown()


def baseline_writer(seconds: float = 2.0) -> tuple[float, float]:
    """(messages/s, MB/s) of BagWriter alone on the same message mix (no DDS)."""
    from rclpy.serialization import serialize_message

    from exo_bag.writer import BagWriter
    data = {t: serialize_message(m) for t, m in make_messages().items()}
    mix = [t for t, r in RATES.items() for _ in range(int(r // 60))]
    with tempfile.TemporaryDirectory() as tmp:
        w = BagWriter(Path(tmp) / "b")
        for t in TYPES:
            w.add_topic(t, TYPES[t])
        n = nbytes = 0
        t0 = time.perf_counter()
        while time.perf_counter() - t0 < seconds:
            for t in mix:
                w.write(t, time.time_ns(), data[t])
                n += 1
                nbytes += len(data[t])
        dt = time.perf_counter() - t0
        w.close()
    return n / dt, nbytes / dt / 1e6


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=600.0, help="seconds of publishing (default 600)")
    ap.add_argument("--bag", default="", help="bag directory (default: a temporary one, removed)")
    ap.add_argument("--keep", action="store_true", help="keep the bag")
    ap.add_argument("--queue-depth", type=int, default=10000, help="recorder queue_depth parameter")
    ap.add_argument("--pub-depth", type=int, default=100,
                    help="publishers' history depth (reliable KEEP_LAST): a recorder stall longer than "
                         "depth/rate loses messages at the publisher")
    args = ap.parse_args(argv)
    import psutil

    from exo_bag.reader import BagReader

    tmp = tempfile.mkdtemp(prefix="bench_bag_")
    bag = Path(args.bag) if args.bag else Path(tmp) / "bench"
    env = dict(os.environ)
    env.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    rec = subprocess.Popen([sys.executable, "-m", "exo_bag.nodes.bag_recorder", "--ros-args",
                            "-p", f"bag_path:={bag}", "-p", "topics:=[" + ",".join(RATES) + "]",
                            "-p", "discovery_period:=0.2", "-p", "subject:=bench",
                            "-p", f"queue_depth:={args.queue_depth}"],
                           env=env, stdout=open(Path(tmp) / "recorder.log", "w"), stderr=subprocess.STDOUT)
    pub = None
    try:
        proc = psutil.Process(rec.pid)
        pub = subprocess.Popen([sys.executable, __file__, "--publish", str(args.duration), str(args.pub_depth)], env=env,
                               stdout=subprocess.PIPE, text=True)
        proc.cpu_percent(None)
        t_start = time.monotonic()
        out, _ = pub.communicate(timeout=args.duration + 120)
        cpu_s = sum(proc.cpu_times()[:2])
        cpu = proc.cpu_percent(None)
        wall = time.monotonic() - t_start
        rss = proc.memory_info().rss / 1e6
        rec.send_signal(signal.SIGINT)
        rec.wait(60)
        result = json.loads(out.strip().splitlines()[-1])
        reader = BagReader(bag)
        size = sum(f.stat().st_size for f in bag.glob("*.mcap"))
        print(f"duration {result['elapsed']:.1f} s (publisher, reliable, depth {args.pub_depth}; "
              f"recorder queue_depth {args.queue_depth}), "
              f"recorder exit code {rec.returncode}")
        print(f"{'topic':<20}{'rate Hz':>9}{'sent':>10}{'in bag':>10}{'lost':>8}")
        lost_total = 0
        for t in RATES:
            sent, got = result["sent"][t], reader.counts.get(t, 0)
            lost_total += sent - got
            print(f"{t:<20}{RATES[t]:>9.0f}{sent:>10}{got:>10}{sent - got:>8}")
        n_bag = sum(reader.counts.values())
        print(f"lost in total: {lost_total}")
        print(f"bag: {size / 1e6:.1f} MB, write throughput {n_bag / result['elapsed']:.0f} msg/s, "
              f"{size / 1e6 / result['elapsed']:.2f} MB/s")
        print(f"recorder CPU: {cpu:.1f} % of one core over {wall:.0f} s ({cpu_s:.1f} s CPU), RSS {rss:.0f} MB")
        base_n, base_mb = baseline_writer()
        load = sum(RATES.values())
        print(f"baseline (BagWriter in-process, same mix): {base_n:.0f} msg/s, {base_mb:.1f} MB/s; "
              f"load/capacity ratio {load / base_n:.3f}")
    finally:
        for p in (pub, rec):
            if p is not None and p.poll() is None:
                p.kill()
                p.wait(5)
        if not args.keep and not args.bag:
            import shutil
            shutil.rmtree(tmp, ignore_errors=True)
    return 0 if lost_total == 0 else 1


if __name__ == "__main__":
    if len(sys.argv) > 2 and sys.argv[1] == "--publish":
        run_publisher(float(sys.argv[2]), int(sys.argv[3]))
        sys.exit(0)
    sys.exit(main())
