# game_targets (exo_control): the overhead pointing task of seed 003 §III.
# Run: game_targets --ros-args --params-file profiles/params/game_overhead.yaml
game_targets:
  ros__parameters:
    urdf_path: exoSubject02
    session: NE                  # NE or WE
    seed: 0                      # trial order (numpy default_rng)
    subject_height: 1.793        # m (start-point circle radius = height / 6); seed 003 mean
    start_angle_deg: 45.0        # azimuth of the first start point from world +x (45/135/225/315 deg)
    tool_length: 0.25            # m from the wrist along tool_axis (RightHand frame)
    tool_axis: [0.0, -1.0, 0.0]
    trial_timeout: 20.0          # s
    hold_time: 2.0               # s on target
    break_time: 30.0             # s between blocks
    time_scale: 1.0              # multiplies the breaks (< 1 for tests)
    contact_tolerance: 0.02      # m, |z_tip - z_screen|
    start_tolerance: 0.03        # m, horizontal
    start_dwell: 0.5             # s at the start point before the target appears
    tick_rate_hz: 20.0
    # screen_center: [x, y, z]   # m, world; unset = calibrated from the model at the first state
