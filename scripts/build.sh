#!/usr/bin/env bash
# Configures and builds bgo-nav (Release) into ${BGONAV_BUILD_DIR:-build}. Installs dependencies first.
# Extra arguments go to the configure step, e.g. -DBGONAV_BUILD_BENCHMARKS=OFF.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BGONAV_BUILD_DIR:-$here/build}"

echo "== installing dependencies (scripts/install-deps.sh)"
bash "$here/scripts/install-deps.sh"

# ccache (installed by install-deps.sh) makes a rebuild of unchanged sources cheap; paths below the clone's parent
# folder are hashed relative to it, so two clones of the repository share the cache.
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(dirname "$here")}"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi

echo "== configuring $build (Release)"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "$@"

# The libraries, the tool, the test programs and the benchmarks: what `make help` lists, less its own
# housekeeping targets and the per-file object targets.
targets="$(cmake --build "$build" --target help 2>/dev/null | sed -n 's/^\.\.\. \([^ ]*\).*/\1/p' |
  grep -c -v -E '^(all|clean|depend|edit_cache|rebuild_cache|install.*|list_install_components|test)$|\.(o|i|s)$' ||
  true)"
echo "== building ($targets targets, $(nproc) jobs; the first build compiles everything)"
cmake --build "$build" -j "$(nproc)"
echo "== built: $build/bin/bgonav"
