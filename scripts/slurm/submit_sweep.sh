#!/usr/bin/env bash
# A `handover sweep` on a Slurm cluster: a job array with one shard per task, then a merge job that
# waits for all of them (afterok) and writes OUT/sweep.csv and OUT/report/.
#   scripts/slurm/submit_sweep.sh SPEC OUT SHARDS [--wait] [SBATCH OPTION...]
# OUT must be on storage every node sees (and the program, built here, must run there). Options after
# the shard count go to both sbatch calls (e.g. --partition=cpu --time=02:00:00); --wait blocks until the
# merge has finished and exits non-zero if it failed. Logs: OUT/slurm/. HANDOVER overrides the program.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
[ $# -ge 3 ] || { sed -n 2,8p "$0" >&2; exit 2; }
spec=$(realpath "$1"); out=$(realpath -m "$2"); shards=$3; shift 3
[ -f "$spec" ] || { echo "$0: SPEC $spec: no such file" >&2; exit 2; }
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "$0: SHARDS '$shards': expected a whole number >= 1" >&2; exit 2; }
wait_for=0
extra=()
for a in "$@"; do
  if [ "$a" = "--wait" ]; then wait_for=1; else extra+=("$a"); fi
done
handover=${HANDOVER:-$here/build/bin/handover}
[ -x "$handover" ] || { echo "$0: $handover: not built (scripts/setup.sh)" >&2; exit 2; }
# Check the spec here, before anything is queued: a malformed one exits 2 naming the key.
"$handover" sweep --spec "$spec" --out "$out" --dry-run
mkdir -p "$out/slurm"
rm -f "$out/sweep.csv" "$out/sweep.merged"  # the merge writes both anew: their presence says it succeeded
export HANDOVER="$handover" SPEC="$spec" OUT="$out" SHARDS="$shards" REPORT="$here/scripts/sweep_report.py"
array=$(sbatch --parsable --array="1-$shards" --output="$out/slurm/shard-%a.out" --export=ALL "${extra[@]}" \
  "$here/scripts/slurm/sweep.sbatch")
array=${array%%;*}
merge=$(sbatch --parsable --dependency="afterok:$array" --kill-on-invalid-dep=yes --output="$out/slurm/merge.out" \
  --export=ALL "${extra[@]}" "$here/scripts/slurm/merge.sbatch")
merge=${merge%%;*}
echo "submit_sweep.sh: shards: job array $array (1-$shards); merge: job $merge; logs in $out/slurm/"
[ "$wait_for" -eq 1 ] || exit 0
# No accounting daemon is assumed (sacct may not answer): poll the queue until it answers that both are
# gone (a query that fails, e.g. a controller busy for a moment, is retried).
failed=0
while :; do
  if queue=$(squeue -h -j "$array,$merge" 2>/dev/null); then
    [ -n "$queue" ] || break
    failed=0
  elif [ $((failed += 1)) -ge 120 ]; then
    echo "submit_sweep.sh: squeue has failed for 2 minutes; the jobs may still run (squeue -j $array,$merge)" >&2
    exit 1
  fi
  sleep 1
done
if [ -f "$out/sweep.csv" ] && [ -f "$out/sweep.merged" ]; then
  echo "submit_sweep.sh: merged: $out/sweep.csv"
  exit 0
fi
echo "submit_sweep.sh: the sweep did not merge; see $out/slurm/" >&2
exit 1
