"""exo_estimation."""
