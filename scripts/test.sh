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

# == sanitizers and fuzzers (issue 22): a self-contained stage, skipped with BGONAV_SANITIZE=0 or without clang.
# A second build folder with clang's AddressSanitizer and UndefinedBehaviorSanitizer (clang's `undefined` includes
# float-cast-overflow, which GCC's UBSan does not check), any report fatal, runs the suite again; the same build has
# the libFuzzer targets of tests/fuzz, and each runs for BGONAV_FUZZ_SECONDS (default 20 s) from its seed corpus.
# A crash leaves its input as $sanitize/fuzz-<target>-crash-*: copy it to tests/fuzz/regressions/<target>/.
if [ "${BGONAV_SANITIZE:-1}" != 0 ] && command -v clang++ >/dev/null; then
  echo "== sanitizer build (clang, address + undefined) and fuzzers"
  sanitize="${BGONAV_SANITIZE_DIR:-$build-sanitize}"
  flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
  launcher=()
  if command -v ccache >/dev/null; then
    export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(dirname "$here")}"
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  fi
  cmake -S "$here" -B "$sanitize" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ "${launcher[@]}" \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DBGONAV_BUILD_BENCHMARKS=OFF -DBGONAV_BUILD_FUZZERS=ON >/dev/null
  cmake --build "$sanitize" -j "$(nproc)"
  (cd "$sanitize" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --output-on-failure -j "$(nproc)" -E "${BGONAV_SANITIZE_EXCLUDE:-^$}")
  for fuzzer in "$sanitize"/tests/fuzz/targets/bgonav_fuzz_*; do
    target="$(basename "$fuzzer")"
    target="${target#bgonav_fuzz_}"
    mkdir -p "$sanitize/fuzz-corpus/$target"
    if ! "$fuzzer" -max_total_time="${BGONAV_FUZZ_SECONDS:-20}" -rss_limit_mb=2048 -timeout=10 \
      -artifact_prefix="$sanitize/fuzz-$target-" "$sanitize/fuzz-corpus/$target" \
      "$here/tests/fuzz/corpus/$target" >"$sanitize/fuzz-$target.log" 2>&1; then
      tail -n 40 "$sanitize/fuzz-$target.log"
      exit 1
    fi
    echo "fuzz $target: $(grep -E '^#[0-9]+' "$sanitize/fuzz-$target.log" | tail -n 1)"
  done
fi
