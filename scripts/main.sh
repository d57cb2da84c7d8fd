#!/usr/bin/env bash
# Sets up what is missing and runs the main job. For now: renders the default scene's RGBD frame
# (colour, depth, segmentation, camera calibration) into results/render/.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh"
"$here/build/bin/handover" render --out "$here/results/render"
