"""The page of `exo view`, drawn with viser (a three.js client served by Python; no 3-D code here).

Scene (world z up, metres): the subject's visual shapes of the URDF (Pinocchio's visual geometry
model: boxes, cylinders, spheres) placed each drawing from `LinkPoses`; one sphere per joint
(a batched icosphere: position = the joint's link origin, radius and colour from
`scene.effort.spheres`); the support forces (blue arrows) and the estimated external forces
(magenta arrows) from `scene.forces`; the game target (orange disc) and its start point; a grid
at z = 0.

Panel: a warning when the server is visible to the network; the stale indicator (green "LIVE",
or red "STALE DATA" naming the streams that stopped); the session, block, trial, phase and last
result of the game; the effort numbers (whole body and 5 areas, N m) with bars and a line plot of
the last `history_s` s; the sphere mode (effort / change against NE when a reference is given);
the streams' rates and ages and each node's diagnostics (level, message, frames, dropped, rate);
in a replay, play / pause, the position slider (seek) and the speed.

The HTML elements carry ids for tests and scripts: ``exo-stale`` (class ``stale`` or ``live``),
``exo-effort-whole_body`` and ``exo-effort-<area>`` (the numbers), ``exo-session``,
``exo-network-warning``.
"""
from __future__ import annotations

import html

import numpy as np
import pinocchio as pin

from exo_viz.view.model import AREAS, Snapshot

BODY_RGB = (170, 185, 205)
SUPPORT_RGB = (40, 115, 255)
EXTERNAL_RGB = (255, 0, 255)
TARGET_RGB = (255, 140, 0)
BAR_COLORS = ("green", "lime", "yellow", "orange", "red")  # green to red, as the spheres
GUI_PERIOD_S = 0.2      # panel text and bars
PLOT_PERIOD_S = 0.5     # line plot


def _wxyz(R) -> np.ndarray:
    q = pin.Quaternion(np.asarray(R, dtype=float)).coeffs()  # x, y, z, w
    return np.array([q[3], q[0], q[1], q[2]])


class VisualShapes:
    """The URDF's visual shapes as (link, link_H_shape, kind, size) from Pinocchio's geometry model."""

    def __init__(self, human_model):
        m = human_model.model
        gm = pin.buildGeomFromUrdfString(m, human_model.urdf_text, pin.GeometryType.VISUAL)
        self.shapes = []
        for g in gm.geometryObjects:
            frame = m.frames[g.parentFrame]
            link_H_shape = frame.placement.inverse() * g.placement  # g.placement is in the joint frame
            geo = g.geometry
            kind = type(geo).__name__
            if kind == "Box":
                size = tuple(2.0 * np.asarray(geo.halfSide))
            elif kind == "Cylinder":
                size = (float(geo.radius), 2.0 * float(geo.halfLength))
            elif kind == "Sphere":
                size = (float(geo.radius),)
            else:  # meshes, capsules: not in the project's subjects; drawn as a small box
                kind, size = "Box", (0.05, 0.05, 0.05)
            self.shapes.append((frame.name, link_H_shape, kind, size, g.name))

    def scale(self, k: int) -> tuple:
        """Per-axis scale of the unit mesh of shape k (box: its sides; cylinder: r, r, length; sphere: r)."""
        _, _, kind, size, _ = self.shapes[k]
        if kind == "Box":
            return tuple(size)
        if kind == "Cylinder":
            return (size[0], size[0], size[1])
        return (size[0],) * 3


class Page:
    """Builds the viser scene and panel once, then `draw(snapshot)` at the drawing rate."""

    def __init__(self, server, scene, *, exposed_host: str | None = None, replay=None, reference_label: str = "",
                 title: str = "exo view"):
        import trimesh

        self.server, self.scene, self.replay = server, scene, replay
        self.mode = scene.style.mode if scene.reference is not None else "effort"
        sc, gui = server.scene, server.gui
        sc.set_up_direction("+z")
        sc.configure_environment_map(hdri=None)   # no HDR download: the lab has no network
        sc.configure_default_lights(cast_shadow=False)   # software rendering in a headless browser: no shadows
        sc.add_grid("/grid", width=6.0, height=6.0, plane="xy", cell_size=0.25, section_size=1.0,
                    shadow_opacity=0.0)
        server.initial_camera.position = (1.9, -1.5, 1.55)
        server.initial_camera.look_at = (0.1, -0.1, 1.05)
        self.shapes = VisualShapes(scene.human_model)
        # one batched mesh per kind of shape (a unit box, cylinder or sphere scaled per shape):
        # one message per drawing for the whole body, whatever its number of links
        units = {"Box": trimesh.creation.box(extents=(1.0, 1.0, 1.0)),
                 "Cylinder": trimesh.creation.cylinder(radius=1.0, height=1.0, sections=24),
                 "Sphere": trimesh.creation.icosphere(subdivisions=2, radius=1.0)}
        self.body = {}
        for kind, mesh in units.items():
            idx = [k for k, sh in enumerate(self.shapes.shapes) if sh[2] == kind]
            if not idx:
                continue
            sizes = np.array([self.shapes.scale(k) for k in idx], dtype=np.float32)
            h = sc.add_batched_meshes_simple(
                f"/subject/{kind.lower()}", np.asarray(mesh.vertices, np.float32), np.asarray(mesh.faces, np.uint32),
                batched_wxyzs=np.tile([1.0, 0.0, 0.0, 0.0], (len(idx), 1)), batched_positions=np.zeros((len(idx), 3)),
                batched_scales=sizes, batched_colors=BODY_RGB, opacity=0.35, lod="off", cast_shadow=False,
                receive_shadow=False, visible=False)
            self.body[kind] = (idx, h)
        ico = trimesh.creation.icosphere(subdivisions=2, radius=1.0)
        G = len(scene.groups)
        self.spheres = sc.add_batched_meshes_simple(  # flat-shaded and opaque: the colour reads at a glance
            "/effort_spheres", np.asarray(ico.vertices, dtype=np.float32), np.asarray(ico.faces, dtype=np.uint32),
            batched_wxyzs=np.tile([1.0, 0.0, 0.0, 0.0], (G, 1)), batched_positions=np.zeros((G, 3)),
            batched_scales=np.full(G, 0.03), batched_colors=np.tile(np.array([0, 200, 0], np.uint8), (G, 1)),
            lod="off", material="toon3", cast_shadow=False, receive_shadow=False, visible=False)
        self.arrows = {}
        self.target = None   # a disc mesh (trimesh's cylinder: axis z), made for each target
        self.start_point = sc.add_icosphere("/game/start_point", radius=0.02, color=(150, 150, 150), visible=False)

        # ------------------------------------------------------------- panel
        gui.configure_theme(control_width="large", show_logo=False)
        self.h_warning = None
        if exposed_host:
            self.h_warning = gui.add_html(f'<div id="exo-network-warning" style="background:#b45309;color:#fff;padding:8px;'
                         f'border-radius:4px;font-weight:bold">Warning: this page is served on '
                         f'{html.escape(exposed_host)}: it is visible to the network (anyone who can reach this '
                         f'machine can watch the session).</div>')
        gui.add_markdown(f"**{html.escape(title)}**")
        self.h_stale = gui.add_html(self._stale_html(None))
        self.h_session = gui.add_html('<div id="exo-session">session -</div>')
        with gui.add_folder("Effort"):
            self.h_effort = gui.add_html(self._effort_html(None))
            self.bars = {k: gui.add_progress_bar(0.0, color="green") for k in ("whole_body", *AREAS)}
            self.plot = gui.add_uplot(
                data=(np.zeros(1), np.zeros(1), *[np.zeros(1) for _ in AREAS]),
                series=(self._series("t [s]"), self._series("whole body", "#111111"),
                        *[self._series(a.replace("_", " "), c) for a, c in
                          zip(AREAS, ("#9333ea", "#2563eb", "#dc2626", "#0891b2", "#ea580c"))]),
                title="effort [N m], t [s] before now", aspect=1.6, scales={"x": {"time": False}})
        with gui.add_folder("Spheres"):
            options = ["effort"] + (["change vs NE"] if scene.reference is not None else [])
            self.h_mode = gui.add_dropdown("sphere colour", options,
                                           initial_value="change vs NE" if self.mode == "change" else "effort",
                                           hint="green = low effort (or a reduction against NE), red = high "
                                                "(or an increase)")
            self.h_mode.on_update(lambda _: self._set_mode(self.h_mode.value))
            ref = f"NE reference: {html.escape(reference_label)}" if scene.reference is not None else \
                "no NE reference (exo view --reference NE_BAG for the change mode)"
            gui.add_markdown(f"Sphere size and colour follow each joint's effort, green to red "
                             f"(full scale {scene.style.effort_full_scale:g} N m; change: "
                             f"±{scene.style.change_full_scale:g} N m). {ref}")
        with gui.add_folder("Streams and diagnostics"):
            self.h_diag = gui.add_html("")
        if replay is not None:
            with gui.add_folder("Replay"):
                self.h_play = gui.add_button("Pause", icon=None)
                self.h_play.on_click(lambda _: self._toggle())
                self.h_pos = gui.add_slider("position [s]", 0.0, max(replay.duration, 0.1), 0.05, 0.0)
                self.h_pos.on_update(lambda _: self._seek(self.h_pos.value))
                self.h_speed = gui.add_dropdown("speed", ["0.25", "0.5", "1", "2", "4"], initial_value="1")
                self.h_speed.on_update(lambda _: replay.set_speed(float(self.h_speed.value)))
        self._last_gui = self._last_plot = -1e9
        self._drawn_version = -1
        self._target_id = None
        self.model_errors = None   # () -> (count, last error) of the view model, set by the app

    @staticmethod
    def _series(label, stroke=None):
        import viser
        return viser.uplot.Series(label=label, stroke=stroke, width=2) if stroke else viser.uplot.Series(label=label)

    # ----------------------------------------------------------------- controls
    def _set_mode(self, value: str) -> None:
        self.mode = "change" if value.startswith("change") else "effort"
        self._drawn_version = -1

    def _toggle(self) -> None:
        playing = not self.replay.playback.playing
        self.replay.play(playing)
        self.h_play.label = "Pause" if playing else "Play"

    def _seek(self, value: float) -> None:
        if abs(float(value) - self.replay.playback.position) > 0.2:  # a user's move, not our own update
            self.replay.seek(value)

    # ----------------------------------------------------------------- drawing
    def draw(self, snap: Snapshot, wall: float) -> None:
        """Update the page (`Snapshot`: the model's state at `wall`). Nothing is drawn while no
        browser is connected: a page served and not watched costs the graph's machine only the
        subscriptions (measured: exo view 14 % of a core drawing for nobody); a browser that
        connects gets the scene at the next call (the version is not marked drawn)."""
        if not self.server.get_clients():
            return
        if snap.version != self._drawn_version:
            self._drawn_version = snap.version
            self._draw_scene()
        if wall - self._last_gui >= GUI_PERIOD_S:
            self._last_gui = wall
            self._draw_panel(snap)
        if wall - self._last_plot >= PLOT_PERIOD_S:
            self._last_plot = wall
            self._draw_plot(snap)

    def _draw_scene(self) -> None:
        s = self.scene
        poses = s.poses()
        if poses is None:
            return
        with self.server.atomic():
            for idx, h in self.body.values():
                pos, wxyz = np.empty((len(idx), 3), np.float32), np.empty((len(idx), 4), np.float32)
                for r, k in enumerate(idx):
                    link, link_H_shape = self.shapes.shapes[k][:2]
                    M = poses.world_H(link) * link_H_shape
                    pos[r], wxyz[r] = M.translation, _wxyz(M.rotation)
                h.batched_positions, h.batched_wxyzs = pos, wxyz
                if not h.visible:
                    h.visible = True
            sp = s.spheres(self.mode)
            if sp is not None:
                idx = [poses.index(link) for link in sp.links]
                self.spheres.batched_positions = poses.position[idx].astype(np.float32)
                self.spheres.batched_scales = sp.radius.astype(np.float32)
                self.spheres.batched_colors = np.round(255 * sp.rgb).astype(np.uint8)
                if not self.spheres.visible:
                    self.spheres.visible = True
            self._draw_arrows("support", s.support_arrows(), SUPPORT_RGB)
            self._draw_arrows("external", s.external_arrows(), EXTERNAL_RGB)
            t = s.target
            if t is not None and t.get("game") in ("overhead", "") and t["id"] != self._target_id:
                self._target_id = t["id"]
                from exo_viz.convert import _quat_z_to
                axis = np.asarray(t["start_point"], float) - np.asarray(t["position"], float)
                axis[2] = 0.0
                x, y, z, w = _quat_z_to(axis) if np.linalg.norm(axis) > 1e-6 else (0.0, 0.0, 0.0, 1.0)
                import trimesh
                disc = trimesh.creation.cylinder(radius=max(float(t["radius"]), 0.01), height=0.012, sections=48)
                if self.target is not None:
                    self.target.remove()
                self.target = self.server.scene.add_mesh_simple(
                    "/game/target", np.asarray(disc.vertices, np.float32), np.asarray(disc.faces, np.uint32),
                    color=TARGET_RGB, opacity=0.85, side="double", cast_shadow=False, receive_shadow=False,
                    wxyz=(w, x, y, z), position=tuple(float(v) for v in t["position"]))
                self.start_point.position, self.start_point.visible = t["start_point"], True

    def _draw_arrows(self, name: str, arrows, rgb) -> None:
        h = self.arrows.get(name)
        if len(arrows) == 0:
            if h is not None:
                h.visible = False
            return
        pts = np.stack([arrows.start, arrows.end], axis=1).astype(np.float32)
        if h is None or h.points.shape != pts.shape:
            if h is not None:
                h.remove()
            h = self.arrows[name] = self.server.scene.add_arrows(
                f"/forces/{name}", points=pts, colors=rgb, shaft_radius=0.008, head_radius=0.02, head_length=0.04)
        else:
            h.points = pts
        if not h.visible:
            h.visible = True

    def _stale_html(self, snap: Snapshot | None) -> str:
        """The stale indicator: grey WAITING, green LIVE / REPLAY, red STALE DATA naming the streams."""
        if snap is None or all(snap.streams[k].waiting for k in ("human_state",)):
            return ('<div id="exo-stale" class="waiting" style="background:#6b7280;color:#fff;padding:6px;'
                    'border-radius:4px;font-weight:bold">WAITING for data (human_state)</div>')
        if snap.stale_streams:
            parts = ", ".join(f"{k} {snap.streams[k].age_s:.1f} s" for k in snap.stale_streams)
            return ('<div id="exo-stale" class="stale" style="background:#dc2626;color:#fff;padding:6px;'
                    f'border-radius:4px;font-weight:bold">STALE DATA: no new {html.escape(parts)} ago</div>')
        what = "REPLAY" if self.replay is not None else "LIVE"
        return ('<div id="exo-stale" class="live" style="background:#16a34a;color:#fff;padding:6px;'
                f'border-radius:4px;font-weight:bold">{what}: data flowing</div>')

    @staticmethod
    def _effort_html(effort: dict | None) -> str:
        rows = [("whole_body", "whole body", None if effort is None else effort["whole_body"])]
        rows += [(a, a.replace("_", " "), None if effort is None else effort["areas"].get(a)) for a in AREAS]
        cells = "".join(f'<tr><td>{label}</td><td style="text-align:right"><span id="exo-effort-{key}">'
                        f'{"-" if v is None else f"{v:.2f}"}</span> N m</td></tr>' for key, label, v in rows)
        return f'<table style="width:100%">{cells}</table>'

    def _draw_panel(self, snap: Snapshot) -> None:
        self.h_stale.content = self._stale_html(snap)
        st, tg = snap.status, snap.target
        game = "-"
        if st is not None:
            game = (f"block {st['block']} · trial {st['trial']} · {st['phase']}"
                    f"{' · last ' + st['result'] if st['result'] else ''}")
        target = f" · target {tg['id']}" if tg is not None else ""
        self.h_session.content = (f'<div id="exo-session"><b>Session {html.escape(snap.session or "-")}</b> · '
                                  f'{html.escape(game)}{target}</div>')
        self.h_effort.content = self._effort_html(snap.effort)
        full = self.scene.style.effort_full_scale
        if snap.effort is not None:
            values = {"whole_body": snap.effort["whole_body"], **snap.effort["areas"]}
            for k, bar in self.bars.items():
                scale = 3.0 * full if k == "whole_body" else 2.0 * full
                v = float(values.get(k, 0.0))
                bar.value = float(np.clip(100.0 * v / scale, 0.0, 100.0))
                bar.color = BAR_COLORS[min(len(BAR_COLORS) - 1, int(bar.value / 100.0 * len(BAR_COLORS)))]
        rows = []
        for k, v in snap.streams.items():
            state = "waiting" if v.waiting else ("STALE" if v.stale else "ok")
            color = "#dc2626" if v.stale else ("#6b7280" if v.waiting else "#16a34a")
            age = "-" if v.age_s is None else f"{v.age_s:.1f}"
            rows.append(f'<tr><td>{k}</td><td style="text-align:right">{v.rate_hz:.1f}</td>'
                        f'<td style="text-align:right">{v.count}</td><td style="text-align:right">{age}</td>'
                        f'<td style="color:{color}">{state}</td></tr>')
        diag = []
        for name, d in sorted(snap.diagnostics.items()):
            vals = d["values"]
            level = ("OK", "WARN", "ERROR", "STALE")[d["level"]] if 0 <= d["level"] <= 3 else str(d["level"])
            extra = " ".join(f"{k}={html.escape(vals[k])}" for k in ("frames", "samples", "dropped", "late_samples",
                                                                   "errors", "rate_hz") if k in vals)
            diag.append(f'<tr><td>{html.escape(name)}</td><td>{level}</td><td>{html.escape(d["message"])}'
                        f'<br><small>{extra}</small></td></tr>')
        replay = ""
        if self.replay is not None:
            pb = self.replay.playback
            replay = (f"<p>replay {pb.position:.1f} / {self.replay.duration:.1f} s "
                      f"({'playing' if pb.playing else 'paused'}, x{pb.speed:g})</p>")
            if abs(self.h_pos.value - pb.position) > 0.05:
                self.h_pos.value = round(pb.position, 2)
            self.h_play.label = "Pause" if pb.playing else "Play"
        errors = ""
        if self.model_errors is not None and self.model_errors():
            n, last = self.model_errors()
            errors = f'<p style="color:#dc2626">{n} message(s) could not be drawn; last: {html.escape(last)}</p>'
        self.h_diag.content = (replay + errors + '<table id="exo-streams" style="width:100%"><tr><th>stream</th><th>Hz</th>'
                               '<th>n</th><th>age s</th><th></th></tr>' + "".join(rows) + "</table>"
                               '<table id="exo-diagnostics" style="width:100%"><tr><th>node</th><th>level</th>'
                               '<th>message</th></tr>' + "".join(diag) + "</table>")

    def _draw_plot(self, snap: Snapshot) -> None:
        t, wb, areas = snap.history
        if len(t) < 2:
            return
        rel = t - snap.now
        self.plot.data = (rel, wb, *[areas[a] for a in AREAS])
