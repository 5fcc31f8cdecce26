"""The input of the `exo reestimate` tests: a simulated NE session bag and a parameter file."""
from __future__ import annotations

from pathlib import Path

from exo_sim_bridge.sim.bag_export import write_simulated_bag

PARAMS = "human_state:\n  ros__parameters:\n    rate_hz: 60.0\n"


def simulated_input(d: Path, seconds: float, seed: int) -> int:
    """`d/in` (a simulated NE bag of `seconds`) and `d/p.yaml` (human_state at 60 Hz); the number
    of frames written."""
    (d / "p.yaml").write_text(PARAMS)
    return write_simulated_bag(d / "in", seconds, seed=seed, session="NE")
