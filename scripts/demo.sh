#!/usr/bin/env bash
# The main job: the fusion scenario T6 (BGO-RRT-Connect global path + EA-DWA among two moving obstacles).
# Writes results/t6_fusion.json and results/t6_fusion.svg. Installs dependencies and builds first.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BGONAV_BUILD_DIR:-$here/build}"
bash "$here/scripts/build.sh" >/dev/null
out="${BGONAV_OUT_DIR:-$here/results}"
mkdir -p "$out"
"$build/bin/bgonav" sim "$here/maps/t6_fusion_dynamic.yaml" --global bgo-rrt-connect --local ea-dwa \
  --runs "${RUNS:-10}" --seed "${SEED:-1}" --json "$out/t6_fusion.json" --svg "$out/t6_fusion.svg"
echo "wrote $out/t6_fusion.json and $out/t6_fusion.svg"
