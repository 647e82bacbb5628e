# Shared by scripts/demo, scripts/test and scripts/bench: set up, configure and build.
# Usage: source scripts/common.sh; valvemap_build BUILD_DIR [cmake args...]
# builds everything, or only the targets in the array build_targets when a script sets it.
set -euo pipefail
VALVEMAP_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
JOBS=${VALVEMAP_JOBS:-2}
build_targets=()

valvemap_build() {
  local build_dir=$1; shift
  "$VALVEMAP_ROOT/scripts/setup"
  cmake -S "$VALVEMAP_ROOT" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
  if [ ${#build_targets[@]} -gt 0 ]; then
    cmake --build "$build_dir" -j"$JOBS" --target "${build_targets[@]}"
  else
    cmake --build "$build_dir" -j"$JOBS"
  fi
}
