#!/usr/bin/env bash
#SBATCH --job-name=handover-sweep
#SBATCH --cpus-per-task=2
# One shard of a `handover sweep` per array task (--array=1-N): submit with scripts/slurm/submit_sweep.sh,
# which sets HANDOVER (the program), SPEC, OUT (a folder every node sees) and SHARDS (N).
set -euo pipefail
: "${HANDOVER:?}" "${SPEC:?}" "${OUT:?}" "${SHARDS:?}" "${SLURM_ARRAY_TASK_ID:?not an array task}"
exec "$HANDOVER" sweep --spec "$SPEC" --out "$OUT" --shard "$SLURM_ARRAY_TASK_ID/$SHARDS" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet
