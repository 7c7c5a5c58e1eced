#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the reader fuzzers with clang (-fsanitize=fuzzer,address,undefined; the core libraries
# instrumented too) in their own build folder and runs each target for N seconds.
#
#   tests/fuzz/run_fuzzers.sh [SECONDS_PER_TARGET]     (default 60)
#
# Environment: MOTIONCUTS_FUZZ_BUILD (build folder, default <repo>/build-fuzz), JOBS (default 2).
# Seeds: tests/fuzz/seeds/* (links to the fixtures in tests/data, the broken corpus included).
# The growing corpus and any crash/timeout/leak artifacts stay in the build folder; every crash
# found should become a tests/data/broken fixture with its expected error.
set -euo pipefail

seconds=${1:-60}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${MOTIONCUTS_FUZZ_BUILD:-$root/build-fuzz}
jobs=${JOBS:-2}
seeds=$root/tests/fuzz/seeds

if ! command -v clang++ >/dev/null; then
    echo "run_fuzzers.sh: clang++ not found" >&2
    exit 2
fi

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
    -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined" \
    -DMOTIONCUTS_BUILD_UI=OFF -DMOTIONCUTS_BUILD_BENCHMARKS=OFF -DMOTIONCUTS_BUILD_FUZZERS=ON >"$build.configure.log" 2>&1 \
    || { cat "$build.configure.log" >&2; exit 2; }

targets=(fuzz_asf_reader fuzz_amc_reader fuzz_bvh_reader fuzz_ground_truth_reader)
cmake --build "$build" --target "${targets[@]}" -j"$jobs"

declare -A seedDirs=(
    [fuzz_asf_reader]="$seeds/asf $seeds/broken"
    [fuzz_amc_reader]="$seeds/amc $seeds/broken"
    [fuzz_bvh_reader]="$seeds/bvh $seeds/broken"
    [fuzz_ground_truth_reader]="$seeds/groundtruth $seeds/broken"
)
declare -A dicts=(
    [fuzz_asf_reader]=asf.dict
    [fuzz_amc_reader]=amc.dict
    [fuzz_bvh_reader]=bvh.dict
    [fuzz_ground_truth_reader]=ground_truth.dict
)

totalExecs=0
totalCrashes=0
summary=""
for target in "${targets[@]}"; do
    corpus=$build/fuzz/corpus/$target
    artifacts=$build/fuzz/artifacts/$target
    log=$build/fuzz/$target.log
    mkdir -p "$corpus" "$artifacts/earlier"
    # Artifacts of earlier runs are kept aside, not counted again.
    find "$artifacts" -maxdepth 1 -type f -exec mv -t "$artifacts/earlier" {} +
    echo "== $target: ${seconds}s"
    # shellcheck disable=SC2086 # seed folders are a list
    set +e
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        "$build/tests/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
        -print_final_stats=1 -artifact_prefix="$artifacts/" -dict="$root/tests/fuzz/${dicts[$target]}" \
        "$corpus" ${seedDirs[$target]} >"$log" 2>&1
    status=$?
    set -e
    execs=$(awk '/stat::number_of_executed_units/ {print $2}' "$log" | tail -1)
    execs=${execs:-0}
    crashes=$(find "$artifacts" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'timeout-*' -o -name 'leak-*' -o -name 'oom-*' \) | wc -l)
    if [ "$status" -ne 0 ] && [ "$crashes" -eq 0 ]; then
        crashes=1 # died without an artifact: count it, see the log
    fi
    totalExecs=$((totalExecs + execs))
    totalCrashes=$((totalCrashes + crashes))
    line="$target: executions=$execs crashes=$crashes corpus=$(find "$corpus" -type f | wc -l) (log: $log)"
    echo "$line"
    summary+="$line"$'\n'
    if [ "$crashes" -ne 0 ]; then
        grep -m5 -E "ERROR|SUMMARY|runtime error|Test unit written" "$log" || true
    fi
done

echo
echo "== fuzz summary (${seconds}s per target)"
printf '%s' "$summary"
echo "total executions: $totalExecs"
echo "total crashes: $totalCrashes"
[ "$totalCrashes" -eq 0 ]
