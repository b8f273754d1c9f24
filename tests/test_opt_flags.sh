#!/usr/bin/env bash
# test_opt_flags.sh ISOTUNE SRCROOT: the result flags of `isotune optimize`
# (issue 11, docs/signals.md "Result flags"), text and JSON:
# - case 4 with z fixed (bounds [-1, -1] ft): z "fixed", R/r at its lower
#   bound, Kx the one flat direction (weight 1);
# - case 4 itself: Kx and z flat (the weight and the deflection limit do not
#   depend on them);
# - the UH-60 class design: no flat direction, Kx at its upper bound.
# Ends with "N passed, N failed"; exits 1 if anything failed.
set -u
if [ $# -lt 2 ]; then
    echo "usage: $0 ISOTUNE SRCROOT" >&2
    exit 2
fi
BIN=$1
SRC=$2
TMP=$(mktemp -d "${TMPDIR:-/tmp}/isotune-flags.XXXXXX") || exit 2
trap 'rm -rf "$TMP"' EXIT
. "$(dirname "$0")/testlib.sh"
have_python=0
command -v python3 >/dev/null 2>&1 && have_python=1
# json_check FILE PYTHON-EXPR...: each expression (d is the JSON) is true
json_check() {
    [ $have_python = 1 ] || return 0
    local f=$1
    shift
    python3 - "$f" "$@" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
v = {e["name"]: e for e in d["variables"]}
for e in sys.argv[2:]:
    if not eval(e):
        print("false: " + e)
        sys.exit(1)
PY
}

CASE4="$SRC/problems/kaman1968/tune-case04.yaml"
sed 's/bounds: \[-3, 0\]}/bounds: [-1, -1]}/' "$CASE4" >"$TMP/fixed.yaml"
"$BIN" optimize "$TMP/fixed.yaml" >"$TMP/fixed.txt" 2>&1
rc=$?
grep -Eq '^  z +-1 +-1 ft  \(fixed: equal bounds\)$' "$TMP/fixed.txt" &&
    grep -Eq '^  R_over_r .*\(at lower bound\)$' "$TMP/fixed.txt" &&
    grep -q '^  flat: Kx: the objective and the active constraints do not depend on it' "$TMP/fixed.txt" &&
    [ "$(grep -c '^  flat' "$TMP/fixed.txt")" = 1 ]
check "text: z fixed, R/r at its lower bound, Kx flat" $? "rc $rc, $(sed -n 5,10p "$TMP/fixed.txt" | tr '\n' '|')" \
    "the three marks"
"$BIN" optimize "$TMP/fixed.yaml" --json >"$TMP/fixed.json" 2>/dev/null
msg=$(json_check "$TMP/fixed.json" 'v["z"]["fixed"] is True and v["z"]["at_bound"] is None' \
    'v["R_over_r"]["at_bound"] == "lower" and v["R_over_r"]["fixed"] is False' \
    'v["K"]["at_bound"] is None and v["Kx"]["at_bound"] is None' \
    'd["flat_directions"] == [[{"name": "Kx", "weight": 1}]]' \
    'abs(v["z"]["value"] - d["design"]["z_m"]) == 0 and abs(v["z"]["value"] + 0.3048) < 1e-15')
check "JSON: variables (at_bound, fixed) and flat_directions" $? "$msg" "as in the text"

"$BIN" optimize "$CASE4" --json >"$TMP/case4.json" 2>/dev/null
msg=$(json_check "$TMP/case4.json" \
    'd["flat_directions"] == [[{"name": "Kx", "weight": 1}], [{"name": "z", "weight": 1}]]' \
    'not any(e["fixed"] for e in d["variables"])')
check "case 4: Kx and z are flat" $? "$msg" "two flat directions"

"$BIN" optimize "$SRC/problems/uh60class/tune-uh60class.yaml" --json >"$TMP/uh60.json" 2>/dev/null
msg=$(json_check "$TMP/uh60.json" 'd["flat_directions"] == []' 'v["Kx"]["at_bound"] == "upper"' \
    'v["R_over_r"]["at_bound"] == "lower"')
check "UH-60 class: no flat direction, Kx at its upper bound" $? "$msg" "none, upper"
"$BIN" optimize "$SRC/problems/uh60class/tune-uh60class.yaml" >"$TMP/uh60.txt" 2>/dev/null
! grep -q '^  flat' "$TMP/uh60.txt" && grep -Eq '^  Kx .*\(at upper bound\)$' "$TMP/uh60.txt"
check "UH-60 class text: no flat line, Kx at upper bound" $? "$(sed -n 5,12p "$TMP/uh60.txt" | tr '\n' '|')" "no flat"

# MMA on a design with many constraints ends on its own tests, not on the
# wall clock: its dual subproblem is bounded (src/opt_nlopt.c), so the run
# is deterministic. Before, it used the whole max_seconds (here 30 s) after
# about 400 evaluations and stopped at 725-727 N, a different one each run.
MMA="$SRC/tests/data/design/mma-compound-new12000.yaml"
"$BIN" optimize "$MMA" --json >"$TMP/mma1.json" 2>/dev/null
"$BIN" optimize "$MMA" --json >"$TMP/mma2.json" 2>/dev/null
msg=$(json_check "$TMP/mma1.json" '"max_seconds" not in d["reason"]' 'd["seconds"] < 25' \
    'd["status"] in ("optimal", "feasible")' 'abs(d["objective_value"] - 81.76998909552219) < 1e-4 * 81.77' \
    '(lambda e: (e.pop("seconds"), e)[1])(json.load(open(sys.argv[1]))) == (lambda e: (e.pop("seconds"), e)[1])(json.load(open(sys.argv[1].replace("mma1", "mma2"))))')
check "MMA, 58 constraints: no time-limit stop, SLSQP's optimum, the same on rerun" $? "$msg" "81.770 N twice"

# A range: [lo, hi] multiplies the start, and the --out spec starts at the
# optimum: its factors are rewritten so the bounds stay where they were.
# Before, Kf (range [0.3, 1.05], on its upper bound at 124.24 N) got a box
# 1.05 times wider, and optimize on the --out spec went on to 113.33 N.
RB="$SRC/tests/data/design/range-bound-tripod.yaml"
"$BIN" optimize "$RB" --json --out "$TMP/rb-t.yaml" >"$TMP/rb1.json" 2>/dev/null
"$BIN" optimize "$TMP/rb-t.yaml" --json >"$TMP/rb2.json" 2>/dev/null
msg=$(json_check "$TMP/rb2.json" 'v["Kf"]["at_bound"] == "upper" and v["Kf"]["value"] == 4.2e6' \
    'abs(d["objective_value"] - d["objective_value_start"]) <= 1e-12 * d["objective_value"]' \
    'abs(d["objective_value"] - json.load(open(sys.argv[1].replace("rb2", "rb1")))["objective_value"]) <= 1e-12 * d["objective_value"]' \
    'd["status"] == "optimal"')
check "range bound: optimize on the --out spec ends where it starts (Kf on its bound 4.2e6 N/m)" $? "$msg" "124.24 N, unmoved"
grep -q 'range: \[0.285714285714286, 1\]' "$TMP/rb-t.yaml"
check "range bound: the --out spec's factors give the source's bounds" $? "$(grep -n 'name: Kf' "$TMP/rb-t.yaml")" "range: [0.285714285714286, 1]"

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
