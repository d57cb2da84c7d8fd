#!/usr/bin/env bash
# The Slurm scripts on a one-node cluster this test starts itself: a sweep submitted as a 3-task job
# array plus its merge equals the same sweep run unsharded on this machine.
#   tests/slurm/one_node_sweep.sh HANDOVER_BINARY
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
handover=$(realpath "$1")
work=$(mktemp -d /tmp/handover_slurm_test.XXXXXX)
cluster="$work/cluster"
cleanup() { "$here/scripts/slurm/one_node_cluster.sh" stop "$cluster" || true; rm -rf "$work"; }
trap cleanup EXIT
# Ports of its own: a machine may run a real Slurm on the defaults.
export HANDOVER_SLURMCTLD_PORT=16817 HANDOVER_SLURMD_PORT=16818
eval "$("$here/scripts/slurm/one_node_cluster.sh" start "$cluster")"

cat > "$work/spec.yaml" <<'SPEC'
scenarios: [location_pepper_bottle_center_lying]
methods: [yang2021]
seeds: [1, 2]
perception: oracle
grid:
  rmpflow.max_speed: [0.2, 0.29]
SPEC
"$handover" sweep --spec "$work/spec.yaml" --out "$work/local" --jobs 2 --quiet
HANDOVER="$handover" "$here/scripts/slurm/submit_sweep.sh" "$work/spec.yaml" "$work/cluster_out" 3 --wait --cpus-per-task=1

fail() { echo "FAIL: $*" >&2; ls -R "$work/cluster_out" >&2 || true; cat "$work/cluster_out/slurm/"*.out >&2 || true; exit 1; }
for i in 1 2 3; do [ -f "$work/cluster_out/sweep.shard-$i-of-3.csv" ] || fail "shard $i wrote no csv"; done
cmp "$work/local/sweep.csv" "$work/cluster_out/sweep.csv" || fail "the merged sweep differs from the unsharded one"
[ "$(wc -l < "$work/cluster_out/sweep.csv")" -eq 5 ] || fail "expected a header and 4 rows"
[ -f "$work/cluster_out/report/sweep.md" ] || fail "the merge job wrote no report"
echo "PASS: 3 shards on Slurm merged into the unsharded sweep ($(($(wc -l < "$work/local/sweep.csv") - 1)) rows)"
