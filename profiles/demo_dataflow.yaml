# Demo data flow: a synthetic 17-IMU publisher and a listener logging the rate it receives.
# Run: exo launch profiles/demo_dataflow.yaml   (Ctrl-C stops both)   or: exo demo
nodes:
  - package: exo_sim_bridge
    executable: fake_imu_publisher
    name: fake_imu
    parameters:
      - params/demo_dataflow.yaml
    remappings:
      - {from: imu/frame, to: /demo/imu/frame}
  - package: exo_sim_bridge
    executable: rate_listener
    name: rate_listener
    parameters:
      - params/demo_dataflow.yaml
