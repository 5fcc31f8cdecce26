# Simulated overhead session without exoskeleton (NE):
# game_targets -> sim_human (direct topics + MuJoCo truth) -> human_state -> torque_estimator, all recorded by bag_recorder;
# human_viz publishes /robot_description, /tf and the effort markers (watch live: exo view).
# Run: exo launch overhead_ne --duration 30    (or: exo demo)
env:
  RCUTILS_LOGGING_USE_STDOUT: "1"
  OMP_NUM_THREADS: "1"
  OPENBLAS_NUM_THREADS: "1"
nodes:
  - {package: exo_sim_bridge, executable: sim_human, name: sim_human, parameters: [params/overhead_common.yaml]}
  - {package: exo_estimation, executable: human_state, name: human_state, parameters: [params/overhead_common.yaml]}
  - {package: exo_estimation, executable: torque_estimator, name: torque_estimator, parameters: [params/overhead_common.yaml]}
  - {package: exo_control, executable: game_targets, name: game_targets, parameters: [params/overhead_common.yaml]}
  - {package: exo_viz, executable: human_viz, name: human_viz, parameters: [params/overhead_common.yaml]}
  - {package: exo_bag, executable: bag_recorder, name: bag_recorder, parameters: [params/overhead_common.yaml]}
