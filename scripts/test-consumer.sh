#!/usr/bin/env bash
# Installs the build tree into a temporary prefix and builds tests/consumer against it.
# Usage: test-consumer.sh <build-dir> <consumer-source-dir>
set -euo pipefail
build=$1
consumer=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release
cmake --build "$work/build" -j 2
"$work/build/consumer"
