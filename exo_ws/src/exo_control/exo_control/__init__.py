"""exo_control."""
