# The torque estimator's covariances (peer defaults, docs/models/estimator.md) as a standard ROS 2
# parameter file: `torque_estimator --ros-args --params-file estimator_default.yaml`,
# `exo estimate CASE --params estimator_default.yaml`, `exo reestimate BAG --params ...`.
# The names, units and ranges are those the node declares (`ros2 param describe`-style text in
# its ParameterDescriptors; estimation/params.py).
torque_estimator:
  ros__parameters:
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
    unknown_wrench_links: [LeftHand, RightHand]
    payload_links: [RightHand]
    payload_masses: [0.66]
    payload_points: [0.0, 0.0, -0.05]
