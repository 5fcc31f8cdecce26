#!/usr/bin/env bash
# Idempotent set-up of exo graph: venv + pinned wheels (ROS 2 Jazzy, Pinocchio, MuJoCo, ...),
# CMake export-path fix, colcon build. Each step is skipped when its inputs did not change.
# A failing step stops the script with a message naming the step.
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$top"
VENV="$top/.venv"
WS="$top/exo_ws"

step() { echo "[setup] $*"; }
fail() { echo "[setup] FAILED at step: $1" >&2; exit 1; }

find_python() {
  # Jazzy's target is Python 3.12; 3.11 wheels exist too. Prefer 3.12.
  for c in "${EXO_PYTHON:-}" python3.12 /root/.pyenv/versions/3.12*/bin/python3.12 \
           "$HOME"/.pyenv/versions/3.12*/bin/python3.12 /usr/bin/python3.12 python3.11 python3; do
    [ -n "$c" ] || continue
    if command -v "$c" >/dev/null 2>&1 || [ -x "$c" ]; then
      if "$c" -c 'import sys; sys.exit(0 if sys.version_info[:2] in ((3,12),(3,11)) else 1)' 2>/dev/null; then
        echo "$c"; return 0
      fi
    fi
  done
  return 1
}

# 1. venv
if [ ! -x "$VENV/bin/python" ]; then
  py="$(find_python)" || fail "venv: no Python 3.12 or 3.11 found (set EXO_PYTHON)"
  step "venv: creating $VENV with $py"
  "$py" -m venv "$VENV" || fail "venv: $py -m venv"
fi

# 2. wheels (pinned in requirements.lock)
deps_hash="$(cat requirements.txt requirements.lock | sha256sum | cut -c1-16)"
if [ "$(cat "$VENV/.exo-deps" 2>/dev/null)" != "$deps_hash" ]; then
  step "wheels: installing requirements.txt with the pins of requirements.lock"
  "$VENV/bin/python" -m pip install --disable-pip-version-check -q \
      -r requirements.txt -c requirements.lock || fail "wheels: pip install"
  echo "$deps_hash" > "$VENV/.exo-deps"
fi

# 3. CMake export paths of the message wheels name the wheel builder's Python (snag 1 of the notes).
if [ ! -f "$VENV/.exo-cmake-fixed" ] || [ "$VENV/.exo-deps" -nt "$VENV/.exo-cmake-fixed" ]; then
  step "cmake-paths: rewriting /opt/python/... include paths to this venv"
  inc="$("$VENV/bin/python" -c 'import sysconfig; print(sysconfig.get_path("include"))')" || fail "cmake-paths: python include"
  npinc="$("$VENV/bin/python" -c 'import numpy; print(numpy.get_include())')" || fail "cmake-paths: numpy include"
  # (no match = already rewritten: a re-run after a dependency change must not fail here)
  { grep -rlE '/opt/python/cp[0-9]+-cp[0-9]+' "$VENV/share" --include='*.cmake' 2>/dev/null || true; } | while read -r f; do
    sed -i -E "s#/opt/python/cp[0-9]+-cp[0-9]+/lib/python3\.[0-9]+/site-packages/numpy/_core/include#${npinc}#g; s#/opt/python/cp[0-9]+-cp[0-9]+/include/python3\.[0-9]+#${inc}#g" "$f"
  done || fail "cmake-paths: sed"
  touch "$VENV/.exo-cmake-fixed"
fi

# 4. colcon build (symlink install: Python edits need no rebuild; interface/packaging edits and new
#    data files (URDFs, profiles) do)
src_hash="$(cd "$WS/src" && find . -type f \( -name '*.msg' -o -name 'package.xml' -o -name 'setup.py' \
            -o -name 'setup.cfg' -o -name 'CMakeLists.txt' -o -path '*/resource/*' \
            -o -path './exo_description/urdf/*' -o -path './exo_bringup/profiles/*' -o -path './exo_viz/foxglove/*' \) -print0 | sort -z \
            | xargs -0 sha256sum | sha256sum | cut -c1-16)"
if [ "$(cat "$WS/install/.exo-src" 2>/dev/null)" != "$src_hash" ]; then
  step "colcon: building the workspace"
  # a source file removed since the last build leaves a dangling symlink in build/ or install/
  # (symlink install) that makes the next build fail: remove those first
  find "$WS/build" "$WS/install" -xtype l -delete 2>/dev/null || true
  (
    cd "$WS"
    export PATH="$VENV/bin:$PATH" AMENT_PREFIX_PATH="$VENV" CMAKE_PREFIX_PATH="$VENV" VIRTUAL_ENV="$VENV"
    colcon build --symlink-install --event-handlers console_cohesion- status- \
      --cmake-args -DBUILD_TESTING=OFF -DPython3_EXECUTABLE="$VENV/bin/python" \
      > "$WS/colcon-build.log" 2>&1
  ) || { tail -40 "$WS/colcon-build.log" >&2; fail "colcon: build (log: exo_ws/colcon-build.log)"; }
  echo "$src_hash" > "$WS/install/.exo-src"
fi

# 5. compile the estimator's and the IK's Numba kernels into their on-disk cache (so no node compiles at start-up);
#    the files hashed here are those of exo_estimation.kernel_warmup.KERNEL_MODULES (tests/test_kernel_list.py)
kdir="$WS/src/exo_estimation/exo_estimation/estimation"
ikern="$WS/src/exo_estimation/exo_estimation/kinematics/ik_kernels.py"
nkern="$WS/src/exo_estimation/exo_estimation/kinematics/normal_kernels.py"
kern_hash="$( (sha256sum "$kdir/task2_kernels.py" "$kdir/task2_frames.py" "$kdir/kinematics_kernels.py" "$ikern" "$nkern"; cat "$VENV/.exo-deps") | sha256sum | cut -c1-16)"
if [ "$(cat "$WS/install/.exo-kernels" 2>/dev/null)" != "$kern_hash" ]; then
  step "kernels: compiling the Numba kernels of the estimator and the IK (cached on disk)"
  # Numba's cache does not follow calls across modules (task2_frames and normal_kernels call
  # task2_kernels): drop these modules' cached code so that none is loaded stale after an edit
  rm -f "$kdir"/__pycache__/task2_kernels.*.nb[ic] "$kdir"/__pycache__/task2_frames.*.nb[ic] \
    "$(dirname "$nkern")"/__pycache__/normal_kernels.*.nb[ic]
  (
    # shellcheck disable=SC1091
    set +u; . "$top/tools/env.sh"
    python -m exo_estimation.kernel_warmup  # the modules of its KERNEL_MODULES, each in its own interpreter
  ) || fail "kernels: numba compilation"
  echo "$kern_hash" > "$WS/install/.exo-kernels"
fi
step "ready (source tools/env.sh to use it)"
