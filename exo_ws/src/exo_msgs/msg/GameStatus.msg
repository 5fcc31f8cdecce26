# Game status: segments every recording into sessions, blocks and trials.

uint8 PHASE_IDLE=0                       # before the session starts
uint8 PHASE_START=1                      # moving to / waiting at the start point
uint8 PHASE_REACH=2                      # reaching toward the target
uint8 PHASE_HOLD=3                       # on target, holding (2 s in the overhead task)
uint8 PHASE_BREAK=4                      # break between blocks
uint8 PHASE_DONE=5                       # session finished

uint8 RESULT_NONE=0
uint8 RESULT_HIT=1
uint8 RESULT_MISS=2                      # first contact outside the target (then adjust until hit)
uint8 RESULT_TIMEOUT=3                   # target never reached within the trial timeout

std_msgs/Header header
string game                              # "overhead" or "flight"
string session                           # "NE" or "WE" (overhead), "assist" / "no_assist" (flight)
uint32 block                             # 1-based block number (0 before the first)
uint32 trial                             # 1-based trial number within the block
uint8 phase
uint8 result                             # result of the current/last trial
uint32 target_id
float64 trial_time                       # s since the trial started
