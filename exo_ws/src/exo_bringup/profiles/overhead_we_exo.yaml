# Simulated overhead session with another exoskeleton (WE): as overhead_we.yaml, the subject wearing
# the device of params/overhead_we_exo.yaml (exo_model: pam by default; sees, cam, paexo), exo_injection
# -> exo/wrenches (LinkWrenches on the links the device loads), the estimator in session WE on it.
# Run: exo launch overhead_we_exo --duration 30    (another device: change exo_model in both sections)
env:
  RCUTILS_LOGGING_USE_STDOUT: "1"
  OMP_NUM_THREADS: "1"
  OPENBLAS_NUM_THREADS: "1"
nodes:
  - {package: exo_sim_bridge, executable: sim_human, name: sim_human, parameters: [params/overhead_common.yaml, params/overhead_we_exo.yaml]}
  - {package: exo_estimation, executable: human_state, name: human_state, parameters: [params/overhead_common.yaml]}
  - {package: exo_control, executable: exo_injection, name: exo_injection, parameters: [params/overhead_we_exo.yaml]}
  - {package: exo_estimation, executable: torque_estimator, name: torque_estimator, parameters: [params/overhead_common.yaml, params/overhead_we_exo.yaml]}
  - {package: exo_control, executable: game_targets, name: game_targets, parameters: [params/overhead_common.yaml, params/overhead_we_exo.yaml]}
  - {package: exo_viz, executable: human_viz, name: human_viz, parameters: [params/overhead_common.yaml]}
  - {package: exo_bag, executable: bag_recorder, name: bag_recorder, parameters: [params/overhead_common.yaml, params/overhead_we_exo.yaml]}
