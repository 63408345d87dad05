#!/usr/bin/env bash
# The test command: installs dependencies, builds, installs the package into a scratch prefix and builds and
# runs a separate consumer project against it, then runs every test with ctest.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BGONAV_BUILD_DIR:-$here/build}"
bash "$here/scripts/build.sh"

prefix="$build/install-test"
echo "== installing the package into $prefix"
rm -rf "$prefix" "$build/consumer"
cmake --install "$build" --prefix "$prefix" >/dev/null
echo "== consumer project (tests/consumer) against the installed package"
cmake -S "$here/tests/consumer" -B "$build/consumer" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build/consumer" -j "$(nproc)"
"$build/consumer/consumer"

echo "== unit tests (ctest, $(nproc) jobs)"
cd "$build"
ctest --output-on-failure -j "$(nproc)"
