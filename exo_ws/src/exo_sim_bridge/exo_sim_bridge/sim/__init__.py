"""The simulated subject of the overhead task with an independent MuJoCo ground truth.

Modules: ``subject`` (the MuJoCo model with the suit's and shoes' sensor sites and the tool),
``mujoco_prep`` (URDF -> MjSpec), ``mj_state`` (Pinocchio <-> MuJoCo conventions),
``task_geometry`` / ``min_jerk`` / ``overhead_motion`` (the prescribed motion of seed 003 §III),
``truth`` (mj_inverse, feet split, sensor readings), ``noise``, ``exo_loads`` (PAEXO),
``session`` (offline recording and the estimator case export), ``streamer`` (online, for the
``sim_human`` node), ``shoe_layout``.
"""
