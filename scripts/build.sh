#!/usr/bin/env bash
# Configures and builds bgo-nav (Release) into ${BGONAV_BUILD_DIR:-build}. Installs dependencies first.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$here/scripts/install-deps.sh"
build="${BGONAV_BUILD_DIR:-$here/build}"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$build" -j "$(nproc)"
