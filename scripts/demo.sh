#!/usr/bin/env bash
# The main job: the fusion scenario T6 (BGO-RRT-Connect global path + EA-DWA among two moving obstacles).
# Installs dependencies and builds first, then flies ${RUNS:-10} seeded runs (from ${SEED:-1}) and writes
# ${BGONAV_OUT_DIR:-results}/t6_fusion.json (every run) and t6_fusion.svg (the picture of the first run).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BGONAV_BUILD_DIR:-$here/build}"
bash "$here/scripts/build.sh"

out="${BGONAV_OUT_DIR:-$here/results}"
mkdir -p "$out"
echo "== flying T6 (maps/t6_fusion_dynamic.yaml): bgo-rrt-connect + ea-dwa, ${RUNS:-10} runs from seed ${SEED:-1}"
"$build/bin/bgonav" sim "$here/maps/t6_fusion_dynamic.yaml" --global bgo-rrt-connect --local ea-dwa \
  --runs "${RUNS:-10}" --seed "${SEED:-1}" --json "$out/t6_fusion.json" --svg "$out/t6_fusion.svg"
echo "== done"
echo "results (JSON): $out/t6_fusion.json"
echo "picture (SVG):  $out/t6_fusion.svg"
