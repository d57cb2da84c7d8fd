#!/usr/bin/env bash
# The example mesh objects (a ring as OBJ, a mug as PLY, a tool as STL) in every holding way, with both
# perceptions and both motions, 3 seeds: the README's table in "Objects from mesh files".
#   scripts/mesh_examples.sh OUT    (writes OUT/objects and OUT/runs, prints the table; resumable)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:?usage: scripts/mesh_examples.sh OUT}
bin="$here/build/bin/handover"
mkdir -p "$out/objects"
"$bin" example-object --shape ring --format obj --out "$out/objects" > /dev/null
"$bin" example-object --shape mug --format ply --out "$out/objects" > /dev/null
"$bin" example-object --shape tool --format stl --out "$out/objects" > /dev/null
scenarios="ring_upright ring_side ring_below mug_below mug_body tool_upright tool_handle tool_lying"
for s in $scenarios; do for p in oracle vision; do for m in mpc yang2021; do for seed in 1 2 3; do
  [ -f "$out/runs/${s}_${p}_${m}_$seed/episode.json" ] || echo "$s $p $m $seed"
done; done; done; done | xargs -r -P "$(nproc)" -L 1 sh -c \
  '"$0" run --scenario "$1/objects/$2.yaml" --perception "$3" --method "$4" --seed "$5" --out "$1/runs/$2_$3_$4_$5" > /dev/null || [ $? -eq 1 ]' \
  "$bin" "$out"
/usr/bin/env python3 - "$out/runs" $scenarios <<'PY'
import collections, json, pathlib, sys
runs, scenarios = pathlib.Path(sys.argv[1]), sys.argv[2:]
cols = [(p, m) for p in ("oracle", "vision") for m in ("mpc", "yang2021")]
print("| scenario | " + " | ".join(f"{p} {m}" for p, m in cols) + " |")
print("|---|" + "---|" * len(cols))
for s in scenarios:
    out = []
    for p, m in cols:
        eps = [json.loads(f.read_text()) for f in sorted(runs.glob(f"{s}_{p}_{m}_*/episode.json"))]
        ok = sum(e["success"] for e in eps)
        fails = collections.Counter(e["failure"] for e in eps if not e["success"])
        out.append(f"{ok}/{len(eps)}" + (" (" + ", ".join(f"{k} {v}" for k, v in sorted(fails.items())) + ")" if fails else ""))
    print(f"| {s} | " + " | ".join(out) + " |")
PY
