"""SEES, the passive shoulder-elbow exoskeleton of seed 001 Ch. 3 (Vazzoler): 6-DoF kinematics
(5 shoulder + 1 elbow), gravity torques, 1-DoF and 3-DoF spring balancers (linear, torsional),
the spring-parameter optimisation over a movement, and the device applied to the human."""
