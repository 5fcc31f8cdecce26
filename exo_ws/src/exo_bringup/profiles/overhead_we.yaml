# Simulated overhead session with PAEXO (WE): as overhead_ne.yaml, the simulated subject
# wearing PAEXO, paexo_injection -> paexo/forces, the estimator in session WE.
# Run: exo launch overhead_we --duration 30    (or: exo demo)
env:
  RCUTILS_LOGGING_USE_STDOUT: "1"
  OMP_NUM_THREADS: "1"
  OPENBLAS_NUM_THREADS: "1"
nodes:
  - {package: exo_sim_bridge, executable: sim_human, name: sim_human, parameters: [params/overhead_common.yaml, params/overhead_we.yaml]}
  - {package: exo_estimation, executable: human_state, name: human_state, parameters: [params/overhead_common.yaml]}
  - {package: exo_control, executable: paexo_injection, name: paexo_injection, parameters: [params/overhead_we.yaml]}
  - {package: exo_estimation, executable: torque_estimator, name: torque_estimator, parameters: [params/overhead_common.yaml, params/overhead_we.yaml]}
  - {package: exo_control, executable: game_targets, name: game_targets, parameters: [params/overhead_common.yaml, params/overhead_we.yaml]}
  - {package: exo_viz, executable: human_viz, name: human_viz, parameters: [params/overhead_common.yaml]}
  - {package: exo_bag, executable: bag_recorder, name: bag_recorder, parameters: [params/overhead_common.yaml, params/overhead_we.yaml]}
