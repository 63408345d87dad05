#!/usr/bin/env bash
# Runs a `bgonav bench` campaign as one Slurm job array: shard I of N is array task I (`--shard I/N`), each
# writing its own OMPL log; sbatch --wait blocks until every task has ended, then the logs are merged into one
# Planner Arena database (merge_logs.sh).
#
# Usage: slurm_campaign.sh -n SHARDS -o OUTDIR [-b BGONAV] [-p PARTITION] [-t MINUTES] [-- BENCH ARGS...]
#   BENCH ARGS are those of `bgonav bench` without --log and --shard, e.g.
#   slurm_campaign.sh -n 16 -o campaign -- maps/t3_bidirectional.yaml -p rrt-connect,bgo-rrt-connect -n 1000
# Writes OUTDIR/shard_I.log, OUTDIR/slurm_I.out and OUTDIR/campaign.db. Exit status non-zero when a shard failed
# (its Slurm output is printed) or the merge failed.
set -euo pipefail

usage() { sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/campaign_common.sh"
campaign_parse "pt" "$@"
partition="${opt[p]:-}" minutes="${opt[t]:-60}"
command -v sbatch >/dev/null || { echo "slurm_campaign.sh: sbatch not found (Debian: slurm-client)" >&2; exit 1; }

# The job script: each array task runs its shard; the bench arguments are passed through quoted.
job="$out/campaign_job.sh"
{
  echo '#!/usr/bin/env bash'
  echo 'set -euo pipefail'
  printf 'exec %q bench' "$bgonav"
  printf ' %q' "${bench_args[@]}"
  printf ' --quiet --shard "${SLURM_ARRAY_TASK_ID}/%d" --log %q/shard_"${SLURM_ARRAY_TASK_ID}".log\n' "$shards" "$out"
} > "$job"
chmod +x "$job"

args=(--array "0-$((shards - 1))" --wait --job-name bgonav-campaign --time "$minutes"
      --output "$out/slurm_%a.out" --chdir "$PWD" --ntasks 1)
[ -n "$partition" ] && args+=(--partition "$partition")
echo "slurm_campaign.sh: submitting $shards shards"
status=0
sbatch "${args[@]}" "$job" || status=$?

missing=0
for ((i = 0; i < shards; i++)); do
  if [ ! -s "$out/shard_$i.log" ]; then
    echo "slurm_campaign.sh: shard $i wrote no log; its output:" >&2
    cat "$out/slurm_$i.out" >&2 2>/dev/null || true
    missing=1
  fi
done
if [ "$status" -ne 0 ] || [ "$missing" -ne 0 ]; then
  echo "slurm_campaign.sh: the job array failed (sbatch status $status)" >&2
  exit 1
fi
campaign_merge
