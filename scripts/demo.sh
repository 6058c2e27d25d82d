#!/usr/bin/env bash
# The demo on a built-in scene: a generated facade with its ground truth, no download.
# Symmetry detection itself (pcl_symmetry_detect) joins this script when it lands (issue #5);
# until then the demo generates the scene and scores its ground truth against itself, which
# exercises the whole file contract the detector will write.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${BUILD_DIR:-build}/bin
out=${DEMO_OUTPUT:-demo_output}/facade

"$bin/pcl_symmetry_generate" facade --output "$out" --seed 1
echo "demo: scored against itself:"
"$bin/pcl_symmetry_evaluate" "$out" "$out"
echo "demo: results in $out/ (scan.pcd, symmetry.json, labels.pcd)"
