#!/usr/bin/env bash
# Usage: scripts/fuzz.sh TARGET SECONDS [libFuzzer flags...]
# Builds the libFuzzer target fuzz_TARGET (TARGET: trc marker_csv excitation_csv mot osim vtp ply obj
# model_json muscle_json png) in the instrumented build folder build-sanitize (clang, ASan +
# UBSan, see cmake/ShellMuscleSanitizers.cmake) and fuzzes it for SECONDS, starting from its
# seeds and growing its corpus in build-sanitize/tests/fuzz/corpus/TARGET. A crash, leak, hang
# (10 s for one input) or out-of-memory (2 GB) stops it with the input saved as
# build-sanitize/tests/fuzz/fuzz_TARGET-<kind>-<hash>; copy that into
# tests/fuzz/regressions/TARGET/ once fixed, so that fuzz_replay.TARGET keeps it fixed.
set -euo pipefail
if [ $# -lt 2 ]; then
    sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'
    exit 2
fi
target=$1
seconds=$2
shift 2
cd "$(dirname "$0")/.."
launcher=()
if command -v ccache > /dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
    -DSHELLMUSCLE_BUILD_FUZZERS=ON -DSHELLMUSCLE_BUILD_BENCHMARKS=OFF "${launcher[@]}" > /dev/null
cmake --build build-sanitize --target "fuzz_$target" -j "$(nproc)"
fuzz=build-sanitize/tests/fuzz
mkdir -p "$fuzz/corpus/$target"
# leaks inside Debian's libraries that are not ours to fix (each with its reason)
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/sanitizers/lsan.supp}
exec "build-sanitize/bin/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$fuzz/fuzz_$target-" "$@" \
    "$fuzz/corpus/$target" "$fuzz/seeds/$target"
