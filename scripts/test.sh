#!/usr/bin/env bash
# Build and run the whole test suite: release build (warnings as errors),
# then again under AddressSanitizer + UndefinedBehaviorSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh

echo "== meson test (release, -Werror)"
meson test -C build --print-errorlogs

echo "== meson test (AddressSanitizer + UndefinedBehaviorSanitizer)"
if [ ! -f build-asan/build.ninja ]; then
  meson setup build-asan -Dbuildtype=debug -Dwerror=true -Db_sanitize=address,undefined \
    -Db_lundef=false >/dev/null
fi
ninja -C build-asan
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  meson test -C build-asan --print-errorlogs --timeout-multiplier 4
