# The lab session's settings (profiles/lab_suit.yaml), over ingest_default.yaml and
# estimator_default.yaml.
xsens_ingest:
  ros__parameters:
    mvn_rate_hz: 240.0
insole_ingest:
  ros__parameters:
    input_rate_hz: 1000.0
    decimation: 4                  # 1 kHz -> 250 Hz
human_state:
  ros__parameters:
    rate_hz: 240.0
    decimation: 4                  # states and torques for the frames whose sample counter is a multiple of 4: 60 Hz
    executor: events
torque_estimator:
  ros__parameters:
    urdf_path: exoSubject01
    session: NE
    # two streams, each stamped on its arrival: a suit frame and the nearest shoe sample may be a
    # few ms apart
    sync_tolerance_s: 0.02
bag_recorder:
  ros__parameters:
    # everything exo reestimate needs (the suit's segments for the IK, the shoes) and the torques
    topics: [/xsens/imu_frame, /xsens/segments, /shoes/wrenches, /human_state, /joint_states, /joint_torques,
             /estimator/wrenches, /diagnostics]
    discovery_period: 0.2
    subject: exoSubject01
    session: NE
    profile: lab
