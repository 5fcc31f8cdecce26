#!/usr/bin/env bash
# Runs the whole suite: the unit tests of every package and the cross-package tests in tests/.
set -uo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$top"
# shellcheck disable=SC1091
source tools/env.sh
python -m pytest "$@"
rc=$?
if [ "$rc" -eq 5 ]; then echo "run_tests: pytest collected no test" >&2; exit 1; fi
exit "$rc"
