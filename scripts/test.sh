#!/usr/bin/env bash
# Build and run the whole test suite: release build (warnings as errors),
# then again under AddressSanitizer + UndefinedBehaviorSanitizer, then a
# bounded libFuzzer run (FUZZ_SECONDS, default 90; FUZZ_SECONDS=0 skips it).
# Ends with one line "N passed, N failed" over every assertion of both runs
# (the fuzz run counts as one: passed without a crash).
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
# The mutation test checks outputs, which the release run covers with its
# full sample; under the sanitizers a smaller sample looks for memory errors.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
MUTATION_SAMPLE=${MUTATION_SAMPLE_ASAN:-40} \
  meson test -C build-asan --print-errorlogs --timeout-multiplier 4 || rc=1

logs=(build/meson-logs/testlog.json build-asan/meson-logs/testlog.json)
if [ "${FUZZ_SECONDS:-90}" != 0 ]; then
  echo "== fuzz (libFuzzer + ASan + UBSan, ${FUZZ_SECONDS:-90} s; tests/fuzz/run.sh)"
  mkdir -p build-fuzz
  if fuzz_out=$(tests/fuzz/run.sh build-fuzz); then fuzz_res=OK; else fuzz_res=FAIL; rc=1; fi
  echo "$fuzz_out"
  # One record in meson's testlog format, so the summary counts the run.
  python3 -c 'import json,sys; ok=sys.argv[1]=="OK"; print(json.dumps({"name":"fuzz","result":sys.argv[1],"stdout":sys.argv[2]+"\n"+("1 passed, 0 failed" if ok else "0 passed, 1 failed")}))' \
    "$fuzz_res" "$fuzz_out" > build-fuzz/testlog.json
  logs+=(build-fuzz/testlog.json)
fi

echo "== summary (assertions, all runs)"
python3 scripts/summarize.py "${logs[@]}"
exit $rc
