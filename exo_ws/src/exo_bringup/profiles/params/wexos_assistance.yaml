# wexos_assistance with the simulated device (sim_wexos): seed 001 §4.5.2.4 gains; the
# friction compensation is set to the simulated device's law (the seed's K_f values belong
# to the real device and would over-compensate the simulated one).
wexos_assistance:
  ros__parameters:
    mode: assist
    kp_j1_nm_per_deg: 0.016
    kp_j2_nm_per_unit: 0.010
    assist_saturation_nm: 2.0
    k_f1: [0.004, 0.001, 0.001]
    k_f2: [0.004, 0.001, 0.001]
    v_ft_deg_s: [0.7, 11.0, 11.0]
    stale_timeout_s: 0.1
    joint_torque_limit_nm: [6.38, 2.24, 2.24]
