#!/usr/bin/env bash
# End-to-end test of scripts/cluster/slurm_campaign.sh on a single-node Slurm that this test starts and stops:
# munged with a key made here, slurmctld and slurmd (-D, in the background) from a slurm.conf in a temp folder
# (NodeName=localhost, addresses 127.0.0.1, proctrack/linuxproc and task/none: no cgroups), 4 bench shards as one
# job array, and the merged database compared with a single-process run of the same seeds: same planners, seeds,
# solved flags and path lengths (times aside). Also the GNU parallel script against the same reference.
#
# Usage: slurm_campaign_test.sh BGONAV SOURCE_DIR. Exit 77 (skipped) without slurm-wlm / munge, or when not root
# (slurmd runs jobs as their user and must be root). Everything lives in one temp folder, removed at the end.
set -euo pipefail
bgonav="$1" source="$2"
started=$(date +%s)

for tool in slurmctld slurmd sbatch sinfo munged sqlite3 ompl_benchmark_statistics; do
  if ! command -v "$tool" >/dev/null; then
    echo "SKIPPED: $tool not installed (scripts/install-deps.sh --cluster-tests installs slurm-wlm and munge)"
    exit 77
  fi
done
if [ "$(id -u)" -ne 0 ]; then echo "SKIPPED: the single-node Slurm needs root (slurmd)"; exit 77; fi

dir="$(mktemp -d /tmp/bgonav_slurm.XXXXXX)"
chmod 700 "$dir"
pids=()
cleanup() {
  # only the daemons this test started, by their process id
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  if [ "${keep:-0}" -eq 1 ]; then echo "kept $dir"; else rm -rf "$dir"; fi
}
trap cleanup EXIT
keep=1
fail() { echo "FAIL: $*"; for f in "$dir"/*.log "$dir"/campaign/slurm_*.out; do [ -f "$f" ] && { echo "--- $f"; tail -20 "$f"; }; done; exit 1; }

# munge: a fresh key and a private socket
dd if=/dev/urandom of="$dir/munge.key" bs=1024 count=1 status=none
chmod 600 "$dir/munge.key"
munged -F -f --key-file="$dir/munge.key" --socket="$dir/munge.socket" --pid-file="$dir/munged.pid" \
  --log-file="$dir/munged.log" --seed-file="$dir/munged.seed" >"$dir/munged.stderr.log" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$dir/munge.socket" ] && break; sleep 0.1; done
[ -S "$dir/munge.socket" ] || fail "munged did not start"

read -r ctld_port slurmd_port < <(python3 -c '
import socket
socks = [socket.socket() for _ in range(2)]
for s in socks: s.bind(("127.0.0.1", 0))
print(*[s.getsockname()[1] for s in socks])')
cpus=$(nproc)
mkdir -p "$dir/state" "$dir/spool"
cat > "$dir/slurm.conf" <<CONF
ClusterName=bgonavtest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge.socket
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$dir/slurm.conf"

slurmctld -D -i -f "$SLURM_CONF" >"$dir/slurmctld.stderr.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N localhost >"$dir/slurmd.stderr.log" 2>&1 &
pids+=($!)
for _ in $(seq 120); do
  state="$(timeout 5 sinfo -h -N -o %t 2>/dev/null || true)"
  [[ "$state" =~ ^(idle|mix|alloc) ]] && break
  sleep 0.5
done
[[ "${state:-}" =~ ^(idle|mix|alloc) ]] || fail "the node did not come up (sinfo: ${state:-nothing})"
echo "single-node Slurm up after $(( $(date +%s) - started )) s (slurmctld port $ctld_port, slurmd $slurmd_port)"

bench=("$source/maps/t3_bidirectional.yaml" -p rrt-connect,bgo-rrt-connect,rrt -n 12 -t 2)
campaign_start=$(date +%s)
timeout 600 "$source/scripts/cluster/slurm_campaign.sh" -n 4 -o "$dir/campaign" -b "$bgonav" -t 10 -- "${bench[@]}" \
  >"$dir/campaign.stdout.log" || fail "slurm_campaign.sh failed"
echo "Slurm campaign of 4 shards: $(( $(date +%s) - campaign_start )) s"

"$bgonav" bench "${bench[@]}" --quiet --log "$dir/single.log" >/dev/null
"$source/scripts/cluster/merge_logs.sh" "$dir/single.db" "$dir/single.log" >/dev/null

query="select p.name, r.seed, r.solved, printf('%.9f', r.solution_length) from runs r
       join plannerConfigs p on r.plannerid = p.id order by p.name, r.seed"
sqlite3 "$dir/single.db" "$query" > "$dir/single.txt"
sqlite3 "$dir/campaign/campaign.db" "$query" > "$dir/campaign.txt"
rows=$(wc -l < "$dir/single.txt")
[ "$rows" -eq 36 ] || fail "the single-process database holds $rows runs, expected 3 planners x 12"
diff "$dir/single.txt" "$dir/campaign.txt" || fail "the merged Slurm database differs from the single-process run"
echo "merged database: $rows runs (3 planners x 12 seeds), planners, seeds, solved flags and lengths as in one process"

timeout 600 "$source/scripts/cluster/parallel_campaign.sh" -n 4 -j 2 -o "$dir/parallel" -b "$bgonav" -- "${bench[@]}" \
  >/dev/null || fail "parallel_campaign.sh failed"
sqlite3 "$dir/parallel/campaign.db" "$query" > "$dir/parallel.txt"
diff "$dir/single.txt" "$dir/parallel.txt" || fail "the GNU parallel database differs from the single-process run"
echo "GNU parallel campaign: same database"

# A shard that fails fails the campaign, with its error shown, under both schedulers.
bad=("$source/maps/t3_bidirectional.yaml" -p no-such-planner -n 4 -t 1)
if timeout 300 "$source/scripts/cluster/slurm_campaign.sh" -n 2 -o "$dir/bad_slurm" -b "$bgonav" -t 5 -- "${bad[@]}" \
  >"$dir/bad_slurm.log" 2>&1; then fail "slurm_campaign.sh succeeded although every shard failed"; fi
grep -q "no-such-planner" "$dir/bad_slurm.log" || fail "slurm_campaign.sh did not show the shard's error"
if timeout 300 "$source/scripts/cluster/parallel_campaign.sh" -n 2 -o "$dir/bad_parallel" -b "$bgonav" -- "${bad[@]}" \
  >"$dir/bad_parallel.log" 2>&1; then fail "parallel_campaign.sh succeeded although every shard failed"; fi
grep -q "no-such-planner" "$dir/bad_parallel.log" || fail "parallel_campaign.sh did not show the shard's error"
echo "failing shards fail both campaigns"

keep=0
echo "slurm campaign test passed in $(( $(date +%s) - started )) s"
