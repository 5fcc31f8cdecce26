#!/usr/bin/env bash
# Runs the whole suite: the unit tests of every package and the cross-package tests in tests/.
# Then (full runs only, i.e. without arguments) the self-containment check: the core unit tests
# and a short demo with the optional third-party data hidden (EXO_DATA_DIR pointing at an empty
# folder), so that a dependency on data outside the clone fails here even where the data exists.
set -uo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$top"
# shellcheck disable=SC1091
source tools/env.sh
# Debian's headless Chromium for the browser tests of `exo view` (skipped when present)
tools/ensure_chromium.sh || exit 1
python -m pytest "$@"
rc=$?
if [ "$rc" -eq 5 ]; then echo "run_tests: pytest collected no test" >&2; exit 1; fi
[ "$rc" -eq 0 ] || exit "$rc"
[ "$#" -eq 0 ] || exit 0

empty="$(mktemp -d)"
trap 'rm -rf "$empty"' EXIT
echo "run_tests: self-containment check (EXO_DATA_DIR=$empty: no optional data)"
export EXO_DATA_DIR="$empty"
unset EXO_HUMAN_MODELS
python -m pytest -q -p no:randomly \
  exo_ws/src/exo_description/test exo_ws/src/exo_estimation/test exo_ws/src/exo_control/test \
  exo_ws/src/exo_sim_bridge/test/test_sim_session.py tests/test_self_contained.py \
  || { echo "run_tests: FAILED: the core tests need data outside the clone" >&2; exit 1; }
if ! exo demo --duration 5 --out "$empty/demo" > "$empty/demo.log" 2>&1; then
  tail -30 "$empty/demo.log" >&2
  # the nodes' own output (their tracebacks, stack dumps) is in each session's launch.log: show
  # its end and keep the whole folder, so that a failure seen once can be diagnosed
  kept="$(mktemp -d "${TMPDIR:-/tmp}/exo-selfcheck-failed.XXXXXX")"
  cp -r "$empty/." "$kept/"
  for launch_log in "$kept"/demo/*/launch.log; do
    [ -f "$launch_log" ] || continue
    echo "run_tests: --- the last 40 lines of $launch_log" >&2
    tail -40 "$launch_log" >&2
  done
  echo "run_tests: FAILED: exo demo without the optional data (its folder is kept in $kept)" >&2
  exit 1
fi
tail -3 "$empty/demo.log"
echo "run_tests: self-containment check passed"
