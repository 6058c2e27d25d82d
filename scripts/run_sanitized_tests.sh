#!/usr/bin/env bash
# The parser tests under AddressSanitizer + UndefinedBehaviorSanitizer (issue #8): configures
# ${FUZZ_BUILD_DIR:-build-fuzz-clang} with Clang and -DPCL_SYMMETRY_BUILD_FUZZERS=ON, builds only
# fuzz/'s targets (the parser sources as a small library, the fuzz harnesses and sanitized
# copies of the reader / symmetry.json / config / .psym tests), then runs ctest -L sanitized.
# The library itself is not built: a fully sanitized build is -DPCL_SYMMETRY_SANITIZE=ON
# (fuzz/README.md).
#
#   bash scripts/run_sanitized_tests.sh              build and test
#   bash scripts/run_sanitized_tests.sh --build-only build (scripts/run_fuzzers.sh uses this)
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${FUZZ_BUILD_DIR:-build-fuzz-clang}

# -O1 -g without NDEBUG: fast enough to fuzz, readable stacks, and Eigen's asserts stay on.
CC=clang CXX=clang++ cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DPCL_SYMMETRY_BUILD_FUZZERS=ON -DPCL_SYMMETRY_BUILD_TESTS=OFF -DPCL_SYMMETRY_BUILD_APPS=OFF \
  -DPCL_SYMMETRY_BUILD_EXAMPLES=OFF -DPCL_SYMMETRY_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build "$build_dir" -j "${JOBS:-2}" --target pcl_symmetry_fuzzers
if [ "${1:-}" = "--build-only" ]; then
  exit 0
fi

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
ctest --test-dir "$build_dir" -L sanitized --output-on-failure -j "${JOBS:-2}"
