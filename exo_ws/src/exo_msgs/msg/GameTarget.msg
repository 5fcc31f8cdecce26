# The current target of a game: the overhead pointing task (seed 003 §III) or the W-EXOS
# Flight Simulator (seed 001 §4.5.2).

std_msgs/Header header
string game                              # "overhead" or "flight"
uint32 target_id                         # increasing id within the session
geometry_msgs/Point position             # m, world frame (overhead: screen centre; flight: game plane)
float64 radius                           # m, hit radius (overhead: target diameter / 2)
geometry_msgs/Point start_point          # m, world: where the movement starts (overhead only)
uint32 start_index                       # 0..3, which of the 4 start points (overhead only)
