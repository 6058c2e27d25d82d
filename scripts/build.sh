#!/usr/bin/env bash
# Configures and builds pcl_symmetry (Release) into ${BUILD_DIR:-build} with 2 jobs.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release \
  -DPCL_SYMMETRY_BUILD_APPS=ON -DPCL_SYMMETRY_BUILD_TESTS=ON -DPCL_SYMMETRY_BUILD_EXAMPLES=ON "$@"
cmake --build "$build_dir" -j "${JOBS:-2}"
