#!/usr/bin/env bash
#SBATCH --job-name=handover-sweep-merge
#SBATCH --cpus-per-task=1
# After every shard (submit_sweep.sh makes it depend on the array): OUT/sweep.csv from the shards'
# episodes (runs nothing; fails if one is missing), then the sweep report if Debian's matplotlib is there.
set -euo pipefail
: "${HANDOVER:?}" "${SPEC:?}" "${OUT:?}" "${REPORT:?}"
rm -f "$OUT/sweep.merged"
"$HANDOVER" sweep --spec "$SPEC" --out "$OUT" --merge --quiet
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  /usr/bin/python3 "$REPORT" "$OUT"
else
  echo "merge.sbatch: no python3-matplotlib on this node: run scripts/sweep_report.py $OUT where it is" >&2
fi
touch "$OUT/sweep.merged"  # what submit_sweep.sh --wait looks for: the merge and its report both done
