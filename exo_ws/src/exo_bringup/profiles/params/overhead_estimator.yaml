# Estimator parameters of the simulated overhead session (overhead_*.yaml, torque_estimator `params_file`):
# estimator_default.yaml with the tool of sim_human (0.66 kg at the hand CoM, 0.0918 m along -y of RightHand in exoSubject01)
# and only the left hand (resting on the screen frame) as an unmeasured contact: the right hand carries the
# known tool only, so the two hand wrenches are not confounded.
estimator:
  prior_mean: 1.0e-4
  prior_cov: 1.0e4
  model_cov: 1.0e-4
  accelerometer_cov: 1.1e-3
  joint_acc_cov: 6.66e-6
  unmeasured_wrench_cov: 1.0e-6
  foot_ft_cov: [0.059, 0.059, 0.036, 2.25e-3, 2.25e-3, 5.6e-4]
  exo_force_cov: 1.0e-2
  exo_torque_cov: 1.0e-6
  payload_cov: 1.0e-4
  centroidal_cov: 1.0e-8
  unknown_wrench_prior_cov: 1.0e4
  task1_wrench_cov: 1.0e-4
  unknown_wrench_links: [LeftHand]
  payloads:
    - {link: RightHand, mass: 0.66, point: [0.0, -0.09180864, 0.0]}
