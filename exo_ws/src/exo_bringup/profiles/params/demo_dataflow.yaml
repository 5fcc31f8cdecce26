# Parameters of the demo data-flow profile (profiles/demo_dataflow.yaml), standard ROS 2 params YAML.
fake_imu:
  ros__parameters:
    rate_hz: 50.0               # Hz, ImuFrame publishing rate
    motion_frequency_hz: 0.5    # Hz, synthetic yaw/bob motion
    yaw_amplitude_rad: 0.3      # rad
    bob_amplitude_m: 0.05       # m
rate_listener:
  ros__parameters:
    topic: /demo/imu/frame
    message_type: exo_msgs/msg/ImuFrame
    report_period_s: 1.0        # s
