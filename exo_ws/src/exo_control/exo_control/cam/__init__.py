"""The cam shoulder exoskeleton of seed 002 (Lo Piccolo): shoulder rhythm (eq. 2.2-2.6), the
spatial cam with compression springs (Ch. 4), McKibben muscles in the Sarosi form (eq. 5.2,
``actuators.mckibben``) and the pulley-cable variant (Ch. 6.3)."""
