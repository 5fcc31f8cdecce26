"""The parameters of `human_viz` (one schema, `exo_runtime.parameters`), and the sphere style they
give. `exo view` takes the same style fields as options."""
from __future__ import annotations

from dataclasses import dataclass

from exo_runtime.parameters import ParameterError, ParamsBase, param

from exo_viz.scene.effort import MODES, SphereStyle


@dataclass(frozen=True)
class HumanVizParams(ParamsBase):
    urdf_path: str = param("exoSubject01", "human URDF: path, package:// URI or subject name (the estimator's)")
    models_dir: str = param("", "folder of third-party models (humanSubjectNN); empty = EXO_HUMAN_MODELS")
    sphere_mode: str = param("effort", "sphere colour and size: the joint effort, or its change against NE",
                             choices=MODES)
    reference_bag: str = param("", "NE bag of the change mode (per-block NE joint efforts)")
    effort_full_scale_nm: float = param(30.0, "joint effort shown fully red", unit="N m", low=1e-3)
    change_full_scale_nm: float = param(10.0, "effort change shown fully red (increase) / green (reduction)",
                                        unit="N m", low=1e-3)
    sphere_radius_min: float = param(0.03, "sphere radius at zero effort (no change)", unit="m", low=1e-4, high=1.0)
    sphere_radius_max: float = param(0.08, "sphere radius at full scale", unit="m", low=1e-4, high=1.0)
    force_scale_m_per_n: float = param(0.008, "support arrow length per newton", unit="m/N", low=0.0)
    external_scale_m_per_n: float = param(0.001, "external-force arrow length per newton (feet carry ~300 N)",
                                          unit="m/N", low=0.0)
    min_force_n: float = param(0.5, "forces below this are not drawn", unit="N", low=0.0)
    tf_rate_hz: float = param(30.0, "highest /tf rate (0 = every human_state)", unit="Hz", low=0.0, high=2000.0)
    markers_rate_hz: float = param(20.0, "marker array rate", unit="Hz", low=0.1, high=120.0)
    draw_after: str = param("torques", "when /tf and the markers are computed: right after the estimator's torques "
                            "arrive (out of the estimator's way; on the state / the markers timer while no torques "
                            "come) or on each state's arrival", choices=("torques", "state"))
    nice: int = param(10, "process priority increment (os.nice) taken at start: on the acquisition machine the "
                      "drawing gets the CPU the estimation graph leaves (0: same priority)", low=0, high=19)
    queue_depth: int = param(5, "subscription depth of the inputs (best effort: never slows the graph)",
                             low=1, high=1000)
    state_topic: str = param("human_state", "exo_msgs/HumanState input")
    torques_topic: str = param("joint_torques", "exo_msgs/JointTorques input")
    paexo_topic: str = param("paexo/forces", "exo_msgs/PaexoForces input (PAEXO support)")
    exo_wrenches_topic: str = param("exo/wrenches", "exo_msgs/LinkWrenches input (other exoskeletons' support)")
    external_topic: str = param("estimator/wrenches", "exo_msgs/LinkWrenches input (estimated external wrenches)")
    target_topic: str = param("game/target", "exo_msgs/GameTarget input")
    status_topic: str = param("game/status", "exo_msgs/GameStatus input (block of the change mode)")
    tf_topic: str = param("/tf", "tf2_msgs/TFMessage output")
    description_topic: str = param("/robot_description", "std_msgs/String output (transient local)")
    markers_topic: str = param("viz/markers", "visualization_msgs/MarkerArray output")
    diagnostic_period_s: float = param(1.0, "diagnostics period (0 = none)", unit="s", low=0.0)

    def check(self) -> None:
        if self.sphere_mode == "change" and not self.reference_bag:
            raise ParameterError("reference_bag", "sphere_mode 'change' needs the NE bag to compare with")
        if self.sphere_radius_min > self.sphere_radius_max:
            raise ParameterError("sphere_radius_min", f"{self.sphere_radius_min} > sphere_radius_max "
                                 f"{self.sphere_radius_max}")

    def style(self, mode: str | None = None) -> SphereStyle:
        return SphereStyle(mode or self.sphere_mode, self.effort_full_scale_nm, self.change_full_scale_nm,
                           self.sphere_radius_min, self.sphere_radius_max)
