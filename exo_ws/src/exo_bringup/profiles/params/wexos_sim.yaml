sim_wexos:
  ros__parameters:
    rate_hz: 100.0
    subject: true
    subject_seed: 0
    command_timeout_s: 0.2
