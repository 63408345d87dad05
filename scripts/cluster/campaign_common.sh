# Shared by slurm_campaign.sh and parallel_campaign.sh (sourced): their common options and the merge at the end.
# The sourcing script defines usage().

declare -A opt
# campaign_parse EXTRA ARGS...: reads -n SHARDS, -o OUTDIR, -b BGONAV, the single-letter options listed in EXTRA
# (values into opt[letter]) and, after --, the bench arguments (into bench_args). Checks them, resolves bgonav to a
# path and OUTDIR to an absolute folder (created).
campaign_parse() {
  local extra="$1" name
  name="$(basename "$0")"
  shift
  shards="" out="" bgonav="bgonav" bench_args=()
  while [ $# -gt 0 ]; do
    case "$1" in
      -n) shards="$2"; shift 2 ;;
      -o) out="$2"; shift 2 ;;
      -b) bgonav="$2"; shift 2 ;;
      --) shift; bench_args=("$@"); break ;;
      -h|--help) usage ;;
      -?)
        if [[ "$extra" == *"${1#-}"* ]] && [ $# -ge 2 ]; then opt[${1#-}]="$2"; shift 2
        else echo "$name: unknown or incomplete option $1" >&2; usage; fi ;;
      *) echo "$name: unexpected $1 (bench arguments go after --)" >&2; usage ;;
    esac
  done
  if ! [[ "$shards" =~ ^[1-9][0-9]*$ ]] || [ -z "$out" ] || [ ${#bench_args[@]} -eq 0 ]; then usage; fi
  bgonav="$(command -v "$bgonav" || true)"
  [ -x "$bgonav" ] || { echo "$name: bgonav not found; pass -b PATH" >&2; exit 1; }
  mkdir -p "$out"
  out="$(cd "$out" && pwd)"
}

# campaign_merge: OUTDIR/shard_0.log .. shard_{N-1}.log into OUTDIR/campaign.db.
campaign_merge() {
  local logs=() i
  for ((i = 0; i < shards; i++)); do logs+=("$out/shard_$i.log"); done
  "$(dirname "${BASH_SOURCE[0]}")/merge_logs.sh" "$out/campaign.db" "${logs[@]}"
}
