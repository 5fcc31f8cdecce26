"""Games: the overhead pointing task (seed 003 §III) and the W-EXOS Flight Simulator."""
