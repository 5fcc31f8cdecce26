# sim_human (exo_sim_bridge): the simulated subject of the overhead task (seed 003 §III) with a
# MuJoCo ground truth. Run: sim_human --ros-args --params-file <exo_bringup share>/profiles/params/sim_human.yaml
sim_human:
  ros__parameters:
    urdf: exoSubject01
    output: direct               # direct (xsens/imu_frame, xsens/segments, shoes/wrenches) or udp
    rate: 60.0                   # Hz, Xsens suit (seed 003 §III-A)
    shoe_rate: 60.0              # Hz, integer multiple of rate (the real shoes: 1000)
    seed: 0                      # trial order, posture variation and sensor noise
    n_trials: 120                # built-in sequence (5 blocks x 24, no breaks) until a game/target arrives; then holds
    duration: 0.0                # s, 0 = until stopped
    tool_mass: 0.66              # kg (power drill)
    tool_length: 0.158           # m, grip (hand centre of mass, 0.0918 m from the wrist in exoSubject01) to tip
                                 # along the hand axis: tip 0.25 m from the wrist, as game_overhead.yaml
    left_hand_force: [0.0, 0.0, 15.0]   # N, world: the screen frame supports the left hand
    posture_variation: 0.05      # rad, trunk and head joint offsets per 4 s
    sway_amplitude: 0.01         # m, pelvis sway (0.2 Hz)
    reach_duration: 0.8          # s, minimum-jerk reach
    noise: true                  # default noise models (exo_sim_bridge/sim/noise.py)
    exo_model: ""                # WE session: paexo, pam, sees or cam (exo_control.exo_model) acts on the subject;
                                 # "" = NE. The model's parameters as exo.<field> (defaults: the seed's device), e.g.
    # exo:
    #   device_mass: 1.8         # kg (PAEXO on the hip belt, seed 003 §II-E; profiles/params/overhead_we.yaml)
    #   belt_couple: true        # the belt carries the device's equilibrium couple (exo_control/paexo/forces.py)
    mvn_host: 127.0.0.1
    mvn_port: 9763               # xsens_ingest
    shoe_host: 127.0.0.1
    shoe_port: 9764              # insole_ingest
    imu_topic: xsens/imu_frame
    segments_topic: xsens/segments
    shoes_topic: shoes/wrenches
    target_topic: game/target
    truth_torques_topic: sim/truth/joint_torques
    truth_wrenches_topic: sim/truth/wrenches
