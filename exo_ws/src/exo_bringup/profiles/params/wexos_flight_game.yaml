flight_game:
  ros__parameters:
    rate_hz: 50.0
    session: assist
    n_targets: 20
    seed: 0
    hit_radius: 8.0
    speed: 10.0
