# The simulated overhead session: parameters shared by overhead_ne.yaml and overhead_we.yaml
# (overhead_we.yaml adds the WE settings). One subject for everything: the project's exoSubject01
# (exo_description; 1.68 m, 62.2 kg) for sim_human, human_state, torque_estimator, paexo_injection.
sim_human:
  ros__parameters:
    urdf: exoSubject01
    output: direct               # direct: the sim's stamps = the truth's stamps (see profiles/README.md)
    rate: 60.0
    shoe_rate: 60.0
    seed: 0                      # same seed in NE and WE: the same trials in the same order
    n_trials: 120                # built-in sequence (no game in the demo)
    duration: 0.0                # s, 0 = until stopped (exo demo sets it)
    start_delay_s: 3.0           # s of silence first: every node's endpoints matched before the data flows
    wait_for_nodes: human_state,torque_estimator,bag_recorder  # then silent until each subscribes (at most 30 s)
    tool_mass: 0.66
    tool_length: 0.158            # m, grip (exoSubject01 hand CoM, 0.0918 m from the wrist) to tip: tip 0.25 m from the wrist
    noise: true
    exo_model: ""                # no exoskeleton (NE); overhead_we.yaml: paexo
human_state:
  ros__parameters:
    urdf_path: exoSubject01
    rate_hz: 60.0
    velocity_source: segments      # sim_human streams the MuJoCo segment twists and accelerations
    acceleration_source: segments  # (no filter delay); filter: the causal differentiator
torque_estimator:
  ros__parameters:
    urdf_path: exoSubject01
    session: NE
    # the peer covariances (estimator_default.yaml) with the tool of sim_human (0.66 kg at the hand
    # CoM, 0.0918 m along -y of RightHand in exoSubject01) and only the left hand (resting on the
    # screen frame) as an unmeasured contact: the right hand carries the known tool only, so the
    # two hand wrenches are not confounded
    accelerometer_cov: 1.1e-3
    joint_acc_cov: 6.66e-6
    foot_ft_cov: [0.059, 0.059, 0.036, 2.25e-3, 2.25e-3, 5.6e-4]
    exo_force_cov: 1.0e-2
    unknown_wrench_links: [LeftHand]
    payload_links: [RightHand]
    payload_masses: [0.66]
    payload_points: [0.0, -0.09180864, 0.0]
bag_recorder:
  ros__parameters:
    # everything exo reestimate needs (/xsens/segments for human_state's IK) and the analysis reads
    topics: [/joint_torques, /sim/truth/joint_torques, /human_state, /xsens/imu_frame, /xsens/segments,
             /shoes/wrenches, /effort, /paexo/forces, /sim/truth/wrenches, /diagnostics,
             /game/status, /game/target,
             # the subject for Foxglove / RViz / exo view --bag (human_viz) and the forces it draws
             /robot_description, /tf, /viz/markers, /estimator/wrenches, /exo/wrenches]
    discovery_period: 0.2
    subject: exoSubject01
    session: NE
    profile: overhead
human_viz:
  ros__parameters:
    urdf_path: exoSubject01        # the estimator's model: /tf is its forward kinematics
    tf_rate_hz: 30.0               # half the 60 Hz suit: smooth in Foxglove, half the decoding and kinematics
    markers_rate_hz: 20.0
game_targets:
  ros__parameters:
    urdf_path: exoSubject01
    session: NE
    seed: 0
    tool_length: 0.25            # m from the wrist along -y of RightHand: sim_human's tip (0.0918 + 0.158)
    tool_axis: [0.0, -1.0, 0.0]
    screen_center: [0.3125, -0.2176, 1.8887]   # m, world: the target sim_human logs at start-up (exoSubject01)
    time_scale: 0.1              # breaks between blocks 3 s instead of 30 s
    subject_height: 1.68         # m, exoSubject01: radius H/6 = 0.28 m
    start_angle_deg: 45.0        # start points at 45/135/225/315 deg (at 0 deg the forward one may lie
                                 # beyond the simulated arm's reach)
    trial_timeout: 8.0           # s
