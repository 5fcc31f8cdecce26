"""Human kinematics from the suit (seed 003 §III-A): inverse kinematics, joint rates, filters."""
