#!/usr/bin/env bash
# Quick start: install the Debian packages, build, and run the demo on a built-in scene.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh >/dev/null
echo "quickstart: build finished in ${BUILD_DIR:-build}/"
bash scripts/demo.sh
