"""Passive actuators shared by the devices: McKibben muscles (seed 000 eq. 1.9, seed 002 eq. 5.2)
and springs (seed 001 §3.4)."""
