"""exo_sim_bridge."""
