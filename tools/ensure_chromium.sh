#!/usr/bin/env bash
# Test set-up: Debian's headless Chromium for the browser tests of `exo view` (tests/test_view_browser.py).
# Idempotent: nothing is done when /usr/bin/chromium runs. Otherwise `apt-get install chromium`
# (as root, or through sudo). A browser downloaded by a test tool (playwright install) is not used:
# playwright-python drives this system Chromium (executable_path=/usr/bin/chromium).
# EXO_NO_CHROMIUM_INSTALL=1 skips the install (the browser tests then skip with a reason).
set -uo pipefail
CHROMIUM="${EXO_CHROMIUM:-/usr/bin/chromium}"
if [ -x "$CHROMIUM" ] && "$CHROMIUM" --version >/dev/null 2>&1; then
  exit 0
fi
if [ "${EXO_NO_CHROMIUM_INSTALL:-0}" = 1 ]; then
  echo "[test set-up] chromium: not installed (EXO_NO_CHROMIUM_INSTALL=1): browser tests will be skipped" >&2
  exit 0
fi
SUDO=""
[ "$(id -u)" = 0 ] || SUDO="sudo -n"
echo "[test set-up] chromium: installing Debian's chromium for the browser tests (apt-get)"
export DEBIAN_FRONTEND=noninteractive
if ! $SUDO apt-get install -y -q chromium >/tmp/exo-chromium-apt.log 2>&1; then
  $SUDO apt-get update -q >>/tmp/exo-chromium-apt.log 2>&1
  $SUDO apt-get install -y -q chromium >>/tmp/exo-chromium-apt.log 2>&1 \
    || { tail -20 /tmp/exo-chromium-apt.log >&2; echo "[test set-up] FAILED: apt-get install chromium" >&2; exit 1; }
fi
"$CHROMIUM" --version
