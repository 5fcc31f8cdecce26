# The simulated overhead session (issues 5-7): parameters shared by profiles/overhead_ne.yaml and
# profiles/overhead_we.yaml (overhead_we.yaml adds the WE settings). One subject for everything:
# humanSubject01 (sim_human, human_state, torque_estimator, paexo_injection).
sim_human:
  ros__parameters:
    urdf: humanSubject01_48dof.urdf
    output: direct               # direct: the sim's stamps = the truth's stamps (see profiles/README.md)
    rate: 60.0
    shoe_rate: 60.0
    seed: 0                      # same seed in NE and WE: the same trials in the same order
    n_trials: 120                # built-in sequence (no game in the demo)
    duration: 0.0                # s, 0 = until stopped (exo demo sets it)
    start_delay_s: 3.0           # s of silence first: every node's endpoints matched before the data flows
    tool_mass: 0.66
    tool_length: 0.166
    noise: true
    paexo: false
human_state:
  ros__parameters:
    urdf_path: humanSubject01_48dof.urdf
    rate_hz: 60.0
    velocity_source: segments      # sim_human streams the MuJoCo segment twists and accelerations
    acceleration_source: segments  # (no filter delay); filter: the causal differentiator
torque_estimator:
  ros__parameters:
    urdf_path: humanSubject01_48dof.urdf
    session: NE
    # covariances, the tool payload (0.66 kg at [0, -0.08358834, 0] in RightHand) and the unmeasured
    # left-hand contact; relative to the working directory (the repository root; exo demo passes it absolute)
    params_file: profiles/params/overhead_estimator.yaml
bag_recorder:
  ros__parameters:
    topics: [/joint_torques, /sim/truth/joint_torques, /human_state, /xsens/imu_frame,
             /shoes/wrenches, /effort, /paexo/forces, /sim/truth/wrenches, /diagnostics,
             /game/status, /game/target]
    discovery_period: 0.2
    subject: humanSubject01
    session: NE
    profile: overhead
game_targets:
  ros__parameters:
    urdf_path: humanSubject01_48dof.urdf
    session: NE
    seed: 0
    tool_length: 0.25            # m from the wrist along -y of RightHand: sim_human's tip (0.084 + 0.166)
    tool_axis: [0.0, -1.0, 0.0]
    screen_center: [0.2701, -0.1568, 1.8479]   # m, world: the target sim_human logs at start-up (humanSubject01)
    time_scale: 0.1              # breaks between blocks 3 s instead of 30 s
    subject_height: 1.68         # m, humanSubject01 (README of the reference models): radius H/6 = 0.28 m
    start_angle_deg: 45.0        # start points at 45/135/225/315 deg (at 0 deg the forward one, 0.725 m from
                                 # the right shoulder, is beyond sim_human's reach of 0.72 m)
    trial_timeout: 8.0           # s
