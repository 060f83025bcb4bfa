#!/usr/bin/env bash
# Usage: scripts/test.sh [--sanitize | --fuzz-smoke]
# Builds (Release) and runs the whole test suite with ctest.
# --sanitize: instead, builds everything with AddressSanitizer and UndefinedBehaviorSanitizer in
# build-sanitize (clang, with the libFuzzer targets) and runs the unit tests there, then each
# fuzz target for its smoke budget (ctest -L fuzz; SHELLMUSCLE_FUZZ_SMOKE_SECONDS, 15 s each).
# --fuzz-smoke: instead, builds only the libFuzzer targets (and the instrumented libraries they
# link) in build-sanitize and fuzzes each for its smoke budget: the part of --sanitize that fits
# CI's time.
set -euo pipefail
cd "$(dirname "$0")/.."
configure_sanitized() {
    launcher=()
    if command -v ccache > /dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
    cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
        -DSHELLMUSCLE_BUILD_FUZZERS=ON -DSHELLMUSCLE_BUILD_BENCHMARKS=OFF "${launcher[@]}"
    # leaks inside Debian's libraries that are not ours to fix (each with its reason)
    export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/sanitizers/lsan.supp}
}
if [ "${1:-}" = "--fuzz-smoke" ]; then
    configure_sanitized
    cmake --build build-sanitize -j "$(nproc)" --target fuzz_targets
    ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)" -L fuzz
    exit 0
fi
if [ "${1:-}" = "--sanitize" ]; then
    configure_sanitized
    cmake --build build-sanitize -j "$(nproc)"
    # Debian's libraries are not instrumented; an error in them that reaches our memory stops
    # the test like one of ours
    export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:strict_string_checks=1}
    export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
    ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)" -L unit
    ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)" -L fuzz
    exit 0
fi
scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
