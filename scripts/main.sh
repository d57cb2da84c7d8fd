#!/usr/bin/env bash
# Sets up what is missing, builds, and runs the main job: the paper's handover-location benchmark
# (3 objects x 3 places x 3 holding ways, every method, trials until 3 successes with a cap of 4),
# about 10 minutes on 2 cores. Writes results/location/ (summary.md, summary.csv, configurations.csv,
# one JSON per episode); rerun to resume. Extra arguments go to `handover bench`.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh"
"$here/build/bin/handover" bench --suite location --trials 4 --successes 3 --out "$here/results/location" "$@"
cat "$here/results/location/summary.md"
