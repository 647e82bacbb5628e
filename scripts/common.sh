# Shared by scripts/demo, scripts/test and scripts/bench: set up, configure and build.
# Usage: source scripts/common.sh; valvemap_build BUILD_DIR [cmake args...]
# builds everything, or only the targets in the array build_targets when a script sets it.
set -euo pipefail
VALVEMAP_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
JOBS=${VALVEMAP_JOBS:-2}
build_targets=()

# A build cache when ccache is installed (its own directory, ~/.cache/ccache, unless CCACHE_DIR
# says otherwise; CCACHE_DISABLE=1 switches it off). The base directory lets checkouts at
# different paths share the libraries' entries.
compiler_launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$VALVEMAP_ROOT}
  compiler_launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi

valvemap_build() {
  local build_dir=$1; shift
  "$VALVEMAP_ROOT/scripts/setup"
  cmake -S "$VALVEMAP_ROOT" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "${compiler_launcher[@]}" \
    "$@" >/dev/null
  if [ ${#build_targets[@]} -gt 0 ]; then
    cmake --build "$build_dir" -j"$JOBS" --target "${build_targets[@]}"
  else
    cmake --build "$build_dir" -j"$JOBS"
  fi
}
