#!/usr/bin/env bash
# Sets up what is missing, builds, and runs the main job: the paper's systematic evaluation and its
# household-object table, every method, trials until 3 successes (at most 4) per configuration:
#   location  (3 objects x 3 places x 3 holding ways)    -> results/location/
#   rotation  (45 degrees about the standing axis)       -> results/rotation/
#   household (the user study's ten objects)             -> results/household/
# Perception from the simulated camera (vision). About 6 minutes on 2 cores once built (5.6-5.9 on quiet
# runs of an AMD Zen 5, 660-695 episodes, 7.1 on a loaded one; each suite prints its estimate for the machine when it starts). Each folder gets summary.md, summary.csv,
# comparison.csv (each method against yang2021), configurations.csv and one JSON per episode; rerun to resume.
# Then results/report/: report.md and the figures (scripts/report.py). Extra arguments go to every `handover bench` (e.g. --jobs 4).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh"
for suite in location rotation household; do
  "$here/build/bin/handover" bench --suite "$suite" --trials 4 --successes 3 --out "$here/results/$suite" "$@"
done
for suite in location rotation household; do cat "$here/results/$suite/summary.md"; echo; done
# Figures, Table I and the paper's numbers beside ours: results/report/ (report.md and PNGs).
/usr/bin/python3 "$here/scripts/report.py" "$here/results"
