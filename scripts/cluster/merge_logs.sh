#!/usr/bin/env bash
# Merges OMPL benchmark logs (the shards of one `bgonav bench` campaign) into one Planner Arena database with
# OMPL's ompl_benchmark_statistics, which reads several logs into one database.
# Usage: merge_logs.sh DATABASE LOG...
set -euo pipefail
if [ $# -lt 2 ]; then echo "usage: merge_logs.sh DATABASE LOG..." >&2; exit 2; fi
db="$1"; shift
stats="$(command -v ompl_benchmark_statistics || command -v ompl_benchmark_statistics.py || true)"
[ -n "$stats" ] || { echo "merge_logs.sh: ompl_benchmark_statistics not found (Debian: ompl-demos)" >&2; exit 1; }
for log in "$@"; do [ -s "$log" ] || { echo "merge_logs.sh: $log is missing or empty" >&2; exit 1; }; done
rm -f "$db"
"$stats" "$@" -d "$db" >/dev/null
echo "merge_logs.sh: $# logs merged into $db"
