"""`exo view`: the subject live in a web page (or a recorded session replayed), served by the project.

    exo view [--bag BAG] [--port P] [--host ADDRESS] [--urdf SUBJECT] [--reference NE_BAG]
             [--rate HZ] [--stale-after S] [--domain-id N]

Live (no --bag): subscribes the graph's topics on the current ROS domain (``--domain-id`` or
ROS_DOMAIN_ID) best effort with depth 1 (`live`), keeps the latest sample of each stream and
draws at ``--rate`` Hz (20, at most 30). With ``--bag``: the recorded session, with play / pause,
seek and speed (`bag`). The page (`page`) is served with viser on http://HOST:PORT/.

The server binds 127.0.0.1 unless ``--host`` names another address; the page then warns that
it is visible to the network (and so does this command). The model: the URDF of
/robot_description (live: published by human_viz; replay: recorded) when there is one, else
``--urdf`` (default: the bag's subject, else exoSubject01).
"""
from __future__ import annotations

import argparse
import ipaddress
import os
import signal
import sys
import threading
import time

MAX_RATE_HZ = 30.0
LOOPBACK_NAMES = {"localhost", "ip6-localhost"}


def is_loopback(host: str) -> bool:
    if host in LOOPBACK_NAMES:
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="exo view", description=__doc__.splitlines()[0])
    p.add_argument("--bag", default=None, help="replay this recorded session instead of the live graph")
    p.add_argument("--port", type=int, default=8080, help="HTTP port (default 8080)")
    p.add_argument("--host", default="127.0.0.1",
                   help="address to bind (default 127.0.0.1; any other address makes the page visible to the "
                        "network, and it says so)")
    p.add_argument("--urdf", default=None, help="subject when no /robot_description is available (default: the "
                                                "bag's subject, else exoSubject01)")
    p.add_argument("--models-dir", default=None, help="folder of third-party models")
    p.add_argument("--reference", default=None, metavar="NE_BAG",
                   help="NE bag: enables the sphere mode 'change vs NE' (WE sessions)")
    p.add_argument("--sphere-mode", choices=("effort", "change"), default=None,
                   help="initial sphere mode (default: change when --reference is given, else effort)")
    p.add_argument("--effort-full-scale", type=float, default=30.0, help="N m shown fully red (default 30)")
    p.add_argument("--change-full-scale", type=float, default=10.0, help="N m of change shown fully red/green")
    p.add_argument("--rate", type=float, default=20.0, help="drawing rate, Hz (default 20, at most 30)")
    p.add_argument("--max-fps", type=float, default=None,
                   help="frames a second the browser draws at most (default: the drawing rate; 0: no cap; "
                        "exo_viz/view/frame_cap.py)")
    p.add_argument("--pixel-ratio", type=float, default=None, metavar="R",
                   help="pixels drawn per CSS pixel of the 3-D view, in the printed address (viser's fixedDpr; "
                        "e.g. 0.5: a quarter of the pixels, for a browser without a GPU; default: viser's "
                        "adaptive ratio, the screen's at most)")
    p.add_argument("--nice", type=int, default=10, choices=range(0, 20), metavar="N",
                   help="priority increment taken at start (default 10: the estimation graph on the same machine "
                        "gets the CPU first; 0: none)")
    p.add_argument("--stale-after", type=float, default=1.0, help="s without data before a stream is stale")
    p.add_argument("--domain-id", type=int, default=None, help="ROS_DOMAIN_ID of the live graph")
    p.add_argument("--duration", type=float, default=0.0, help=argparse.SUPPRESS)  # tests: stop after S s
    return p


def page_url(args) -> str:
    """The address to open: host (IPv6 in brackets), port, and the pixel ratio when one is set
    (viser's client reads `fixedDpr` from the address when the page loads)."""
    host = args.host if ":" not in args.host else f"[{args.host}]"
    query = f"?fixedDpr={args.pixel_ratio:g}" if args.pixel_ratio is not None else ""
    return f"http://{host}:{args.port}/{query}"


def _wait_description(source, seconds: float) -> str | None:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        with source.lock:
            if source.description:
                return source.description
        time.sleep(0.05)
    return None


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    if args.nice > 0:
        os.nice(args.nice)
    if not 0 < args.rate <= MAX_RATE_HZ:
        print(f"exo view: error: --rate must be in (0, {MAX_RATE_HZ:g}] Hz, got {args.rate:g}", file=sys.stderr)
        return 2
    if args.max_fps is not None and not args.max_fps >= 0:
        print(f"exo view: error: --max-fps must be >= 0, got {args.max_fps:g}", file=sys.stderr)
        return 2
    if args.pixel_ratio is not None and not 0 < args.pixel_ratio <= 4:
        print(f"exo view: error: --pixel-ratio must be in (0, 4], got {args.pixel_ratio:g}", file=sys.stderr)
        return 2
    if args.domain_id is not None:
        os.environ["ROS_DOMAIN_ID"] = str(args.domain_id)
    exposed = None if is_loopback(args.host) else f"{args.host}:{args.port}"
    from exo_estimation.errors import ExoEstimationError
    from exo_estimation.model.human_model import HumanModel
    from exo_runtime.parameters import ParameterError

    from exo_viz.errors import VizError
    from exo_viz.scene.effort import SphereStyle
    from exo_viz.scene.reference import reference_from_bag
    from exo_viz.scene.subject import SubjectScene
    from exo_viz.view.model import STREAMS, ViewModel

    try:
        if args.bag:
            from exo_viz.view.bag import BagSource
            source = BagSource(args.bag, STREAMS)
            text = source.description
            subject = args.urdf or source.subject or "exoSubject01"
        else:
            from exo_viz.view.live import LiveSource
            source = LiveSource(STREAMS)
            text = None if args.urdf else _wait_description(source, 2.0)
            subject = args.urdf or "exoSubject01"
        hm = HumanModel.from_urdf_string(text) if text else HumanModel.from_urdf(subject, args.models_dir)
        mode = args.sphere_mode or ("change" if args.reference else "effort")
        style = SphereStyle(mode, args.effort_full_scale, args.change_full_scale)
        scene = SubjectScene(hm, style)
        if args.reference:
            scene.reference = reference_from_bag(scene.effort_map, args.reference)
        elif mode == "change":
            raise ParameterError("--sphere-mode", "change needs --reference NE_BAG")
    except (VizError, ExoEstimationError, ParameterError) as exc:
        print(f"exo view: error: {exc}", file=sys.stderr)
        return 2

    import viser

    try:
        server = viser.ViserServer(host=args.host, port=args.port, label="exo view", verbose=False)
    except OSError as exc:
        print(f"exo view: error: cannot serve on {args.host}:{args.port}: {exc}", file=sys.stderr)
        source.close()
        return 2
    from exo_viz.view.frame_cap import cap_frame_rate
    from exo_viz.view.page import Page

    cap_frame_rate(server, args.rate if args.max_fps is None else args.max_fps)

    what = f"replay of {args.bag}" if args.bag else f"live, ROS_DOMAIN_ID {os.environ.get('ROS_DOMAIN_ID', '0')}"
    page = Page(server, scene, exposed_host=exposed, replay=source if args.bag else None,
                reference_label=args.reference or "", title=f"exo view: {what}")
    model = ViewModel(scene, stale_after_s=args.stale_after)
    page.model_errors = lambda: (model.errors, model.last_error) if model.errors else None
    print(f"exo view: {what}; subject {hm.urdf_path or '/robot_description'}; open {page_url(args)}", flush=True)
    if exposed:
        print(f"exo view: warning: serving on {exposed}: the page is visible to the network", flush=True)

    stop = threading.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: stop.set())
    period = 1.0 / args.rate
    t_end = time.monotonic() + args.duration if args.duration > 0 else None
    frames = 0
    from exo_viz.errors import VizError as _VizError
    try:
        while not stop.is_set():
            t0 = time.monotonic()
            now = source.clock()
            source.drain(model)
            try:
                page.draw(model.snapshot(now), t0)
            except (_VizError, ExoEstimationError, ValueError) as exc:  # a state that cannot be drawn
                model.errors += 1
                model.last_error = f"drawing: {exc}"
            frames += 1
            if t_end is not None and t0 > t_end:
                break
            stop.wait(max(0.0, period - (time.monotonic() - t0)))
    finally:
        server.stop()
        source.close()
    print(f"exo view: stopped after {frames} drawings", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
