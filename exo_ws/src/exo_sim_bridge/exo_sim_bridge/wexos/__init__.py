"""Simulated W-EXOS wrist exoskeleton, subject and the assist / no-assist study (seed 001 Ch. 4)."""
