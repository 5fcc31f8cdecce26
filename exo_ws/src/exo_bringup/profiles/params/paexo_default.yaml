# paexo_injection (exo_control): PAEXO support forces (seed 003 §II-E, §IV-A/B).
# Run: paexo_injection --ros-args --params-file profiles/params/paexo_default.yaml
paexo_injection:
  ros__parameters:
    urdf_path: exoSubject02
    table_right_csv: ""            # per-subject CSV (beta_deg,F_RSRF_N,F_RHF_N); "" = default model
    table_left_csv: ""             # (beta_deg,F_RSLF_N,F_RHF_N)
    support_level: 1.0             # lever-arm setting, 1 = nominal
    force_variance: 4.0            # N^2, isotropic, propagated to the 6x6 wrench covariance
    device_mass: 0.0               # kg carried by the hip belt (PAEXO: 1.8)
    belt_couple: true              # the belt carries the couple keeping the weightless device in equilibrium
                                   # (false: seed 003's pure forces; exo_control/paexo/forces.py)
    belt_torque_variance: -1.0     # (N m)^2 on the belt torque block; < 0: force_variance x 0.5^2 m^2
    queue_depth: 1000              # reliable human_state / paexo/forces queues (as human_state publishes)
    bracelet_right: [0.0, -0.18, 0.0]   # m, RightUpperArm frame
    bracelet_left: [0.0, 0.18, 0.0]     # m, LeftUpperArm frame
    belt_point: [-0.09, 0.0, 0.06]      # m, Pelvis frame
    default_arm_mass: 3.635        # kg (Winter 0.050 x 72.7 kg)
    default_arm_com_distance: 0.27 # m
    diagnostic_period_s: 1.0
