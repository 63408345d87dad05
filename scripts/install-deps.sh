#!/usr/bin/env bash
# Installs every build, test and run dependency of bgo-nav from Debian packages.
# Idempotent: packages already present are not reinstalled, and apt-get update runs only
# when something is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libompl-dev ompl-demos libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libfcl-dev libccd-dev liboctomap-dev libeigen3-dev libboost-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 sqlite3 git
  python3-matplotlib  # ompl_benchmark_statistics -p (Planner Arena plots; docs/plots.md)
  clang ccache
)
# Only for the browser test of the replay page (tests/browser) and the Slurm / GNU parallel campaign test
# (tests/cluster); those tests skip without them. `install-deps.sh --no-test-tools` leaves them out.
if [ "${1:-}" != "--no-test-tools" ]; then
  packages+=(chromium slurm-wlm munge parallel)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  sudo_cmd=""
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo_cmd apt-get update -qq
  $sudo_cmd apt-get install -y -qq "${missing[@]}"
else
  echo "install-deps: all dependencies present"
fi
