# Source this file (bash) to use the built workspace: venv, ROS 2 Jazzy, exo packages.
_exo_top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export VIRTUAL_ENV="$_exo_top/.venv"
export PATH="$VIRTUAL_ENV/bin:$PATH"
export AMENT_PREFIX_PATH="$VIRTUAL_ENV${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}"
# shellcheck disable=SC1091
# colcon's setup scripts read unset variables: relax `set -u` around them, then restore it
case $- in *u*) _exo_u=1; set +u ;; *) _exo_u=0 ;; esac
source "$_exo_top/exo_ws/install/local_setup.bash"
[ "$_exo_u" = 1 ] && set -u
unset _exo_u
# node executables (what `ros2 run` would find) on PATH, for scripts and tests
for _d in "$_exo_top"/exo_ws/install/*/; do _p="$(basename "$_d")"; [ -d "$_d/lib/$_p" ] && PATH="$_d/lib/$_p:$PATH"; done; unset _p
export PATH
unset _d
export ROS_AUTOMATIC_DISCOVERY_RANGE="${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}"
export RCUTILS_COLORIZED_OUTPUT=0
export PYTHONUNBUFFERED=1
# one BLAS thread per process: on 2 cores, OpenBLAS threads made the small sparse solves of the
# estimator up to 10x slower (nodes run in parallel processes anyway)
export OPENBLAS_NUM_THREADS="${OPENBLAS_NUM_THREADS:-1}"
unset _exo_top
