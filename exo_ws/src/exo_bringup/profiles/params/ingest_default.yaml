# Sensor ingestion and human state: xsens_ingest, insole_ingest, human_state.
# Run: xsens_ingest --ros-args --params-file profiles/params/ingest_default.yaml  (same for the others)
# Feed with: fake_mvn_sender --port 9763 --rate 240 --duration 10
xsens_ingest:
  ros__parameters:
    source: udp                    # udp | mvnx
    bind_address: 127.0.0.1        # MVN Network Streamer target; 0.0.0.0 to receive from another PC
    port: 9763                     # MVN default
    mvnx_file: ""                  # with source: mvnx
    replay_speed: 1.0              # 1 = the file's rate, 0 = as fast as possible
    character_id: 0
    expected_types: ""             # "" = learned from the stream; e.g. "02,21,22,23"
    quat_tolerance: 0.001          # |norm - 1| accepted (then normalized)
    mvn_rate_hz: 240.0             # stamps: t0 + (sample - sample0) / rate
    stamp_mode: sample_counter     # sample_counter | time_code
    gyro_source: auto              # auto | tracker (type-23 68-byte gyro) | segment (type-22 rotated)
    imu_topic: xsens/imu_frame
    segments_topic: xsens/segments
    queue_depth: 1000
    diagnostic_period_s: 1.0
insole_ingest:
  ros__parameters:
    source: udp                    # udp | csv | fake
    urdf_path: exoSubject01        # the shoe sensor poses: the model's <foot>_<sensor>_ft frames
    bind_address: 127.0.0.1
    port: 9764                     # line protocol "FTS seq t foot sensor fx fy fz tx ty tz"
    csv_file: ""
    csv_rate_hz: 1000.0            # 0 = as fast as possible
    fake_rate_hz: 1000.0
    fake_mass_kg: 75.0
    fake_duration_s: 0.0           # 0 = until stopped
    input_rate_hz: 1000.0
    lowpass_cutoff_hz: 0.0         # 0 = off; causal Butterworth
    lowpass_order: 2
    decimation: 1                  # keep 1 sample in N (e.g. 4: 1 kHz -> 250 Hz)
    LeftFoot_front_xyz: [0.11, 0.0, -0.09]     # m, foot frame
    LeftFoot_rear_xyz: [-0.02, 0.0, -0.09]
    RightFoot_front_xyz: [0.11, 0.0, -0.09]
    RightFoot_rear_xyz: [-0.02, 0.0, -0.09]
    LeftFoot_front_rpy: [0.0, 0.0, 0.0]        # rad
    LeftFoot_rear_rpy: [0.0, 0.0, 0.0]
    RightFoot_front_rpy: [0.0, 0.0, 0.0]
    RightFoot_rear_rpy: [0.0, 0.0, 0.0]
    queue_depth: 1000
    diagnostic_period_s: 1.0
human_state:
  ros__parameters:
    urdf_path: exoSubject01
    use_gyros: true
    velocity_source: gyros         # gyros (+ type-22 for the other segments) | segments (type-22 for all, else gyros)
    acceleration_source: segments  # segments (type-21/22 accelerations, no delay; per frame the filter
                                   # when a message has none) | filter (causal, delay below)
    max_wait_frames: 10            # segments frames queued while their ImuFrame is late
    executor: events               # events (rclpy's EventsExecutor: half the CPU, docs/graph.md) | single (debugging)
    rate_hz: 240.0                 # MVN rate: filter delay (accel_window - 1) / 2 / rate_hz
    accel_window: 5                # 5 -> 8.33 ms at 240 Hz
    ik_tolerance: 1.0e-7           # rad
    ik_max_iterations: 30
    segment_calibration_rpy: [0.0] # [0.0] = identity; else 69 values (23 x rpy, MVN segment ID order)
    segments_topic: xsens/segments
    imu_topic: xsens/imu_frame
    state_topic: human_state
    joint_states_topic: joint_states
    queue_depth: 1000
    diagnostic_period_s: 1.0
