#!/usr/bin/env bash
# Sets up what is missing (Debian packages, build) and runs the whole test suite with ctest.
#   scripts/test.sh          Release build in build/
#   scripts/test.sh --asan   AddressSanitizer + UndefinedBehaviorSanitizer build in build-asan/
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build_dir="$here/build"
[ "${1:-}" = "--asan" ] && build_dir="$here/build-asan"
"$here/scripts/setup.sh" "$@"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0}  # leaks in Mesa's llvmpipe are not ours
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)"
