"""How every exo graph node process runs: `run_node` (node_runner.py) and the ROS domain
reservation of tests and benchmarks (domain.py)."""
