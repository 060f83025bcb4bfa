#!/usr/bin/env bash
# Fails when a tracked C++ file differs from what .clang-format asks for.
# Usage: check-format.sh [source-dir]
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
    mapfile -t files < <(git ls-files -co --exclude-standard '*.cpp' '*.h' '*.hpp')
else
    mapfile -t files < <(find shellmuscle bodies controllers examples tests -name '*.cpp' -o -name '*.h')
fi
bad=0
for f in "${files[@]}"; do
    [ -f "$f" ] || continue
    if ! clang-format --dry-run -Werror "$f" > /dev/null 2>&1; then
        echo "needs clang-format: $f"
        bad=1
    fi
done
[ "$bad" -eq 0 ] && echo "clang-format: ${#files[@]} files clean"
exit "$bad"
