# WE session with any exoskeleton model (after overhead_common.yaml): the simulated subject wears
# the model (sim_human exo_model, its parameters as exo.<field>), exo_injection computes the same
# model from the estimated state (its parameters un-prefixed; both default to the seed's device),
# the estimator takes exo/wrenches. Keep the two exo_model values equal.
sim_human:
  ros__parameters:
    exo_model: pam               # paexo, pam, sees, cam
exo_injection:
  ros__parameters:
    exo_model: pam               # = sim_human's exo_model
    urdf_path: exoSubject01
    force_variance: 0.01         # N^2: the simulated subject wears exactly this model
torque_estimator:
  ros__parameters:
    session: WE
    exo_topic: exo/wrenches      # exo_injection's LinkWrenches (exo_type auto: LinkWrenches)
game_targets:
  ros__parameters:
    session: WE
bag_recorder:
  ros__parameters:
    session: WE
    topics: [/joint_torques, /sim/truth/joint_torques, /human_state, /xsens/imu_frame, /xsens/segments,
             /shoes/wrenches, /effort, /exo/wrenches, /sim/truth/wrenches, /diagnostics,
             /game/status, /game/target]
