"""exo_injection: any exoskeleton model's support wrenches from the human state.

Core: ``exo_control.exo_model.injection.ExoInjectionCore`` (the registry's models, the contract
of docs/models/exo-interface.md). The ``exo_model`` parameter picks the device: ``paexo``
(seed 003), ``pam`` (seed 000), ``sees`` (seed 001 Ch. 3) or ``cam`` (seed 002); every field of
that model's parameter dataclass is then a parameter of the node, with the seed's device as
default (``registry.parameter_defaults``: lists of points flattened, ``params_for`` regroups
them; a bad value stops the node at start-up naming the parameter, exit code 2).

Subscribes ``human_state`` (exo_msgs/HumanState, reliable, ``queue_depth`` deep as the
human_state publisher). Per frame publishes ``exo/wrenches`` (exo_msgs/LinkWrenches, source =
the model name, frame "link": ``[f; p x f + m]`` in link axes about the link origin, with the
6x6 covariances and the application points), one wrench per loaded link (PAEXO 3, PAM and cam
4, SEES 5), stamped with the state's header. The torque estimator takes it in session WE with
``exo_topic: exo/wrenches``. A state missing a joint the device needs, with NaN/Inf or a bad
base quaternion is not published: ERROR diagnostic naming the field; a law evaluated outside its
range (``clamped``): WARN. ``/diagnostics`` every ``diagnostic_period_s`` with the frame and
error counters and the device channels of the last frame (``beta_right``, ``tension_left``, ...).

``paexo_injection`` (``nodes/paexo_injection.py``) is this node with ``exo_model`` fixed to
``paexo`` publishing exo_msgs/PaexoForces on ``paexo/forces`` (the former node, unchanged).

Parameters: ``exo_model`` (paexo), ``urdf_path`` (required), ``models_dir``, ``wrenches_topic``
(exo/wrenches), ``state_topic`` (human_state), ``queue_depth`` (1000), ``diagnostic_period_s``
(1.0 s), and the model's own parameters.
"""
from __future__ import annotations

import sys

from diagnostic_msgs.msg import DiagnosticArray
from exo_runtime.diagnostics import OK, WARN, ERROR, diagnostic_array
from exo_msgs.msg import HumanState, LinkWrenches
from exo_runtime.composition import ExoNode
from exo_runtime.node_runner import run_node
from rclpy.qos import QoSProfile, ReliabilityPolicy

from exo_estimation import convert
from exo_estimation.errors import ModelError
from exo_control.errors import ControlModelError, ExoControlError, StateError
from exo_control.exo_model.injection import ExoInjectionCore

NODE_NAME = "exo_injection"


def load_human(urdf_path: str, models_dir: str = ""):
    """The HumanModel of ``urdf_path`` (a path, package:// URI or subject name)."""
    from exo_estimation.model import HumanModel

    if not urdf_path:
        raise ControlModelError("parameter urdf_path is empty: a 48-DoF human URDF is required")
    try:
        return HumanModel.from_urdf(urdf_path, models_dir or None)
    except (ValueError, RuntimeError, OSError, ModelError) as exc:
        raise ControlModelError(f"urdf_path {urdf_path!r}: {exc}") from None


class ExoInjection(ExoNode):
    """Thin adapter: HumanState -> ExoInjectionCore -> LinkWrenches (+ diagnostics).

    Subclasses fix ``FIXED_MODEL`` (no ``exo_model`` parameter) and override ``_publish`` (the
    PAEXO alias publishes its own message)."""

    NAME = NODE_NAME
    FIXED_MODEL: str | None = None
    CLAMPED = ("a device law was evaluated outside its range: values clamped", "clamped")

    def __init__(self) -> None:
        super().__init__(self.NAME)
        P = self.declare_parameter
        name = self.FIXED_MODEL or str(P("exo_model", "paexo").value)
        urdf = str(P("urdf_path", "").value)
        models_dir = str(P("models_dir", "").value)
        from exo_control.exo_model.registry import exo_model_class

        model_name = exo_model_class(name).name  # UnknownExoModel (an ExoControlError) at start-up
        overrides = {k: P(k, v).value for k, v in ExoInjectionCore.parameter_defaults(model_name).items()}
        self.core = ExoInjectionCore(model_name, load_human(urdf, models_dir), overrides)
        depth = int(P("queue_depth", 1000).value)
        period = float(P("diagnostic_period_s", 1.0).value)
        self._setup_output(P, QoSProfile(depth=max(1, depth), reliability=ReliabilityPolicy.RELIABLE))
        qos = QoSProfile(depth=max(1, depth), reliability=ReliabilityPolicy.RELIABLE)
        self._diag = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        self._sub = self.create_subscription(HumanState, str(P("state_topic", "human_state").value), self._on_state, qos)
        self._timer = self.create_timer(period, self._summary) if period > 0 else None
        self._channels: dict = {}
        self.get_logger().info(f"{self.NAME}: {model_name} on {urdf}, links {', '.join(self.core.links)}")

    # -- output (the PAEXO alias overrides both) -------------------------------------------------
    def _setup_output(self, P, qos) -> None:
        self._pub = self.create_publisher(LinkWrenches, str(P("wrenches_topic", "exo/wrenches").value), qos)

    def _publish(self, out, msg: HumanState) -> None:
        w = self.core.wrenches_msg(out, convert.stamp_from_msg(msg.header.stamp))
        w.header = msg.header
        self._pub.publish(w)

    # -- per frame ---------------------------------------------------------------------------
    def _on_state(self, msg: HumanState) -> None:
        try:
            out = self.core.compute(msg)
        except ExoControlError as exc:
            field = exc.field if isinstance(exc, StateError) else getattr(exc, "field", "")
            self._publish_diag(ERROR, f"frame dropped: {exc}", field, msg.header.stamp)
            return
        self._channels = out.channels
        self._publish(out, msg)
        if out.clamped:
            self._publish_diag(WARN, *self.CLAMPED, msg.header.stamp)

    def _publish_diag(self, level, message: str, field: str, stamp=None, extra=()) -> None:
        c = self.core
        self._diag.publish(diagnostic_array(
            stamp if stamp is not None else self.get_clock().now().to_msg(), self.NAME, c.name, level, message,
            [("field", field), ("frames", c.frames), ("errors", c.errors), ("clamped", c.clamped), *extra]))

    def _summary(self) -> None:
        c = self.core
        level = OK if c.errors == 0 else WARN
        msg = "ok" if c.errors == 0 else f"last error: {c.last_error}"
        extra = [("exo_model", c.name)] + [(k, f"{v:.6g}" if isinstance(v, (int, float)) else str(v))
                                           for k, v in sorted(self._channels.items())]
        self._publish_diag(level, msg, "", extra=extra)


def main(args: list[str] | None = None) -> int:
    return run_node(ExoInjection, NODE_NAME, args, startup_errors=(ExoControlError,))


if __name__ == "__main__":
    sys.exit(main())
