#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ (Clang, ASan + UBSan) and runs each for a bounded
# time on its seed corpus and regression inputs, FUZZ_JOBS (default 2) harnesses at a time.
# Fails when any harness finds something: the input is kept as
# <artifacts>/<harness>/crash-* (or leak-, timeout-, oom-); fuzz/README.md says what next.
#
#   bash scripts/run_fuzzers.sh                    every harness, FUZZ_SECONDS (default 40) each
#   bash scripts/run_fuzzers.sh xyz psym           only these
#   FUZZ_SECONDS=600 bash scripts/run_fuzzers.sh   a longer run
#
# FUZZ_BUILD_DIR (default build-fuzz-clang) is shared with scripts/run_sanitized_tests.sh. New
# corpus entries go to a scratch directory, never to fuzz/corpus/ (add good ones by hand).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${FUZZ_BUILD_DIR:-build-fuzz-clang}
seconds=${FUZZ_SECONDS:-40}
jobs=${FUZZ_JOBS:-2}
artifacts=${FUZZ_ARTIFACTS:-$build_dir/fuzz-artifacts}
harnesses=("$@")
if [ ${#harnesses[@]} -eq 0 ]; then
  harnesses=(xyz off obj stl ply pcd symmetry_json detection_config psym png jpeg)
fi

FUZZ_BUILD_DIR="$build_dir" bash scripts/run_sanitized_tests.sh --build-only

work=$(mktemp -d "${TMPDIR:-/tmp}/pcl_symmetry_fuzz.XXXXXX")
trap 'rm -rf "$work"' EXIT
# Leaks are findings too; so is a reader that needs more than 1 GB for an input of 8 KB.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

# fuzz <name>: one harness; its exit status goes to $work/<name>.status.
fuzz () {
  local name=$1
  local inputs=("fuzz/corpus/$name")
  [ -d "fuzz/regressions/$name" ] && inputs+=("fuzz/regressions/$name")
  local options=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=1024 -max_len=8192
                 -print_final_stats=1 -artifact_prefix="$artifacts/$name/")
  [ -f "fuzz/dict/$name.dict" ] && options+=(-dict="fuzz/dict/$name.dict")
  mkdir -p "$work/$name" "$artifacts/$name"
  local status=0
  "$build_dir/fuzz/fuzz_$name" "${options[@]}" "$work/$name" "${inputs[@]}" \
    > "$work/$name.log" 2>&1 || status=$?
  echo "$status" > "$work/$name.status"
}

for name in "${harnesses[@]}"; do
  [ -x "$build_dir/fuzz/fuzz_$name" ] || { echo "run_fuzzers: no harness fuzz_$name" >&2; exit 2; }
done
echo "run_fuzzers: ${harnesses[*]}: $seconds s each, $jobs at a time"
running=0
for name in "${harnesses[@]}"; do
  if [ "$running" -ge "$jobs" ]; then
    wait -n
    running=$(( running - 1 ))
  fi
  fuzz "$name" &
  running=$(( running + 1 ))
done
wait

failed=()
for name in "${harnesses[@]}"; do
  log="$work/$name.log"
  if [ "$(cat "$work/$name.status")" = "0" ]; then
    echo "run_fuzzers: fuzz_$name clean: $(awk '/stat::number_of_executed_units/ {print $2}' "$log") runs," \
         "$(awk '/stat::new_units_added/ {print $2}' "$log") new corpus entries"
  else
    echo "run_fuzzers: fuzz_$name FOUND A PROBLEM; its log:" >&2
    grep -v -e '^#[0-9]' -e 'NEW_FUNC' -e '^INFO:' "$log" | tail -60 >&2
    failed+=("$name")
  fi
done
if [ ${#failed[@]} -ne 0 ]; then
  echo "run_fuzzers: findings in ${failed[*]}; inputs in $artifacts/<harness>/" >&2
  exit 1
fi
echo "run_fuzzers: ${#harnesses[@]} harnesses clean"
