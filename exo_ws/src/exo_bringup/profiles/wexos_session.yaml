# Simulated W-EXOS Flight Simulator session: device + subject, assistive controller, game.
# Run: exo launch wexos_session
nodes:
  - package: exo_sim_bridge
    executable: sim_wexos
    name: sim_wexos
    parameters: [params/wexos_sim.yaml]
  - package: exo_control
    executable: wexos_assistance
    name: wexos_assistance
    parameters: [params/wexos_assistance.yaml]
  - package: exo_control
    executable: flight_game
    name: flight_game
    parameters: [params/wexos_flight_game.yaml]
