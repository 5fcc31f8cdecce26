"""A simulated overhead session written straight into a rosbag2 bag (no DDS), for tests and benchmarks.

The bag holds what sim_human publishes in direct mode (``xsens/imu_frame``, ``xsens/segments``,
``shoes/wrenches``), so ``exo reestimate`` and the analysis can be exercised on long sessions
without running the graph.
"""
from __future__ import annotations


def write_simulated_bag(path, seconds: float, *, rate: float = 60.0, seed: int = 0, t0: float = 1000.0,
                        repeat_after: float = 0.0, session: str = "NE", progress=None) -> int:
    """A bag of the simulated subject (``sim.streamer``, as sim_human in direct mode publishes it:
    ``xsens/imu_frame``, ``xsens/segments``, ``shoes/wrenches``, ``sim/truth/joint_torques``),
    stamps ``t0 + k / rate``, logged at the stamp. ``repeat_after`` > 0: simulate that many seconds
    once and repeat the block with shifted stamps and sample counters (long benchmark bags).
    Returns the number of frames. For tests and benchmarks."""
    from exo_estimation.ingest.imu_from_mvn import ImuFrameData
    from exo_bag.typestore import bag_kit, serialize
    from exo_estimation import convert
    from exo_sim_bridge.sim.noise import NoiseParams
    from exo_sim_bridge.sim.session import SessionConfig
    from exo_sim_bridge.sim.streamer import SimStreamer, mvn_frame
    from exo_sim_bridge.sim.truth import FEET

    from exo_bag.writer import BagWriter

    sim = SimStreamer(SessionConfig(rate=rate, shoe_rate=rate, seed=seed, noise=NoiseParams()))
    s = sim.subject
    n = int(round(seconds * rate))
    block = int(round(repeat_after * rate)) if repeat_after > 0 else n
    samples = []
    with BagWriter(path, custom_data={"subject": f"sim{seed}", "session": session, "profile": "simulated",
                                      "recorder": "exo_sim_bridge.sim.bag_export.write_simulated_bag"}) as w:
        for topic, typ in (("xsens/imu_frame", "exo_msgs/msg/ImuFrame"), ("xsens/segments", "exo_msgs/msg/SegmentKinematics"),
                           ("shoes/wrenches", "exo_msgs/msg/LinkWrenches")):
            w.add_topic(topic, typ)
        for k in range(n):
            if k < block:
                smp = sim.next_sample()
                feet = smp.foot_wrenches_measured(s.shoe_sensors)
                mvn = mvn_frame(smp, s)
                samples.append((smp, mvn, {f: feet[i] for i, f in enumerate(FEET)}))
            smp, mvn, feet = samples[k % block]
            t = t0 + k / rate
            ts = int(round(t * 1e9))
            mvn.sample_counter = k
            data = ImuFrameData(k, s.imu_names, s.imu_links, smp.imu_quat_xyzw, smp.imu_gyro, smp.imu_acc)
            kit = bag_kit()
            w.write("/xsens/imu_frame", ts, serialize(convert.imu_frame_to_msg(data, t, kit)))
            w.write("/xsens/segments", ts, serialize(convert.segment_kinematics_to_msg(mvn, t, kit)))
            w.write("/shoes/wrenches", ts, serialize(convert.link_wrenches_to_msg(feet, "shoes", t, kit=kit)))
            if progress and k % 600 == 0:
                progress(k, n)
    return n
