"""In the graph and in a real browser: human_viz's /tf, /robot_description and markers, and `exo view`.

One short simulated NE session (the overhead_ne profile through the launcher, as `exo demo` runs
it, 8 s of simulated time) with `exo view` watching it live and Debian's headless Chromium
(playwright-python driving /usr/bin/chromium over the DevTools protocol; tools/ensure_chromium.sh
installs it) showing the page. Then:

- the page: the 3-D canvas before any data (the empty scene: grid only) and while the session
  runs differ (the subject, its spheres and arrows are drawn); the whole-body effort number in
  the page changes as the session runs; when the stream stops (the session ends) the stale
  indicator appears. Screenshots are saved as test artefacts in ``EXO_TEST_ARTIFACTS``
  (default ``out/test-artifacts``): ``exo_view_empty.png``, ``exo_view_live.png``,
  ``exo_view_stale.png``;
- the recorded bag: every /tf message composes, link by link, to Pinocchio's forward kinematics
  of the /human_state of the same stamp (the model's frames, `pin.framesForwardKinematics`, not
  exo_viz's code) within 1e-9 m and 1e-9; /robot_description is the URDF file in use; the
  MarkerArray's sphere colours follow the effort of the JointTorques of their stamp (green to
  red, recomputed here from the torques);
- `exo view --bag` replays the recorded session (its page shows the session's numbers).
"""
from __future__ import annotations

import io
import os
import re
import socket
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from graph_helpers import GraphProcess, exo_command

pytestmark = pytest.mark.graph
DURATION = 8.0
ARTIFACTS = Path(os.environ.get("EXO_TEST_ARTIFACTS", Path(__file__).resolve().parents[1] / "out" / "test-artifacts"))


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _browser(tmp_path):
    from exo_viz.view.headless import CHROMIUM, chromium_available, launch_chromium

    if not chromium_available():
        pytest.skip(f"{CHROMIUM} not installed (tools/ensure_chromium.sh installs Debian's chromium)")
    from playwright.sync_api import sync_playwright
    pw = sync_playwright().start()
    return pw, launch_chromium(pw)


def _canvas_png(page) -> np.ndarray:
    from PIL import Image
    data = page.locator("canvas").first.screenshot()
    return np.asarray(Image.open(io.BytesIO(data)).convert("RGB"), dtype=np.int16)


def _text(page, selector: str) -> str:
    el = page.query_selector(selector)
    return el.inner_text().strip() if el else ""


def _wait(cond, timeout: float, what: str, page=None):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        v = cond()
        if v:
            return v
        time.sleep(0.25)
    extra = f" (stale: {_text(page, '#exo-stale')!r})" if page is not None else ""
    raise AssertionError(f"timed out after {timeout:.0f} s waiting for {what}{extra}")


@pytest.fixture(scope="module")
def session(tmp_path_factory):
    from exo_bringup import demo

    tmp = tmp_path_factory.mktemp("view")
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    port = _free_port()
    view = GraphProcess(exo_command("view", "--port", str(port), "--stale-after", "2.0", "--rate", "20"), name="view")
    view.wait_for_line(r"open http://127\.0\.0\.1:\d+/", timeout=60)
    pw, browser = _browser(tmp)
    out = {"values": [], "live_states": []}
    try:
        page = browser.new_page(viewport={"width": 1100, "height": 760})
        page.goto(f"http://127.0.0.1:{port}/")
        _wait(lambda: page.query_selector("#exo-stale"), 60, "the page's panel")
        _wait(lambda: page.query_selector("canvas"), 30, "the 3-D canvas")
        time.sleep(3.0)  # the scene's first frames (grid) rendered
        out["empty"] = _canvas_png(page)
        page.screenshot(path=str(ARTIFACTS / "exo_view_empty.png"))
        env = dict(os.environ)
        result = {}

        def run():
            try:
                result["bag"] = demo.run_session("NE", demo.SESSION_PROFILES["NE"], tmp / "NE", DURATION, env,
                                                 progress=print, wall_limit=120.0)
            except Exception as exc:  # noqa: BLE001 - re-raised in the test thread
                result["error"] = exc
        th = threading.Thread(target=run, daemon=True)
        th.start()
        _wait(lambda: "live" in (page.get_attribute("#exo-stale", "class") or "") or not th.is_alive(), 150,
              "the page to show live data", page)
        for _ in range(12):  # the effort numbers while the session runs
            if not th.is_alive():
                break
            out["values"].append(_text(page, "#exo-effort-whole_body"))
            out["live_states"].append(page.get_attribute("#exo-stale", "class"))
            if len(out["values"]) == 4:
                out["live"] = _canvas_png(page)
                page.screenshot(path=str(ARTIFACTS / "exo_view_live.png"))
            time.sleep(0.7)
        out.setdefault("live", _canvas_png(page))
        th.join(timeout=200)
        if "error" in result:
            raise result["error"]
        out["bag"] = result["bag"]
        # the stream stopped: the stale indicator
        out["stale_class"] = _wait(lambda: "stale" == (page.get_attribute("#exo-stale", "class") or "") and "stale",
                                   30, "the stale indicator", page)
        out["stale_text"] = _text(page, "#exo-stale")
        page.screenshot(path=str(ARTIFACTS / "exo_view_stale.png"))
        out["browser"], out["pw"] = browser, pw
        yield out
    finally:
        browser.close()
        pw.stop()
        view.stop()


def test_canvas_draws_the_subject(session):
    empty, live = session["empty"], session["live"]
    assert empty.shape == live.shape
    changed = np.mean(np.any(np.abs(live - empty) > 24, axis=2))
    print(f"canvas pixels changed by the subject: {100 * changed:.1f} %")
    assert live.std() > 5.0, "the live canvas is blank"
    assert changed > 0.005, f"the live canvas differs from the empty scene in {100 * changed:.2f} % of its pixels"
    # the spheres' green-to-red colours: pixels far more saturated than the grey body and grid
    sat = live.max(axis=2) - live.min(axis=2)
    assert np.mean(sat > 120) > 1e-4, "no coloured (effort sphere) pixels in the live canvas"


def test_effort_numbers_change_while_the_session_runs(session):
    nums = [float(v) for v in session["values"] if re.fullmatch(r"-?\d+\.\d+", v)]
    print("whole-body effort seen in the page:", session["values"])
    assert len(nums) >= 3, session["values"]
    assert len(set(nums)) >= 2, f"the effort shown did not change: {session['values']}"
    assert all(5.0 < v < 500.0 for v in nums)


def test_stale_indicator_when_the_stream_stops(session):
    assert "live" in session["live_states"]
    assert session["stale_class"] == "stale"
    assert "STALE" in session["stale_text"] and "human_state" in session["stale_text"]


# ----------------------------------------------------------------------------- the bag's /tf
def _bag(session):
    from exo_bag.reader import BagReader
    return BagReader(session["bag"])


def test_tf_is_the_forward_kinematics_of_human_state(session):
    import pinocchio as pin

    from exo_estimation import convert as C
    from exo_estimation.model.human_model import HumanModel

    hm = HumanModel.from_urdf("exoSubject01")
    data = hm.create_data()
    reader = _bag(session)
    states, tfs = {}, {}
    for m in reader.messages(["/human_state", "/tf"]):
        msg = m.decode()
        if m.topic == "/human_state":
            states[(msg.header.stamp.sec, msg.header.stamp.nanosec)] = msg
        else:
            st = msg.transforms[0].header.stamp
            tfs[(st.sec, st.nanosec)] = msg
    common = sorted(set(states) & set(tfs))
    print(f"/tf messages {len(tfs)}, /human_state {len(states)}, paired by stamp {len(common)}")
    # /tf at tf_rate_hz (30) of the 60 Hz states, each stamped with its state's stamp; best effort,
    # depth 5: a loaded machine may drop a few
    assert len(common) >= 0.9 * len(tfs) and len(tfs) >= 0.3 * len(states) > 0
    worst = 0.0
    for key in common[:: max(1, len(common) // 40)]:
        s = C.human_state_from_msg(states[key])
        q = hm.configuration(s["base_position"], s["base_orientation_xyzw"], s["position"], s["joint_names"])
        pin.framesForwardKinematics(hm.model, data, q)
        world = {"world": pin.SE3.Identity()}
        tf = tfs[key].transforms
        assert {t.child_frame_id for t in tf} == set(hm.link_names)
        pending = list(tf)
        while pending:
            rest = [t for t in pending if t.header.frame_id not in world]
            for t in pending:
                if t.header.frame_id in world:
                    r, tr = t.transform.rotation, t.transform.translation
                    M = pin.SE3(pin.Quaternion(r.w, r.x, r.y, r.z).toRotationMatrix(), np.array([tr.x, tr.y, tr.z]))
                    world[t.child_frame_id] = world[t.header.frame_id] * M
            assert len(rest) < len(pending), "the /tf tree is not connected to world"
            pending = rest
        for link in hm.link_names:
            ref = data.oMf[hm.link_frame_id(link)]
            worst = max(worst, np.max(np.abs(world[link].translation - ref.translation)),
                        np.max(np.abs(world[link].rotation - ref.rotation)))
    print(f"largest /tf - forward kinematics difference: {worst:.2e}")
    assert worst < 1e-9


def test_robot_description_is_the_urdf_in_use(session):
    from exo_estimation.model.resolve import resolve_urdf

    reader = _bag(session)
    msgs = [m for m in reader.messages(["/robot_description"])]
    assert len(msgs) == 1
    assert msgs[0].decode().data == Path(resolve_urdf("exoSubject01")).read_text(encoding="utf-8")
    qos = reader.qos.get("/robot_description") or []
    assert any(str(q.get("durability", "")).lower() in ("transient_local", "1") for q in qos), qos


def test_marker_sphere_colours_follow_the_effort(session):
    reader = _bag(session)
    torques, arrays = {}, []
    for m in reader.messages(["/joint_torques", "/viz/markers"]):
        msg = m.decode()
        if m.topic == "/joint_torques":
            torques[(msg.header.stamp.sec, msg.header.stamp.nanosec)] = msg
        else:
            arrays.append(msg)
    assert len(arrays) > 10
    checked = 0
    full = 30.0  # human_viz's effort_full_scale_nm (default)
    for arr in arrays:
        sph = [mk for mk in arr.markers if mk.ns == "effort"]
        if not sph:
            continue
        assert len(sph) == 22 and arr.markers[0].action == 3  # DELETEALL first
        key = (sph[0].header.stamp.sec, sph[0].header.stamp.nanosec)
        if key not in torques:
            continue
        tq = torques[key]
        tau = dict(zip(tq.joint_names, np.asarray(tq.torque, dtype=float)))
        for mk in sph:
            joint = mk.text.split()[0]
            e = np.sqrt(sum(v * v for n, v in tau.items() if re.sub(r"_rot[xyz]$", "", n) == joint))
            c = min(max(e / full, 0.0), 1.0)
            assert mk.color.r == pytest.approx(min(1.0, 2 * c), abs=1e-6), (joint, e)  # ColorRGBA is float32
            assert mk.color.g == pytest.approx(min(1.0, 2 * (1 - c)), abs=1e-6), (joint, e)
            assert mk.color.b == 0.0
            assert float(mk.text.split()[1]) == pytest.approx(e, abs=0.006)
            assert mk.frame_locked and mk.header.frame_id  # drawn in its link frame, moved by /tf
        checked += 1
    print(f"marker arrays checked against the torques of their stamp: {checked}")
    assert checked >= 5
    # the spheres do change colour during the session (not a constant)
    greens = {round(mk.color.g, 3) for arr in arrays for mk in arr.markers if mk.ns == "effort"}
    assert len(greens) > 10


def test_replay_of_the_recorded_session(session, tmp_path):
    port = _free_port()
    view = GraphProcess(exo_command("view", "--bag", str(session["bag"]), "--port", str(port), "--rate", "20",
                                    "--max-fps", "4", "--pixel-ratio", "0.5"), name="view-bag")
    try:
        url = view.wait_for_line(r"open (http://127\.0\.0\.1:\d+/\S*)", timeout=60).group(1)
        assert url == f"http://127.0.0.1:{port}/?fixedDpr=0.5"
        page = session["browser"].new_page(viewport={"width": 1100, "height": 760})
        page.goto(url)
        _wait(lambda: page.query_selector("#exo-effort-whole_body"), 60, "the replay page")
        _wait(lambda: re.fullmatch(r"\d+\.\d+", _text(page, "#exo-effort-whole_body")), 60, "replayed effort", page)
        assert "Session NE" in _text(page, "#exo-session")
        _wait(lambda: re.search(r"replay \d+\.\d / \d+\.\d s", page.inner_text("body")), 20, "the replay position")
        page.screenshot(path=str(ARTIFACTS / "exo_view_replay.png"))
        # the browser's frames capped (exo_viz/view/frame_cap.py): 4 a second while the replay plays
        assert page.evaluate("window.__exoFrameCap ? window.__exoFrameCap.fps : null") == 4
        f0 = page.evaluate("window.__exoFrameCap.frames")
        time.sleep(3.0)
        frames = page.evaluate("window.__exoFrameCap.frames") - f0
        print(f"frames drawn in 3 s with --max-fps 4: {frames}")
        assert 1 <= frames <= 3 * 4 + 2
        # --pixel-ratio 0.5: the 3-D canvas's backing store has half the page's pixels along each side
        # (the headless browser's own device pixel ratio is 1)
        canvases = page.evaluate("[...document.querySelectorAll('canvas')].map(c => [c.width, c.clientWidth])")
        print(f"canvases (pixels, CSS pixels): {canvases}")
        width, css, dpr = page.evaluate("(() => { const c = [...document.querySelectorAll('canvas')].sort("
                                        "(a, b) => b.width - a.width)[0]; "
                                        "return [c.width, c.clientWidth, window.devicePixelRatio]; })()")
        print(f"3-D canvas: {width} pixels for {css} CSS pixels (device pixel ratio {dpr})")
        assert dpr == 1 and abs(width - 0.5 * css) <= 1
        page.get_by_role("button", name="Pause").click()
        _wait(lambda: "paused" in page.inner_text("body"), 20, "the replay to pause")
        page.get_by_role("button", name="Play").click()
        _wait(lambda: "playing" in page.inner_text("body"), 20, "the replay to play again")
        page.close()
    finally:
        assert view.stop() == 0


def test_ne_reference_from_the_recorded_bag(session):
    """The change mode's reference: per block, the NE mean of each joint's effort, recomputed here
    from the bag's torques and game status."""
    from exo_bag.analysis.effort import assign_blocks
    from exo_bag.analysis.report import load_bag
    from exo_estimation.model.human_model import HumanModel
    from exo_viz.scene.effort import EffortMap, joint_groups
    from exo_viz.scene.reference import reference_from_bag

    em = EffortMap(joint_groups(HumanModel.from_urdf("exoSubject01")))
    ref = reference_from_bag(em, session["bag"])
    _, series, status, _ = load_bag(session["bag"], "joint_torques", "game/status")
    block, _ = assign_blocks(series.stamps, status)
    assert ref.per_block and set(ref.per_block) == set(np.unique(block[block > 0]))
    b = min(ref.per_block)
    g = em.names.index("jRightShoulder")
    cols = [series.joint_names.index(d) for d in em.groups[g].dofs]
    expected = np.linalg.norm(series.torque[block == b][:, cols], axis=1).mean()
    assert ref.for_block(b)[g] == pytest.approx(expected, rel=1e-12)


def test_replay_seek_feeds_the_latest_sample(session):
    from exo_estimation.model.human_model import HumanModel
    from exo_viz.scene.subject import SubjectScene
    from exo_viz.view.bag import BagSource
    from exo_viz.view.model import STREAMS, ViewModel

    src = BagSource(session["bag"], STREAMS)
    assert src.duration > 5.0 and src.description  # the recorded /robot_description
    model = ViewModel(SubjectScene(HumanModel.from_urdf_string(src.description)))
    ts = src.times["human_state"]
    mid = ts[len(ts) // 2] + 1e-6
    for pos in (mid, mid + 0.5, ts[len(ts) // 4] + 1e-6, src.duration):   # a jump, playing on, back, the end
        src.seek(pos)
        src.drain(model)
        k = max(i for i, t in enumerate(ts) if t <= pos)
        expected = src.index["human_state"][k].decode().header.stamp
        got = model.scene.state["t"]
        assert got == pytest.approx(expected.sec + expected.nanosec * 1e-9, abs=1e-9)
        assert model.scene.poses() is not None
    snap = model.snapshot(src.duration + 5.0)   # past the recording's end: the streams have stopped
    assert "human_state" in snap.stale_streams
