# WE session overrides (after overhead_common.yaml): the simulated subject wears PAEXO, the
# estimator takes paexo/forces as wrench measurements.
sim_human:
  ros__parameters:
    exo_model: paexo             # the subject wears PAEXO (exo_control.exo_model), parameters exo.<field>
    exo:
      support_level: 1.0         # the same level as paexo_injection's support_level
      device_mass: 1.8           # kg on the hip belt (PAEXO, seed 003 §II-E), as paexo_injection's device_mass
      belt_couple: true
torque_estimator:
  ros__parameters:
    session: WE
paexo_injection:
  ros__parameters:
    urdf_path: exoSubject01
    support_level: 1.0           # = sim_human's exo.support_level
    device_mass: 1.8             # kg on the belt (seed 003 §II-E) = sim_human's exo.device_mass
    belt_couple: true            # = sim_human's exo.belt_couple
    force_variance: 0.01         # N^2: the simulated subject wears exactly this model
game_targets:
  ros__parameters:
    session: WE
bag_recorder:
  ros__parameters:
    session: WE
