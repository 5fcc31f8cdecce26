# WE session overrides (after overhead_common.yaml): the simulated subject wears PAEXO, the
# estimator takes paexo/forces as wrench measurements.
sim_human:
  ros__parameters:
    paexo: true
    paexo_support_level: 1.0
torque_estimator:
  ros__parameters:
    session: WE
paexo_injection:
  ros__parameters:
    urdf_path: /work/shared/reference/human-gazebo/humanSubject01_48dof.urdf
    support_level: 1.0
    force_variance: 0.01         # N^2: the simulated subject wears exactly this model
game_targets:
  ros__parameters:
    session: WE
bag_recorder:
  ros__parameters:
    session: WE
