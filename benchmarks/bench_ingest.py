"""Benchmark: sustained Xsens MVN at 240 Hz (23 segments, types 02/21/22/23/24/25) plus both
ftShoes at 1 kHz through xsens_ingest, insole_ingest and human_state.

Run: python benchmarks/bench_ingest.py [--duration 60] [--rate 240] [--shoe-rate 1000]
     [--decimation 1] [--urdf F]

Starts the three nodes (console scripts) and the two fake senders as processes, counts the
messages on xsens/imu_frame, xsens/segments, human_state and shoes/wrenches (raw subscriptions,
no deserialization), and prints: achieved rates, dropped frames (sent - published), gaps, the
human_state time per frame (IK + joint rates + filter, from the node), the in-process IK time
per frame with the warm start against the cold-start baseline (ratio), and CPU use (psutil).
"""
from __future__ import annotations

import argparse
import os
import re
import signal
import socket
import subprocess
import sys
import threading
import time

import numpy as np
import psutil
from exo_runtime.domain import reserve_domain_id

DEFAULT_URDF = "exoSubject01"  # the project's default subject (exo_description)


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def exe(name: str) -> str:
    from exo_bringup.graph_tools.executables import find_executable, search_prefixes
    return str(find_executable("exo_estimation", name, search_prefixes()))


def ik_timing(urdf: str, rate: float, n: int = 480) -> tuple[float, float, float]:
    """(warm-start ms/frame, cold-start ms/frame, mean iterations warm) of SegmentIK in this process."""
    from exo_estimation.ingest import fake_mvn
    from exo_estimation.ingest.mvn_segments import SEGMENT_NAMES
    from exo_estimation.kinematics.ik import SegmentIK
    from exo_estimation.kinematics.state_tracker import HumanStateTracker
    from exo_estimation.model.human_model import HumanModel
    model = HumanModel.from_urdf(urdf)
    motion = list(fake_mvn.builtin_motion(model, rate, n / rate))
    frames = [fake_mvn.frame_from_model(model, q, v, a) for _, q, v, a in motion]
    tr = HumanStateTracker(model, SEGMENT_NAMES, rate)
    its, t0 = [], time.perf_counter()
    for (t, *_), f in zip(motion, frames):
        s = tr.update(t, f.position, f.orientation_xyzw, f.velocity[0], dict(zip(SEGMENT_NAMES, f.angular_velocity)))
        its.append(s.ik_iterations)
    warm = (time.perf_counter() - t0) / n * 1e3
    ik = SegmentIK(model)
    import pinocchio as pin
    q0 = pin.neutral(model.model)
    t0 = time.perf_counter()
    for f in frames[:n // 4]:
        ik.solve(f.position[0], f.orientation_xyzw, q0)
    cold = (time.perf_counter() - t0) / (n // 4) * 1e3
    return warm, cold, float(np.mean(its))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--duration", type=float, default=60.0)
    ap.add_argument("--rate", type=float, default=240.0)
    ap.add_argument("--shoe-rate", type=float, default=1000.0)
    ap.add_argument("--decimation", type=int, default=1, help="insole_ingest decimation (1 = publish at 1 kHz)")
    ap.add_argument("--urdf", default=DEFAULT_URDF)
    args = ap.parse_args(argv)

    load0 = " ".join(f"{x:.2f}" for x in os.getloadavg())
    warm, cold, its = ik_timing(args.urdf, args.rate)
    print(f"in-process human state per frame (warm start, IK+rates+filter): {warm:.3f} ms, {its:.2f} IK iterations; "
          f"cold-start IK baseline {cold:.3f} ms (ratio {cold / warm:.1f}x)")

    import rclpy
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from exo_msgs.msg import HumanState, ImuFrame, LinkWrenches, SegmentKinematics

    os.environ["ROS_DOMAIN_ID"] = str(reserve_domain_id())
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    mvn_port, shoe_port = free_port(), free_port()
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    procs = {}
    out = {}

    def start(name, argv):
        p = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env, start_new_session=True)
        procs[name] = p
        out[name] = []
        threading.Thread(target=lambda: [out[name].append(l.decode(errors="replace")) for l in p.stdout], daemon=True).start()
        return p

    start("xsens_ingest", [exe("xsens_ingest"), "--ros-args", "-p", f"port:={mvn_port}", "-p", f"mvn_rate_hz:={args.rate}"])
    start("insole_ingest", [exe("insole_ingest"), "--ros-args", "-p", f"port:={shoe_port}",
                            "-p", f"decimation:={args.decimation}"])
    start("human_state", [exe("human_state"), "--ros-args", "-p", f"urdf_path:={args.urdf}", "-p", f"rate_hz:={args.rate}"])

    rclpy.init()
    node = rclpy.create_node("bench_ingest")
    qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
    counts = {"xsens/imu_frame": 0, "xsens/segments": 0, "human_state": 0, "shoes/wrenches": 0}
    first, last = {}, {}

    def counter(topic):
        def cb(_msg):
            now = time.perf_counter()
            counts[topic] += 1
            first.setdefault(topic, now)
            last[topic] = now
        return cb

    for topic, typ in (("xsens/imu_frame", ImuFrame), ("xsens/segments", SegmentKinematics),
                       ("human_state", HumanState), ("shoes/wrenches", LinkWrenches)):
        node.create_subscription(typ, topic, counter(topic), qos, raw=True)
    stop = threading.Event()
    spinner = threading.Thread(target=lambda: [rclpy.spin_once(node, timeout_sec=0.05) for _ in iter(stop.is_set, True)],
                               daemon=True)
    spinner.start()
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and not (node.count_publishers("human_state") and node.count_publishers("shoes/wrenches")
                                               and node.count_subscribers("xsens/segments") >= 2):
        time.sleep(0.2)
    time.sleep(1.0)

    shoe_code = ("from exo_estimation.ingest.shoe_stream import FakeShoeSender as F; import sys; "
                 f"s=F(port={shoe_port}); n=s.stream_standing({args.shoe_rate}, {args.duration}); print('shoe sender sent', n)")
    t_start = time.perf_counter()
    start("mvn_sender", [exe("fake_mvn_sender"), "--port", str(mvn_port), "--rate", str(args.rate),
                         "--duration", str(args.duration), "--urdf", args.urdf])
    start("shoe_sender", [sys.executable, "-c", shoe_code])
    ps = {n: psutil.Process(p.pid) for n, p in procs.items()}
    for p in ps.values():
        p.cpu_percent(None)
    psutil.cpu_percent(None)
    cpu_samples = {n: [] for n in ps}
    sys_samples = []
    while procs["mvn_sender"].poll() is None or procs["shoe_sender"].poll() is None:
        time.sleep(1.0)
        for n, p in ps.items():
            try:
                cpu_samples[n].append(p.cpu_percent(None))
            except psutil.NoSuchProcess:
                pass
        sys_samples.append(psutil.cpu_percent(None))
    t_send = time.perf_counter() - t_start
    time.sleep(3.0)  # drain
    for n in ("xsens_ingest", "insole_ingest", "human_state"):
        procs[n].send_signal(signal.SIGINT)
    for p in procs.values():
        try:
            p.wait(timeout=15)
        except subprocess.TimeoutExpired:
            p.kill()
    stop.set()
    spinner.join(timeout=2)
    node.destroy_node()
    rclpy.try_shutdown()
    time.sleep(0.2)

    text = {n: "".join(v) for n, v in out.items()}
    sent = int(re.search(r"sent (\d+) frames", text["mvn_sender"]).group(1))
    shoes_sent = int(re.search(r"shoe sender sent (\d+)", text["shoe_sender"]).group(1))
    xi = re.search(r"xsens_ingest: (\d+) frames, (\d+) published, (\d+) parse errors, (\d+) gaps \((\d+) samples\)",
                   text["xsens_ingest"])
    hs = re.search(r"state time mean ([\d.]+) ms max ([\d.]+) ms", text["human_state"])
    hsn = re.search(r"human_state: (\d+) frames, (\d+) errors, (\d+) with gyros", text["human_state"])
    ins = re.search(r"insole_ingest: (\d+) samples, (\d+) published, (\d+) bad lines, (\d+) gaps", text["insole_ingest"])

    def rate(topic):
        return (counts[topic] - 1) / (last[topic] - first[topic]) if counts[topic] > 1 else 0.0

    print(f"\nROS domain {os.environ['ROS_DOMAIN_ID']}; load average before the run {load0}")
    print(f"duration {args.duration:g} s (sending took {t_send:.1f} s); Xsens {args.rate:g} Hz, shoes {args.shoe_rate:g} Hz, "
          f"insole decimation {args.decimation}")
    print(f"MVN frames sent {sent}; xsens_ingest assembled {xi.group(1) if xi else '?'}, gaps {xi.group(4) if xi else '?'} "
          f"({xi.group(5) if xi else '?'} samples), parse errors {xi.group(3) if xi else '?'}")
    for topic in counts:
        print(f"  {topic:18s} {counts[topic]:7d} msgs  {rate(topic):8.1f} Hz")
    if hsn:
        print(f"human_state published {hsn.group(1)} states ({hsn.group(2)} errors, {hsn.group(3)} with gyros); "
              f"dropped MVN frames (sent - human_state published): {sent - int(hsn.group(1))}")
    print(f"(this script's own subscribers, which may lag: sent - human_state received {sent - counts['human_state']}, "
          f"sent - xsens/segments received {sent - counts['xsens/segments']})")
    print(f"shoe samples sent {shoes_sent}; insole_ingest combined {ins.group(1) if ins else '?'}, published "
          f"{ins.group(2) if ins else '?'} (x4 topics), gaps {ins.group(4) if ins else '?'}; "
          f"dropped (sent - published): {shoes_sent - int(ins.group(2)) if ins else '?'} "
          f"(the count on shoes/wrenches above is this script's own subscriber, which may lag)")
    if hs:
        print(f"human_state time per frame (IK + rates + filter): mean {hs.group(1)} ms, max {hs.group(2)} ms")
    print("CPU (% of one core, mean over the run):")
    for n, v in cpu_samples.items():
        if v:
            print(f"  {n:14s} {np.mean(v):6.1f} %  (max {np.max(v):.0f} %)")
    print(f"  system total   {np.mean(sys_samples):6.1f} % of {psutil.cpu_count()} cores")
    return 0


if __name__ == "__main__":
    sys.exit(main())
