"""The stack-of-tasks MAP whole-body joint-torque estimator (seed 003 §II-B..D, §IV, §V).

Modules: `params` (covariances), `frame` (one frame of measurements), `kinematics_terms`
(per-frame transforms and velocity products), `task1` (external wrenches from the centroidal
constraint), `task2` (the sparse MAP), `payload`, `metrics` (effort eq. 18-19, eq. 17),
`task2_tree` (the same MAP by block elimination along the kinematic tree: the production solver;
`task2` keeps the assembled sparse matrix + SuperLU as the reference), `estimator` (the two tasks
together), `case_io`, `case_generator`, `batch` (`exo estimate`).
No ROS imports here.
"""
