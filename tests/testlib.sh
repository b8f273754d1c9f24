# Shared by the shell tests (source it after setting BIN and TMP): the
# counters and the check/run helpers. Each test ends with
#   echo "$pass passed, $fail failed"
# and exits non-zero when anything failed.
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() {
    fail=$((fail + 1))
    printf 'FAIL: %s\n' "$*"
}
# check DESCRIPTION CONDITION-STATUS OBSERVED EXPECTED
check() {
    if [ "$2" -eq 0 ]; then ok; else bad "$1: observed $3, expected $4"; fi
}
# run ARGS...: sets rc, out (stdout), err (stderr)
run() {
    "$BIN" "$@" >"$TMP/out" 2>"$TMP/err"
    rc=$?
    out=$(cat "$TMP/out")
    err=$(cat "$TMP/err")
}
