#!/usr/bin/env bash
# The test command: installs dependencies, builds, runs every unit test with ctest, then installs the
# package into a scratch prefix and builds and runs a separate consumer project against it.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BGONAV_BUILD_DIR:-$here/build}"
bash "$here/scripts/build.sh"

echo "== consumer project against the installed package"
prefix="$build/install-test"
rm -rf "$prefix" "$build/consumer"
cmake --install "$build" --prefix "$prefix" >/dev/null
cmake -S "$here/tests/consumer" -B "$build/consumer" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build/consumer" -j "$(nproc)" >/dev/null
"$build/consumer/consumer"

echo "== unit tests"
cd "$build"
ctest --output-on-failure -j "$(nproc)"
