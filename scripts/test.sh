#!/usr/bin/env bash
# Usage: scripts/test.sh [--sanitize]
# Builds (Release) and runs the whole test suite with ctest.
# --sanitize: instead, builds everything with AddressSanitizer and UndefinedBehaviorSanitizer in
# build-sanitize (clang, with the libFuzzer targets) and runs the unit tests there, then each
# fuzz target for its smoke budget (ctest -L fuzz; SHELLMUSCLE_FUZZ_SMOKE_SECONDS, 15 s each).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--sanitize" ]; then
    launcher=()
    if command -v ccache > /dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
    cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
        -DSHELLMUSCLE_BUILD_FUZZERS=ON -DSHELLMUSCLE_BUILD_BENCHMARKS=OFF "${launcher[@]}"
    cmake --build build-sanitize -j "$(nproc)"
    # Debian's libraries are not instrumented; an error in them that reaches our memory stops
    # the test like one of ours
    export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:strict_string_checks=1}
    export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
    # leaks inside Debian's libraries that are not ours to fix (each with its reason)
    export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/sanitizers/lsan.supp}
    ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)" -L unit
    ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)" -L fuzz
    exit 0
fi
scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
