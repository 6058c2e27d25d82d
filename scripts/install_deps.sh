#!/usr/bin/env bash
# Installs the Debian bookworm packages pcl_symmetry builds and tests with. Idempotent:
# packages already present are left alone, and apt-get runs only when something is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libpcl-dev libflann-dev libeigen3-dev libboost-graph-dev libvtk9-dev
  nlohmann-json3-dev libnanoflann-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
  # Image reading and writing (pcl_symmetry/src/image): libpng and libjpeg(-turbo)
  libpng-dev libjpeg-dev
  # The .psym format's entropy coder (filters/src/psym_coding.cpp): xz
  liblzma-dev
  xvfb xauth
  # Clang and its sanitizer / libFuzzer runtimes: scripts/run_sanitized_tests.sh, run_fuzzers.sh
  clang libclang-rt-14-dev
)

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$package")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  sudo="sudo"
fi
echo "install_deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
