#!/usr/bin/env bash
# The whole test suite: builds if needed, then runs every CTest test and prints the summary.
# Tests that need ../shared/data skip with a message when it is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
bash scripts/build.sh
ctest --test-dir "$build_dir" --output-on-failure -j "${JOBS:-2}"
