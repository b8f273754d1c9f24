#!/usr/bin/env bash
# Build and run the whole test suite: release build (warnings as errors),
# then again under AddressSanitizer + UndefinedBehaviorSanitizer. Ends with
# one line "N passed, N failed" over every assertion of both runs.
set -uo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh || exit 1
rc=0

echo "== meson test (release, -Werror)"
meson test -C build --print-errorlogs || rc=1

echo "== meson test (AddressSanitizer + UndefinedBehaviorSanitizer)"
if [ ! -f build-asan/build.ninja ]; then
  meson setup build-asan -Dbuildtype=debug -Dwerror=true -Db_sanitize=address,undefined \
    -Db_lundef=false >/dev/null || exit 1
fi
ninja -C build-asan || exit 1
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  meson test -C build-asan --print-errorlogs --timeout-multiplier 4 || rc=1

echo "== summary (assertions, both runs)"
python3 scripts/summarize.py build/meson-logs/testlog.json build-asan/meson-logs/testlog.json
exit $rc
