"""PAM shoulder exoskeleton (seed 000, Paterna): shoulder gravity torque (eq. 1.4-1.8), McKibben
force law (eq. 1.9, ``actuators.mckibben``), pulley transmission of Config. A (eq. 2.1-2.4) and the
supply-pressure optimisation (eq. 2.5)."""
