#!/usr/bin/env bash
# The same campaign as slurm_campaign.sh on one workstation: GNU parallel runs the N shards of `bgonav bench`
# (-j JOBS at a time, default: one per core), then the logs are merged into one Planner Arena database.
#
# Usage: parallel_campaign.sh -n SHARDS -o OUTDIR [-j JOBS] [-b BGONAV] [-- BENCH ARGS...]
#   e.g. parallel_campaign.sh -n 8 -j 2 -o campaign -- maps/t3_bidirectional.yaml -p rrt-connect -n 200
# Writes OUTDIR/shard_I.log, OUTDIR/parallel.joblog and OUTDIR/campaign.db; non-zero exit when a shard failed.
set -euo pipefail

usage() { sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/campaign_common.sh"
campaign_parse "j" "$@"
jobs="${opt[j]:-}"
command -v parallel >/dev/null || { echo "parallel_campaign.sh: GNU parallel not found (Debian: parallel)" >&2; exit 1; }

jobs_arg=()
[ -n "$jobs" ] && jobs_arg=(-j "$jobs")
# --halt now,fail=1: the first failed shard stops the campaign (its error is on stderr)
# parallel runs its command through the shell: every argument is quoted once here
bench="$(printf '%q ' "$bgonav" bench "${bench_args[@]}")"
seq 0 $((shards - 1)) | parallel --will-cite --halt now,fail=1 "${jobs_arg[@]}" --joblog "$out/parallel.joblog" \
  "$bench --quiet --shard {}/$shards --log $(printf '%q' "$out")/shard_{}.log" >/dev/null
campaign_merge
