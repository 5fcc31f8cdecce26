# Demo data flow: a synthetic 17-IMU publisher and a listener logging the rate it receives.
# Run: exo launch demo_dataflow   (Ctrl-C stops both)
nodes:
  - package: exo_bringup
    executable: fake_imu_publisher
    name: fake_imu
    parameters:
      - params/demo_dataflow.yaml
    remappings:
      - {from: imu/frame, to: /demo/imu/frame}
  - package: exo_bringup
    executable: rate_listener
    name: rate_listener
    parameters:
      - params/demo_dataflow.yaml
