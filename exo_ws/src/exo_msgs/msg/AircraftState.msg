# Aircraft of the W-EXOS Flight Simulator game (seed 001 §4.5.2). Game plane: x east, y north,
# z up; positions in game units (1 unit = 1 m of the virtual world).

std_msgs/Header header
geometry_msgs/Point position
float64 heading                          # rad, in the horizontal plane, from +x toward +y
float64 roll                             # rad (from J1, PS)
float64 pitch                            # rad (from J2, RUD)
float64 speed                            # units/s, constant
