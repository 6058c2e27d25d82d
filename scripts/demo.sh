#!/usr/bin/env bash
# The demo on a built-in scene: symmetry detection on the generated facade (a simulated
# terrestrial laser scan of a building front, 200k points), scored against its ground truth.
# No download needed.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${BUILD_DIR:-build}/bin
out=${DEMO_OUTPUT:-demo_output}/facade

"$bin/pcl_symmetry_detect" --demo facade --output "$out"
echo "demo: results in $out/ (symmetry.json, labels.pcd, instances.ply, residuals.ply; scan.pcd and truth/ are the scene)"
