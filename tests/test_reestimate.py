"""`exo reestimate` on simulated bags: outputs, metadata, errors, foreign bags.

The live-equality test (same torques as the live estimator) is tests/test_reestimate_graph.py."""
from __future__ import annotations

import numpy as np
import pytest

from exo_bag.reader import BagReader
from exo_bag.reestimate import main, reestimate
from exo_bag.errors import BagExistsError
from reestimate_inputs import PARAMS, simulated_input

SECONDS = 2.0


@pytest.fixture(scope="module")
def sim_bag(tmp_path_factory):
    d = tmp_path_factory.mktemp("reest")
    n = simulated_input(d, SECONDS, seed=3)
    out = d / "out"
    summary = reestimate(d / "in", out, params_file=str(d / "p.yaml"), copy_inputs=True, progress_stream=None)
    return d, n, out, summary


def torques(bag) -> dict:
    rd = BagReader(bag)
    return {(m.decode().header.stamp.sec, m.decode().header.stamp.nanosec): np.array(m.decode().torque)
            for m in rd.messages(["joint_torques"])}


def test_outputs_and_metadata(sim_bag):
    d, n, out, s = sim_bag
    assert s["states"] == n and s["estimates"] == n and s["dropped"] == 0 and s["degraded"] == 0
    rd = BagReader(out)
    for topic in ("/joint_torques", "/joint_torques/joint_states", "/estimator/wrenches", "/effort",
                  "/human_state", "/joint_states"):
        assert rd.counts[topic] == n, topic
    assert rd.custom_data["subject"] == "sim3" and rd.custom_data["session"] == "NE"
    assert rd.custom_data["reestimate_mode"] == "sot" and rd.custom_data["reestimated_from"].endswith("in")
    tau = torques(out)
    stamps_in = {(m.decode().header.stamp.sec, m.decode().header.stamp.nanosec)
                 for m in BagReader(d / "in").messages(["xsens/segments"])}
    assert set(tau) == stamps_in  # one estimate per segments frame, stamped like it
    first = next(m.decode() for m in rd.messages(["joint_torques"]))
    assert first.session == "NE" and first.mode == "sot" and len(first.torque) == 48


def test_state_from_bag_reproduces_torques(sim_bag, tmp_path):
    """The written human_state is what drove the estimator: re-estimating from it is bit-equal."""
    d, n, out, _ = sim_bag
    s = reestimate(out, tmp_path / "again", state_from_bag=True, progress_stream=None)
    assert s["estimates"] == n
    a, b = torques(out), torques(tmp_path / "again")
    assert a.keys() == b.keys()
    assert max(np.max(np.abs(a[k] - b[k])) for k in a) <= 1e-9


def test_torques_close_to_simulation_truth(sim_bag):
    """Independent truth: the MuJoCo inverse-dynamics torques of the simulated subject (what
    sim_human publishes on sim/truth/joint_torques), regenerated for the bag's frames. After the
    filter start-up (20 frames) the estimate follows them: whole-body error norm < 40 % of the
    torque norm (measured 22 %, seed 0), right shoulder flexion RMS error < 1 N m (measured 0.12)."""
    from exo_sim_bridge.sim.noise import NoiseParams
    from exo_sim_bridge.sim.session import SessionConfig
    from exo_sim_bridge.sim.streamer import SimStreamer
    d, n, out, _ = sim_bag
    sim = SimStreamer(SessionConfig(rate=60.0, shoe_rate=60.0, seed=3, noise=NoiseParams()))
    truth = np.array([sim.next_sample().truth.tau for _ in range(n)])
    names = list(next(m.decode() for m in BagReader(out).messages(["joint_torques"])).joint_names)
    assert names == list(sim.subject.joint_names)
    est = np.array([v for _, v in sorted(torques(out).items())])
    e = est[20:] - truth[20:]
    assert np.linalg.norm(e, axis=1).mean() < 0.4 * np.linalg.norm(truth[20:], axis=1).mean()
    j = names.index("jRightShoulder_roty")
    assert np.sqrt(np.mean(e[:, j] ** 2)) < 1.0


def test_refuses_overwrite_and_names_missing_topic(sim_bag, tmp_path, capsys):
    d, n, out, _ = sim_bag
    with pytest.raises(BagExistsError):
        reestimate(d / "in", out, progress_stream=None)
    assert main([str(d / "in"), "--out", str(out), "--quiet"]) == 2
    assert "exists already" in capsys.readouterr().err
    from exo_bag.writer import BagWriter
    with BagWriter(tmp_path / "noseg", custom_data={"session": "NE"}) as w:
        w.add_topic("xsens/imu_frame", "exo_msgs/msg/ImuFrame")
    assert main([str(tmp_path / "noseg"), "--out", str(tmp_path / "o"), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "/xsens/segments" in err and "/human_state" in err
    assert not (tmp_path / "o").exists()


def test_foreign_sqlite3_bag(sim_bag, tmp_path, capsys):
    """A rosbags SQLite3 bag: segments + imu_frame + the shoes as two geometry_msgs/WrenchStamped
    (shoes/left, shoes/right, frame_id = foot) re-estimates to the same torques as the MCAP bag;
    one with only sensor_msgs/Imu + WrenchStamped (no segments): a clear error naming the topic."""
    from rclpy.serialization import serialize_message
    from rosbags.rosbag2 import StoragePlugin, Writer

    from exo_estimation import convert
    from exo_bag.typestore import exo_typestore
    d, n, out, _ = sim_bag
    ts = exo_typestore()
    rd = BagReader(d / "in")
    bag = tmp_path / "sqlite"
    with Writer(bag, version=9, storage_plugin=StoragePlugin.SQLITE3) as w:
        c = {t: w.add_connection(t, typ, typestore=ts) for t, typ in (
            ("/xsens/imu_frame", "exo_msgs/msg/ImuFrame"), ("/xsens/segments", "exo_msgs/msg/SegmentKinematics"),
            ("/shoes/left", "geometry_msgs/msg/WrenchStamped"), ("/shoes/right", "geometry_msgs/msg/WrenchStamped"))}
        for m in rd.messages():
            if m.topic == "/shoes/wrenches":
                lw = m.decode()
                t = lw.header.stamp.sec + lw.header.stamp.nanosec * 1e-9
                for link, wr, _ in zip(*convert.link_wrench_arrays_from_msg(lw)):
                    side = "/shoes/left" if link == "LeftFoot" else "/shoes/right"
                    w.write(c[side], m.timestamp, serialize_message(convert.wrench_stamped_to_msg(wr, link, t)))
            else:
                w.write(c[m.topic], m.timestamp, m.data)
    (tmp_path / "p.yaml").write_text(PARAMS)
    s = reestimate(bag, tmp_path / "sq_out", params_file=str(tmp_path / "p.yaml"), session="NE", progress_stream=None)
    assert s["estimates"] == n
    a, b = torques(out), torques(tmp_path / "sq_out")
    assert a.keys() == b.keys() and max(np.max(np.abs(a[k] - b[k])) for k in a) <= 1e-9
    imu_only = tmp_path / "imu_only"
    with Writer(imu_only, version=9, storage_plugin=StoragePlugin.SQLITE3) as w:
        ci = w.add_connection("/xsens/imu", "sensor_msgs/msg/Imu", typestore=ts)
        cw = w.add_connection("/shoes/left", "geometry_msgs/msg/WrenchStamped", typestore=ts)
        w.write(ci, 10**9, ts.serialize_cdr(ts.types["sensor_msgs/msg/Imu"](
            **_imu_fields(ts)), "sensor_msgs/msg/Imu"))
        w.write(cw, 10**9, serialize_message(convert.wrench_stamped_to_msg(np.zeros(6), "LeftFoot", 1.0)))
    assert main([str(imu_only), "--out", str(tmp_path / "o2"), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "/xsens/segments" in err and "joint state cannot be computed" in err


def _imu_fields(ts):
    T = ts.types
    Time, Header = T["builtin_interfaces/msg/Time"], T["std_msgs/msg/Header"]
    V, Q = T["geometry_msgs/msg/Vector3"], T["geometry_msgs/msg/Quaternion"]
    z = np.zeros(9)
    return dict(header=Header(stamp=Time(sec=1, nanosec=0), frame_id="Pelvis"), orientation=Q(x=0.0, y=0.0, z=0.0, w=1.0),
                orientation_covariance=z, angular_velocity=V(x=0.0, y=0.0, z=0.0), angular_velocity_covariance=z,
                linear_acceleration=V(x=0.0, y=0.0, z=9.81), linear_acceleration_covariance=z)


def test_parameter_file_is_the_nodes_schema(sim_bag, tmp_path, capsys):
    """--params takes the nodes' own parameter names (one schema with the live nodes): a covariance
    given there changes the estimate; a misspelt name is refused naming it (never ignored)."""
    d, n, out, _ = sim_bag
    p = tmp_path / "cov.yaml"
    p.write_text(PARAMS + "torque_estimator:\n  ros__parameters:\n    accelerometer_cov: 1.0\n"
                 "    payload_masses: [0.66]\n")
    s = reestimate(d / "in", tmp_path / "cov", params_file=str(p), progress_stream=None)
    assert s["estimates"] == n
    a, b = torques(out), torques(tmp_path / "cov")
    assert max(np.max(np.abs(a[k] - b[k])) for k in a) > 1e-3
    bad = tmp_path / "bad.yaml"
    bad.write_text("torque_estimator:\n  ros__parameters:\n    acelerometer_cov: 1.0\n")
    assert main([str(d / "in"), "--out", str(tmp_path / "o"), "--params", str(bad), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "acelerometer_cov" in err and "accelerometer_cov" in err
    bad.write_text("human_state:\n  ros__parameters:\n    rate_hz: -5.0\n")
    assert main([str(d / "in"), "--out", str(tmp_path / "o"), "--params", str(bad), "--quiet"]) == 2
    assert "rate_hz" in capsys.readouterr().err


def test_we_session_with_paexo_forces(sim_bag, tmp_path, capsys):
    """Session WE: paexo/forces joins the synchronization (session from the bag's messages when the
    metadata has none); without it, --session WE is refused naming the topic."""
    from exo_bag.typestore import bag_kit, serialize
    from exo_bag.writer import BagWriter
    from exo_estimation import convert
    kit = bag_kit()
    d, n, out, _ = sim_bag
    assert main([str(d / "in"), "--out", str(tmp_path / "x"), "--session", "WE", "--quiet"]) == 2
    assert "/paexo/forces" in capsys.readouterr().err
    we = tmp_path / "we"
    rd = BagReader(d / "in")
    with BagWriter(we, custom_data={"subject": "sim3"}) as w:
        for t, typ in rd.topics.items():
            w.add_topic(t, typ)
        w.add_topic("paexo/forces", "exo_msgs/msg/PaexoForces")
        w.add_topic("game/status", "exo_msgs/msg/GameStatus")
        status = serialize(kit.T("exo_msgs/msg/GameStatus")(header=kit.header(0.0), game="overhead", session="WE",
                                                             block=2, trial=0, phase=0, result=0, target_id=0,
                                                             trial_time=0.0))
        w.write("game/status", 1000 * 10**9, status)
        for m in rd.messages():
            w.write(m.topic, m.timestamp, m.data)
            if m.topic == "/xsens/segments":
                seg = m.decode()
                t = seg.header.stamp.sec + seg.header.stamp.nanosec * 1e-9
                wr = convert.link_wrenches_to_msg(
                    {"RightUpperArm": [0.0, 0.0, 20.0, 0, 0, 0], "LeftUpperArm": [0.0, 0.0, 20.0, 0, 0, 0],
                     "Pelvis": [0.0, 0.0, -40.0, 0, 0, 0]}, "paexo", t, frame="world", kit=kit)
                px = kit.T("exo_msgs/msg/PaexoForces")(
                    header=kit.header(t), f_rsrf=20.0, f_rslf=20.0, f_rhf=40.0, beta_right=1.5, beta_left=1.5,
                    u_prime_right=np.zeros(3), u_prime_left=np.zeros(3), clamped=False, support_level=1.0, wrenches=wr)
                w.write("/paexo/forces", m.timestamp, serialize(px))
    s = reestimate(we, tmp_path / "we_out", params_file=str(d / "p.yaml"), progress_stream=None)
    assert s["session"] == "WE" and s["estimates"] == n and s["degraded"] == 0
    first = next(m.decode() for m in BagReader(tmp_path / "we_out").messages(["joint_torques"]))
    assert first.session == "WE"
    copied = [m for m in BagReader(tmp_path / "we_out").messages(["game/status"])]
    assert [(m.timestamp, m.data) for m in copied] == [(1000 * 10**9, status)]  # copied for exo analyze
    a, b = torques(out), torques(tmp_path / "we_out")
    assert max(np.max(np.abs(a[k] - b[k])) for k in a) > 1e-6  # the PAEXO wrenches were used


def _messages(bag):
    return [(m.topic, m.timestamp, bytes(m.data)) for m in BagReader(bag).messages()]


def test_parallel_jobs_bit_equal_to_sequential(sim_bag, tmp_path):
    """--jobs 2 (two worker processes, small chunks so that both solve frames and they finish out
    of order) writes the bag of --jobs 1 byte for byte, in the same order."""
    d, n, out, _ = sim_bag
    a, b = tmp_path / "j1", tmp_path / "j2"
    sa = reestimate(d / "in", a, params_file=str(d / "p.yaml"), progress_stream=None, jobs=1, chunk=8)
    sb = reestimate(d / "in", b, params_file=str(d / "p.yaml"), progress_stream=None, jobs=2, chunk=8)
    assert sa["estimates"] == sb["estimates"] == n
    A, B = _messages(a), _messages(b)
    assert len(A) == 6 * n and A == B
    assert not list(tmp_path.glob(".*"))  # no temporary directory left


def test_interrupt_stops_workers_and_names_partial_bag(sim_bag, tmp_path, monkeypatch, capsys):
    """Ctrl-C in the middle: the workers are stopped, ``out`` is not created, the partial bag is
    closed (readable, its messages a prefix of the full run's) under ``out.partial`` and stderr says so."""
    from exo_bag import estimation_pipeline as ep
    d, n, out, _ = sim_bag
    calls = {"n": 0}
    orig = ep.EstimatorPipeline.on_group

    def on_group(self, name, raw):
        calls["n"] += 1
        if calls["n"] == n // 2:
            raise KeyboardInterrupt
        return orig(self, name, raw)

    monkeypatch.setattr(ep.EstimatorPipeline, "on_group", on_group)
    o = tmp_path / "o"
    with pytest.raises(KeyboardInterrupt):
        reestimate(d / "in", o, params_file=str(d / "p.yaml"), progress_stream=None, jobs=2, chunk=4)
    assert not o.exists()
    part = tmp_path / "o.partial"
    err = capsys.readouterr().err
    assert "partial bag" in err and str(part) in err
    got = _messages(part)
    assert 0 < len(got) < 6 * n
    full = {m for m in _messages(out)}
    assert all(m in full for m in got)
    with pytest.raises(BagExistsError):  # a second run refuses to mix with the partial one
        reestimate(d / "in", o, params_file=str(d / "p.yaml"), progress_stream=None)


def test_bag_of_the_former_nested_messages_reestimates_the_same(sim_bag, tmp_path):
    """A bag recorded before the messages were flattened (ImuFrame of 17 sensor_msgs/Imu,
    SegmentKinematics of Pose/Twist/Accel lists, LinkWrenches of LinkWrench), with those
    definitions stored in it: read with its own definitions, re-estimated to the same torques."""
    from rosbags.rosbag2 import StoragePlugin, Writer
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    from exo_estimation import convert
    from exo_estimation.former_messages import FORMER_DEFINITIONS

    d, n, out, _ = sim_bag
    store = get_typestore(Stores.ROS2_JAZZY)
    for name, text in FORMER_DEFINITIONS.items():
        store.register(get_types_from_msg(text, name))
    T = store.types
    V3, P, Q = T["geometry_msgs/msg/Vector3"], T["geometry_msgs/msg/Point"], T["geometry_msgs/msg/Quaternion"]
    z9 = np.zeros(9)

    def header(msg):
        return T["std_msgs/msg/Header"](stamp=T["builtin_interfaces/msg/Time"](sec=msg.header.stamp.sec,
                                                                             nanosec=msg.header.stamp.nanosec),
                                        frame_id=msg.header.frame_id)

    def old_msg(topic, msg):
        h = header(msg)
        if topic == "/xsens/imu_frame":
            _, f = convert.imu_frame_from_msg(msg)
            imus = [T["sensor_msgs/msg/Imu"](header=h, orientation=Q(*q), orientation_covariance=z9,
                                             angular_velocity=V3(*w), angular_velocity_covariance=z9,
                                             linear_acceleration=V3(*a), linear_acceleration_covariance=z9)
                    for q, w, a in zip(f.orientation_xyzw, f.angular_velocity, f.proper_acceleration)]
            return T["exo_msgs/msg/ImuFrame"](header=h, sample_counter=f.sample_counter,
                                              sensor_names=list(f.sensor_names), link_names=list(f.link_names), imus=imus)
        if topic == "/xsens/segments":
            s = convert.segment_kinematics_from_msg(msg)
            return T["exo_msgs/msg/SegmentKinematics"](
                header=h, sample_counter=s["sample_counter"], segment_names=list(s["names"]),
                poses=[T["geometry_msgs/msg/Pose"](position=P(*p), orientation=Q(*q))
                       for p, q in zip(s["position"], s["orientation_xyzw"])],
                twists=[T["geometry_msgs/msg/Twist"](linear=V3(*v), angular=V3(*w))
                        for v, w in zip(s["velocity"], s["angular_velocity"])],
                accelerations=[T["geometry_msgs/msg/Accel"](linear=V3(*v), angular=V3(*w))
                               for v, w in zip(s["acceleration"], s["angular_acceleration"])],
                center_of_mass=P(*s["com"]))
        names, W, frames = convert.link_wrench_arrays_from_msg(msg)
        lw = [T["exo_msgs/msg/LinkWrench"](link_name=nm, frame=fr, application_point=P(0.0, 0.0, 0.0),
                                           wrench=T["geometry_msgs/msg/Wrench"](force=V3(*w[:3]), torque=V3(*w[3:])),
                                           covariance=np.zeros(36)) for nm, w, fr in zip(names, W, frames)]
        return T["exo_msgs/msg/LinkWrenches"](header=h, source=msg.source, wrenches=lw)

    bag = tmp_path / "old"
    types = {"/xsens/imu_frame": "exo_msgs/msg/ImuFrame", "/xsens/segments": "exo_msgs/msg/SegmentKinematics",
             "/shoes/wrenches": "exo_msgs/msg/LinkWrenches"}
    with Writer(bag, version=8, storage_plugin=StoragePlugin.MCAP) as w:
        conns = {t: w.add_connection(t, typ, typestore=store) for t, typ in types.items()}
        for m in BagReader(d / "in").messages(list(types)):
            w.write(conns[m.topic], m.timestamp, store.serialize_cdr(old_msg(m.topic, m.decode()), types[m.topic]))
    rd = BagReader(bag)
    first = next(iter(rd.messages(["/xsens/imu_frame"]))).decode()
    assert hasattr(first, "imus") and len(first.imus) == 17  # really the former layout, decoded by its definition
    s = reestimate(bag, tmp_path / "old_out", params_file=str(d / "p.yaml"), session="NE", progress_stream=None)
    assert s["estimates"] == n and s["dropped"] == 0
    a, b = torques(out), torques(tmp_path / "old_out")
    assert a.keys() == b.keys() and max(np.max(np.abs(a[k] - b[k])) for k in a) <= 1e-9


def _suit_only(d, tmp_path):
    """The simulated bag without its shoes, and the parameters of a suit-only session."""
    from exo_bag.writer import BagWriter
    bag = tmp_path / "suit_only"
    rd = BagReader(d / "in")
    with BagWriter(bag, custom_data={"subject": "sim3", "session": "NE"}) as w:
        for t, typ in rd.topics.items():
            if t != "/shoes/wrenches":
                w.add_topic(t, typ)
        for m in rd.messages(["/xsens/imu_frame", "/xsens/segments"]):
            w.write(m.topic, m.timestamp, m.data)
    p = tmp_path / "suit.yaml"
    p.write_text(PARAMS + "torque_estimator:\n  ros__parameters:\n    ground_contacts: estimated\n"
                 "    unknown_wrench_links: []\n")
    return bag, p


def test_suit_only_session_without_shoes(sim_bag, tmp_path):
    """A bag without any shoe topic re-estimates with ground_contacts: estimated (the feet from the
    centroidal equations); without that setting the error says what to set."""
    d, n, out, _ = sim_bag
    bag, p = _suit_only(d, tmp_path)
    with pytest.raises(Exception, match="ground_contacts: estimated"):
        reestimate(bag, tmp_path / "x", params_file=str(d / "p.yaml"), progress_stream=None)
    s = reestimate(bag, tmp_path / "suit_out", params_file=str(p), progress_stream=None)
    assert s["estimates"] == n and s["dropped"] == 0
    rd2 = BagReader(tmp_path / "suit_out")
    assert rd2.custom_data["ground_contacts"] == "estimated"
    tau = torques(tmp_path / "suit_out")
    assert all(np.all(np.isfinite(v)) for v in tau.values())
    a = torques(out)
    j = list(next(m.decode() for m in rd2.messages(["joint_torques"])).joint_names).index("jRightShoulder_roty")
    # the right arm does not depend on the feet: its torques stay close to the shoes' estimate
    # (the left hand's 15 N on the screen is now ignored: unknown_wrench_links [])
    assert max(abs(a[k][j] - tau[k][j]) for k in a) < 1.0


def test_detected_contacts_any_jobs_same_as_the_estimator_in_order(sim_bag, tmp_path, monkeypatch):
    """Contacts detected from the feet's motion (no recorded flags) are detected in frame order
    before the frames are solved, so --jobs 2 writes the bag of --jobs 1 byte for byte; and the
    torques are those of the estimator solving the same frames one by one with its own detector
    (the live node's path), bit for bit."""
    from exo_estimation import convert
    from exo_estimation.estimation import ground_contact
    from exo_estimation.estimation.estimator_core import TorqueEstimatorCore, TorqueEstimatorParams
    from exo_estimation.estimation.params import EstimatorParams
    from exo_runtime.parameters import from_ros_yaml

    d, n, _, _ = sim_bag
    bag, p = _suit_only(d, tmp_path)
    a, b = tmp_path / "j1", tmp_path / "j2"
    sa = reestimate(bag, a, params_file=str(p), progress_stream=None, jobs=1, chunk=8)
    sb = reestimate(bag, b, params_file=str(p), progress_stream=None, jobs=2, chunk=8)
    assert sa["estimates"] == sb["estimates"] == n
    assert sb["jobs"] == 2  # solved in two worker processes (it was forced to 1 before)
    A, B = _messages(a), _messages(b)
    assert len(A) == 6 * n and A == B
    # the node's path: the estimator's own detector, frame by frame in stamp order
    te, ep = from_ros_yaml(str(p), "torque_estimator", TorqueEstimatorParams, EstimatorParams)
    core = TorqueEstimatorCore(te, ep)
    flags = []
    orig = ground_contact.ContactDetector.update
    monkeypatch.setattr(ground_contact.ContactDetector, "update",
                        lambda self, t, soles: flags.append(orig(self, t, soles)) or flags[-1])
    rd = BagReader(a)
    states = [m.decode() for m in rd.messages(["/human_state"])]
    imus = {(m.decode().header.stamp.sec, m.decode().header.stamp.nanosec): m.decode()
            for m in BagReader(bag).messages(["/xsens/imu_frame"])}
    mine = torques(a)
    worst = 0.0
    for st in states:
        key = (st.header.stamp.sec, st.header.stamp.nanosec)
        r = core.est.estimate(convert.estimator_frame_from_msgs(st, imus[key]), want_var=core.want_var)
        worst = max(worst, float(np.max(np.abs(r.tau - mine[key]))))
    assert len(flags) == n and any(all(f) for f in flags)  # the detector ran on every frame: feet down
    assert worst == 0.0, worst


def test_summary_line_names_the_missing_groups():
    """The closing line says which groups degraded frames went without, in words (it printed the
    counts' dict repr, with a stray space when there were none)."""
    from exo_bag.reestimate import _missing_text

    assert _missing_text({}) == ""
    assert _missing_text({"shoes": 2, "imu": 1}) == ": missing imu 1, shoes 2"
