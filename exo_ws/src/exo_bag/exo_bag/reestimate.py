"""`exo reestimate BAG --out BAG2`: human_state + the torque estimator over a bag, without DDS.

Reads BAG (MCAP or SQLite3, ``exo_bag.reader``) in storage order and drives the nodes' own logic
(``exo_bag.estimation_pipeline``: the human_state and torque_estimator cores, the nodes' own
objects, with the nodes' parameter schemas, synchronization by stamp and message conversions)
message by message:

- ``xsens/segments`` (+ ``xsens/imu_frame`` gyros) -> ``human_state``, ``joint_states``
  (recomputed; ``--state-from-bag`` uses the bag's recorded ``human_state`` instead);
- ``human_state`` + ``xsens/imu_frame`` + ``shoes/wrenches`` (+ ``paexo/forces`` in session WE)
  -> ``joint_torques``, ``joint_torques/joint_states``, ``estimator/wrenches``, ``effort``.

Writes a new MCAP bag (``exo_bag.writer``; refused if it exists) with those topics, a copy of
``game/status``, ``game/target`` and the ``sim/truth/*`` topics when present (``--copy-inputs``:
the sensor topics too, so BAG2 re-estimates by itself), and the session
metadata of BAG (custom_data, plus ``reestimated_from``, ``reestimate_mode``, ``session``), so
``exo analyze BAG2`` works. Every output message is logged at the bag time of the input
message that completed it, in the order of the sequential run. Progress (frames, %, frames/s) on stderr.

Parallel (``--jobs N``, default the number of cores): the estimator's frames are independent given
their synchronized inputs, so they are solved in chunks by ``N`` worker processes
(multiprocessing 'forkserver', one Estimator each, built once; a chunk is one
`Estimator.estimate_batch` call) (``EstimatorDispatcher``, ``estimator_workers``); human_state is
sequential (warm-started IK, causal filters) and runs in a process of its own
(``state_stage.HumanStateStage``), fed with the suit's messages in storage order while this
process reads, synchronizes and writes; ``--jobs 1``: everything in this process. Ground contacts
detected from the feet's motion (``ground_contacts: estimated`` without recorded flags) are
sequential too: detected here as each frame is released (`EstimatorPipeline`), so they do not
limit ``--jobs`` either. The bag's
messages are handled as events in storage order, each suit message's event waiting for its states,
so the synchronization sees exactly the sequential run's sequence, and the results are written in
stamp order: the output bag is byte-identical for every N (test_reestimate.py). The bag is written
under a temporary name and renamed at the end; Ctrl-C / SIGTERM (to this process or to its
whole process group, as `timeout` or a job scheduler send it) stops the workers and the
human_state process, closes the bag (readable) and leaves it as ``OUT.partial``, said on stderr
(exit code 130). A worker or the human_state process killed from outside (the OOM killer) is named
and stops the run the same way (exit code 2; tests/test_reestimate_signals.py).

Options: ``--params FILE`` (standard ROS 2 parameter YAML with ``human_state:`` and
``torque_estimator:`` sections, the nodes' parameter names: ``HumanStateParams``,
``TorqueEstimatorParams`` + ``EstimatorParams``; an unknown name is an error; absent = the
nodes' defaults), ``--mode sot|task2``,
``--session NE|WE`` (default: the bag's ``session`` metadata, else the recorded
``joint_torques`` / ``game/status`` session, else WE if ``paexo/forces`` is in the bag, else NE),
``--urdf`` (both models), ``--greedy-sync`` (the live node's first-arrived rule, see
estimation_pipeline), ``--jobs N``.

Foreign bags (another writer, e.g. rosbags' SQLite3 storage) are read the same way, with the
topics ``exo bag info`` calls decodable (with this environment's definitions; the others are named
on stderr and not used); the
estimator needs the joint state, so a bag with neither ``xsens/segments`` nor ``human_state``
(e.g. only ``sensor_msgs/Imu`` + ``geometry_msgs/WrenchStamped``) stops with an error naming the
missing topic; ``shoes/left`` + ``shoes/right`` (geometry_msgs/WrenchStamped, frame_id = foot
link, as insole_ingest publishes them) stand in for a missing ``shoes/wrenches``.
"""
from __future__ import annotations

import argparse
import os
import signal
import sys
import time
from pathlib import Path

from collections import deque

from .errors import BagError
from .estimation_pipeline import EstimatorPipeline, Names, ReestimateError, StateOut, group_item, suit_item
from .estimator_workers import EstimatorDispatcher
from .frame_messages import StateMessages
from .state_stage import HumanStateStage

_HS_BACKLOG = 512  # suit messages in flight to the human_state process at most (then this process waits)

COPIED_TOPICS = ("game/status", "game/target", "sim/truth/joint_torques", "sim/truth/wrenches")
OUT_TYPES = {
    "human_state": "exo_msgs/msg/HumanState", "joint_states": "sensor_msgs/msg/JointState",
    "torques_topic": "exo_msgs/msg/JointTorques", "torque_states_topic": "sensor_msgs/msg/JointState",
    "wrenches_topic": "exo_msgs/msg/LinkWrenches", "effort_topic": "exo_msgs/msg/EffortSummary",
}


def _n(topic: str) -> str:
    return topic if topic.startswith("/") else "/" + topic


def usable_topics(reader, stream=None) -> tuple[set[str], set[str]]:
    """(the topics ``exo bag info`` calls decodable, the subset whose definition is this
    environment's). The estimation reads every decodable topic (decoded with the bag's own
    definitions, read by exo_estimation.convert, which also reads the former nested layouts);
    only the second set can be copied into the output as raw CDR under this environment's
    definitions. The rest is named on ``stream`` (default stderr) with the reason."""
    stream = sys.stderr if stream is None else stream
    decodable, same = set(), set()
    for topic, st in sorted(reader.statuses().items()):
        if st.decodable:
            decodable.add(topic)
            if st.replayable:
                same.add(topic)
        else:
            print(f"reestimate: not used: {topic} ({st.msgtype or 'no type'}, {reader.counts.get(topic, 0)} "
                  f"messages): {st.reason}", file=stream)
    return decodable, same


def bag_session(reader, paexo_topic: str = "/paexo/forces") -> str:
    """Session of a bag: metadata, then the recorded joint_torques / game/status, then paexo presence."""
    s = reader.custom_data.get("session", "")
    if s in ("NE", "WE"):
        return s
    for topic in ("/joint_torques", "/game/status"):
        if topic in reader.topics:
            for m in reader.messages([topic]):
                try:
                    s = str(m.decode().session)
                except (BagError, AttributeError):
                    break
                if s in ("NE", "WE"):
                    return s
                break
    return "WE" if _n(paexo_topic) in reader.topics else "NE"


class _ShoePairs:
    """shoes/left + shoes/right WrenchStamped of equal stamp -> LinkWrenches (link frame)."""

    def __init__(self):
        self.open: dict[float, dict] = {}

    def push(self, m):
        import numpy as np

        from exo_estimation import convert

        t = convert.stamp_from_msg(m.header.stamp)
        d = self.open.setdefault(t, {})
        d[m.header.frame_id or ("LeftFoot" if not d else "RightFoot")] = np.array(
            [m.wrench.force.x, m.wrench.force.y, m.wrench.force.z, m.wrench.torque.x, m.wrench.torque.y, m.wrench.torque.z])
        if len(d) < 2:
            return None
        del self.open[t]
        for old in [k for k in self.open if k < t]:
            del self.open[old]
        from .typestore import bag_kit

        return convert.link_wrenches_to_msg(dict(sorted(d.items())), "shoes", t, kit=bag_kit())


class _Progress:
    def __init__(self, total: int, stream=sys.stderr, period: float = 0.5):
        self.total, self.stream, self.period = max(total, 0), stream, period
        self.t0 = self.last = time.monotonic()
        self.done = 0

    def step(self, n: int = 1) -> None:
        self.done += n
        now = time.monotonic()
        if now - self.last >= self.period:
            self.last = now
            self.show(now)

    def show(self, now: float | None = None, end: str = "\r") -> None:
        now = time.monotonic() if now is None else now
        rate = self.done / max(now - self.t0, 1e-9)
        pct = f"{100.0 * self.done / self.total:5.1f} %" if self.total else "  ?  %"
        print(f"reestimate: {self.done}/{self.total} frames {pct}, {rate:.0f} frames/s", end=end,
              file=self.stream, flush=True)


def reestimate(bag, out, *, params_file: str | None = None, mode: str | None = None, session: str | None = None,
               urdf: str | None = None, state_from_bag: bool = False, complete: bool = True,
               copy_inputs: bool = False, progress_stream=sys.stderr, jobs: int = 1,
               chunk: int = 48) -> dict:
    """Re-estimate ``bag`` into the new bag ``out``; returns a summary dict (counts, rates).

    ``jobs`` > 1: the estimator stage runs in ``jobs`` worker processes (``EstimatorDispatcher``)
    and human_state in a process of its own (``HumanStateStage``); reading, synchronization and
    writing stay here; results written in stamp order, bytes equal to ``jobs=1``. ``chunk``:
    frames per estimator task (one `Estimator.estimate_batch` call). The bag is written under a temporary name next to ``out`` and renamed
    at the end; on Ctrl-C / an error the workers are stopped, the partial bag is closed (readable)
    and left as ``<out>.partial`` (said on stderr), ``out`` is not created."""
    from .reader import BagReader
    from .writer import BagWriter

    out = Path(out)
    if out.exists():
        from .errors import BagExistsError
        raise BagExistsError(f"output bag {out} exists already, not overwriting", out)
    if jobs > 1:
        from .estimator_workers import start_forkserver
        start_forkserver()  # the workers' server loads while this process opens the bag
    from exo_estimation.estimation.estimator_core import TorqueEstimatorParams
    from exo_estimation.estimation.params import EstimatorParams
    from exo_estimation.kinematics.state_assembler import HumanStateParams
    from exo_runtime.parameters import ParameterError, from_ros_yaml, read_ros_yaml

    reader = BagReader(bag)
    try:
        hs_params = from_ros_yaml(params_file, "human_state", HumanStateParams)
        te_params, est_params = from_ros_yaml(params_file, "torque_estimator", TorqueEstimatorParams, EstimatorParams)
    except ParameterError as exc:
        raise ReestimateError(f"--params: {exc}", params_file) from None
    te_session_given = params_file is not None and "session" in read_ros_yaml(params_file, "torque_estimator")
    if urdf:
        hs_params, te_params = hs_params.replace(urdf_path=urdf), te_params.replace(urdf_path=urdf)
    seg_t = _n(hs_params.segments_topic)
    imu_hs_t = _n(hs_params.imu_topic)
    state_t = _n(te_params.state_topic)
    imu_t = _n(te_params.imu_topic)
    shoes_t = _n(te_params.shoes_topic)
    paexo_t = _n(te_params.exo_topic)
    contacts_t = _n(te_params.foot_contacts_topic) if te_params.foot_contacts_topic else "/"
    have, copyable = usable_topics(reader)
    if not state_from_bag and seg_t not in have:
        if state_t in have:
            raise ReestimateError(f"bag {bag} has no {seg_t} (exo_msgs/SegmentKinematics) to recompute the human "
                                  f"state; it has {state_t}: use --state-from-bag", bag)
        raise ReestimateError(f"bag {bag} has no {seg_t} (exo_msgs/SegmentKinematics) nor {state_t} "
                              f"(exo_msgs/HumanState): the joint state cannot be computed; topics: {sorted(have)}", bag)
    if state_from_bag and state_t not in have:
        raise ReestimateError(f"bag {bag} has no {state_t} (exo_msgs/HumanState) for --state-from-bag", bag)
    if contacts_t != "/" and contacts_t not in have:
        print(f"reestimate: note: no {contacts_t} in the bag: the feet in contact are detected from their motion",
              file=sys.stderr)
        te_params, contacts_t = te_params.replace(foot_contacts_topic=""), "/"
    shoe_pairs = None
    if est_params.ground_contacts == "estimated":
        shoes_t = "/"  # suit only: no shoe topic is read
    elif shoes_t not in have:
        if {"/shoes/left", "/shoes/right"} <= have:
            shoe_pairs = _ShoePairs()
        else:
            raise ReestimateError(f"bag {bag} has no {shoes_t} (exo_msgs/LinkWrenches) nor /shoes/left + "
                                  f"/shoes/right (geometry_msgs/WrenchStamped): no foot wrenches (for a suit-only "
                                  f"session set torque_estimator's ground_contacts: estimated)", bag)
    session = session or (te_params.session if te_session_given else None) or bag_session(reader, paexo_t)
    if session not in ("NE", "WE"):
        raise ReestimateError(f"--session must be NE or WE, got {session!r}")
    if session == "WE" and paexo_t not in have:
        raise ReestimateError(f"session WE needs {paexo_t} (the exoskeleton's wrenches: exo_msgs/PaexoForces or "
                              f"LinkWrenches, torque_estimator's exo_topic), not in bag {bag}", bag)
    if imu_t not in have:
        raise ReestimateError(f"bag {bag} has no {imu_t} (exo_msgs/ImuFrame): no accelerometers for the estimator", bag)

    est = EstimatorPipeline(te_params.replace(session=session, mode=mode or te_params.mode), est_params,
                            complete=complete)
    custom = dict(reader.custom_data)
    custom.update(reestimated_from=str(Path(bag).resolve()), reestimate_mode=est.mode, session=session,
                  ground_contacts=est_params.ground_contacts)
    not_copied = [t for t in (_n(c) for c in COPIED_TOPICS) if t in have and t not in copyable]
    for t in not_copied:
        print(f"reestimate: not copied: {t}: its definition in the bag differs from this environment's",
              file=sys.stderr)
    copied = [t for t in (_n(c) for c in COPIED_TOPICS) if t in copyable]
    inputs = [t for t in (seg_t, imu_hs_t, imu_t, shoes_t, paexo_t, "/shoes/left", "/shoes/right")
              if copy_inputs and t in copyable and (t != state_t)]
    wanted = {seg_t, imu_hs_t, imu_t, shoes_t, paexo_t, state_t, contacts_t, "/shoes/left", "/shoes/right",
              *copied} & have
    total = reader.counts.get(state_t if state_from_bag else seg_t, 0)
    prog = _Progress(total, progress_stream) if progress_stream is not None else None
    n_states = n_est = 0
    t_start = time.perf_counter()
    partial = out.with_name(out.name + ".partial")
    if partial.exists():
        from .errors import BagExistsError
        raise BagExistsError(f"{partial} exists (an interrupted run?): remove it first", partial)
    import shutil
    import tempfile
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp_dir = Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=out.parent))
    tmp = tmp_dir / out.name  # same bag name -> same storage file names as the final bag
    writer = BagWriter(tmp, custom_data=custom)
    disp = stage = None
    hs_summary = {"errors": 0, "last_error": "", "pending": 0}
    ok = False
    try:
        T = est.topics
        out_topics = {T[k]: v for k, v in OUT_TYPES.items() if k in T}
        if not state_from_bag:
            out_topics[hs_params.state_topic] = OUT_TYPES["human_state"]
            out_topics[hs_params.joint_states_topic] = OUT_TYPES["joint_states"]
        for topic, typ in out_topics.items():
            writer.add_topic(topic, typ)
        for topic in copied + [t for t in dict.fromkeys(inputs) if t not in out_topics]:
            writer.add_topic(topic, reader.topics[topic])

        def write_outputs(r, ts):
            nonlocal n_est
            for topic, data in r.items():
                writer.write(topic, ts, data)
            n_est += 1

        disp = EstimatorDispatcher(est, write_outputs, writer.write, jobs=jobs, chunk=chunk)
        if not state_from_bag:  # its own process when the estimator has workers (see the module docstring)
            stage = HumanStateStage(hs_params, own_process=jobs > 1)
        write = disp.write

        def emit(jobs_done, ts):
            for job in jobs_done:
                disp.submit(job, ts)

        state_msgs: dict = {}

        def state(st, ts):
            """A human state: its messages written (computed states), then it joins the
            estimator's synchronization."""
            nonlocal n_states
            n_states += 1
            if stage is not None:
                sm = state_msgs.get((st.names, st.base))
                if sm is None:
                    sm = state_msgs[(st.names, st.base)] = StateMessages(st.names, st.base)
                hs_b, js_b = sm.encode(st, st.time)
                write(hs_params.state_topic, ts, hs_b)
                write(hs_params.joint_states_topic, ts, js_b)
            emit(est.on_state(st), ts)
            if prog:
                prog.step()

        # The bag's messages become events in storage order; the suit's wait for their states from
        # the human_state stage, so every event is handled in the sequential run's order.
        events: deque = deque()

        def drain(wait_below: int | None = None) -> None:
            """Handle the events whose inputs are there (waiting for the human_state stage while more
            than `wait_below` suit messages are pending)."""
            while events:
                ev = events[0]
                if ev[0] == "hs":
                    res = stage.next(block=wait_below is not None and stage.backlog > wait_below)
                    if res is None:
                        return
                    events.popleft()
                    for st in res:
                        state(st, ev[1])
                    continue
                events.popleft()
                if ev[0] == "g":
                    emit(est.on_group(ev[1], ev[2]), ev[3])
                elif ev[0] == "w":
                    write(ev[1], ev[2], ev[3])
                else:
                    state(ev[1], ev[2])

        names = Names()
        ts = 0
        for m in reader.messages(sorted(wanted)):
            topic, ts, raw = m.topic, m.timestamp, m.data
            if topic in copied:
                events.append(("w", topic, ts, raw))
            else:
                if topic in inputs:
                    events.append(("w", topic, ts, raw))
                msg = m.decode()
                if stage is not None and topic == imu_hs_t:
                    stage.push("imu", suit_item(msg, "imu", names))
                    events.append(("hs", ts))
                if topic == imu_t:
                    events.append(("g", "imu", group_item(msg, names), ts))
                elif topic == shoes_t:
                    events.append(("g", "shoes", group_item(msg, names), ts))
                elif shoe_pairs is not None and topic in ("/shoes/left", "/shoes/right"):
                    lw = shoe_pairs.push(msg)
                    if lw is not None:
                        events.append(("g", "shoes", group_item(lw, names), ts))
                elif topic == paexo_t:
                    events.append(("g", "exo", group_item(msg, names), ts))
                elif topic == contacts_t:
                    events.append(("g", "contacts", group_item(msg, names), ts))
                elif stage is not None and topic == seg_t:
                    stage.push("segments", suit_item(msg, "segments", names))
                    events.append(("hs", ts))
                elif stage is None and topic == state_t:
                    events.append(("s", StateOut.from_msg(msg), ts))
            busy = stage is not None and stage.backlog > _HS_BACKLOG
            drain(_HS_BACKLOG // 2 if busy else None)
        if stage is not None:
            drain(-1)
            hs_summary = stage.finish()
        drain(-1)
        emit(est.finish(), ts)
        disp.finish()
        ok = True
    finally:
        writer.close()  # first: whatever happens to the processes below, the bag is closed
        if stage is not None:
            stage.close(terminate=not ok)
        if disp is not None:
            disp.close(terminate=not ok)
        if ok:
            tmp.rename(out)
            shutil.rmtree(tmp_dir, ignore_errors=True)
        else:
            tmp.rename(partial)
            shutil.rmtree(tmp_dir, ignore_errors=True)
            if prog:
                prog.show(end="\n")
            print(f"reestimate: stopped after {n_states} states / {n_est} estimates written: the partial bag "
                  f"(closed, readable) is {partial}; {out} was not created", file=sys.stderr, flush=True)
    wall = time.perf_counter() - t_start
    if prog:
        prog.show(end="\n")
    if reader.problems:
        for p in reader.problems:
            print(f"reestimate: warning: {p}", file=sys.stderr)
    return {"states": n_states, "estimates": n_est, "dropped": est.dropped, "degraded": est.degraded,
            "missing": dict(est.missing_counts), "human_state_errors": hs_summary["errors"],
            "waiting_at_end": hs_summary["pending"], "wall_s": wall, "session": session, "mode": est.mode,
            "last_error": est.last_error or hs_summary["last_error"], "jobs": jobs}


def _missing_text(missing: dict) -> str:
    """': missing imu 3, shoes 1' (the groups frames went without, and how many), or ''."""
    return ": missing " + ", ".join(f"{g} {n}" for g, n in sorted(missing.items())) if missing else ""


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="exo reestimate", description=__doc__.split("\n")[0])
    ap.add_argument("bag", help="input bag (directory, or a .mcap file)")
    ap.add_argument("--out", required=True, help="output bag directory (must not exist)")
    ap.add_argument("--params", default=None, help="ROS 2 parameter YAML (human_state:, torque_estimator:)")
    ap.add_argument("--mode", choices=("sot", "task2"), default=None)
    ap.add_argument("--session", choices=("NE", "WE"), default=None)
    ap.add_argument("--urdf", default=None, help="human model URDF (both nodes' urdf_path)")
    ap.add_argument("--state-from-bag", action="store_true", help="use the recorded human_state (no IK)")
    ap.add_argument("--copy-inputs", action="store_true", help="also copy the sensor topics into the output")
    ap.add_argument("--greedy-sync", action="store_true", help="the live node's first-arrived sync rule")
    ap.add_argument("--quiet", action="store_true", help="no progress line")
    ap.add_argument("--jobs", "-j", type=int, default=os.cpu_count() or 1,
                    help="estimator worker processes (1: everything in this process; default: the cores)")
    args = ap.parse_args(argv)
    if args.jobs < 1:
        ap.error("--jobs must be >= 1")
    from exo_estimation.errors import ExoEstimationError

    def _term(signum, frame):
        raise KeyboardInterrupt  # SIGTERM as Ctrl-C: workers stopped, partial bag closed and named

    import threading
    prev = signal.signal(signal.SIGTERM, _term) if threading.current_thread() is threading.main_thread() else None
    try:
        s = reestimate(args.bag, args.out, params_file=args.params, mode=args.mode, session=args.session,
                       urdf=args.urdf, state_from_bag=args.state_from_bag, complete=not args.greedy_sync, copy_inputs=args.copy_inputs,
                       progress_stream=None if args.quiet else sys.stderr, jobs=args.jobs)
    except (BagError, ExoEstimationError) as exc:
        print(f"exo reestimate: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("exo reestimate: interrupted", file=sys.stderr)
        return 130
    finally:
        if prev is not None:
            signal.signal(signal.SIGTERM, prev)
    dur = s["wall_s"]
    print(f"exo reestimate: {s['states']} states, {s['estimates']} estimates ({s['dropped']} dropped, "
          f"{s['degraded']} degraded{_missing_text(s['missing'])}), session {s['session']}, mode {s['mode']}, "
          f"{dur:.1f} s ({s['states'] / max(dur, 1e-9):.0f} frames/s) -> {args.out}")
    if s["last_error"]:
        print(f"exo reestimate: last error: {s['last_error']}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
