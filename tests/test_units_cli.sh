#!/usr/bin/env bash
# test_units_cli.sh ISOTUNE SRCROOT: output in the user's units from the
# command line (docs/units.md).
#
# - optimize --out writes the user's own spec with the design in place:
#   comments, the list of points and the units written survive, the tuned
#   spec solves to the optimizer's weight; a spec written in lbf/in keeps
#   lbf/in in the optimize table and in the tuned spec;
# - a variable that splits one scalar falls back to the full form, says so
#   in the header, and the result still solves;
# - modes (text) prints the mode shapes;
# - solve --json: null only where not excited, notches listed.
# Ends with "N passed, N failed"; exits 1 if anything failed.
set -u
if [ $# -lt 2 ]; then
    echo "usage: $0 ISOTUNE SRCROOT" >&2
    exit 2
fi
BIN=$1
SRC=$2
TMP=$(mktemp -d "${TMPDIR:-/tmp}/isotune-units.XXXXXX") || exit 2
trap 'rm -rf "$TMP"' EXIT
. "$(dirname "$0")/testlib.sh"
run() {
    "$BIN" "$@" >"$TMP/out" 2>"$TMP/err"
    rc=$?
    out=$(cat "$TMP/out")
    err=$(cat "$TMP/err")
}

TUNE="$SRC/problems/kaman1968/tune-case01.yaml"
run optimize "$TUNE" --out "$TMP/t.yaml"
check "optimize --out: exit" "$rc" "$rc ($err)" 0
T=$(cat "$TMP/t.yaml")
grep -q '^# Source: USAAVLABS TR 68-46' "$TMP/t.yaml" && grep -q '# the 1968 program: no products of inertia' "$TMP/t.yaml"
check "tuned spec: the source's comments survive" $? "$(head -c 300 "$TMP/t.yaml")" "the source's comment lines"
[ "$(grep -c '^    at: \[\[' "$TMP/t.yaml")" = 1 ] && [ "$(grep -c '^  - type:' "$TMP/t.yaml")" = 1 ]
check "tuned spec: one isolator with its list of points" $? "$(grep -c '^  - type:' "$TMP/t.yaml") items" "1 item, at: [[...]]"
grep -q '^    K: "[0-9.e+-]* lbf/ft" *# each, vertical and lateral' "$TMP/t.yaml" && ! grep -q 'K: "95996.375 lbf/ft"' "$TMP/t.yaml"
check "tuned spec: K replaced in place, in lbf/ft, its comment kept" $? "$(grep '^    K:' "$TMP/t.yaml")" "K: \"<new> lbf/ft\"  # each..."
grep -q '^# isotune .* optimize: status optimal' "$TMP/t.yaml" && ! grep -q 'The full form' "$TMP/t.yaml"
check "tuned spec: status header, in place" $? "$(head -3 "$TMP/t.yaml")" "status optimal, no full-form note"
run solve "$TMP/t.yaml"
[ "$rc" = 0 ] && [[ $out == *"Isolator weight        5.52684 lb ("* ]]
check "tuned spec solves to the optimum's weight" $? "$rc $(grep 'Isolator weight' "$TMP/out")" "5.52684 lb"

# K written in lbf/in: the optimize table and the tuned spec keep lbf/in.
sed 's|K: "95996.375 lbf/ft"|K: "7999.697916666667 lbf/in"|' "$TUNE" >"$TMP/in.yaml"
run optimize "$TMP/in.yaml" --out "$TMP/tin.yaml"
[ "$rc" = 0 ] && echo "$out" | grep -Eq '^  K +7999\.698 +5680\.87[0-9]* lbf/in$'
check "optimize table: K in lbf/in as written" $? "$(echo "$out" | grep '^  K ')" "K 7999.698 5680.87 lbf/in"
grep -Eq '^    K: "5680\.87[0-9]* lbf/in"' "$TMP/tin.yaml"
check "tuned spec: K in lbf/in as written" $? "$(grep '^    K:' "$TMP/tin.yaml")" "K: \"5680.87... lbf/in\""
run solve "$TMP/in.yaml"
[[ $out == *"Vertical spring rate   31998.79 lbf/in"* ]]
check "solve text: the vertical rate in lbf/in" $? "$(echo "$out" | grep 'Vertical spring')" "31998.79 lbf/in"

# A variable on part of one scalar's elements: the full form, saying why.
# (K of one DAVI's two bars: K of the vertical bars alone is refused, because
# each shares its tuning mass with its lateral bar, tests/data/bad/.)
sed 's|{name: K, field: K, elements: \["DAVI-\* vert", "DAVI-\* lat"\]|{name: K, field: K, elements: ["DAVI-1 vert", "DAVI-1 lat"]|' "$TUNE" >"$TMP/split.yaml"
grep -q 'elements: \["DAVI-1 vert", "DAVI-1 lat"\]' "$TMP/split.yaml"
check "split scalar: the spec edited" $? "$(grep 'name: K,' "$TMP/split.yaml")" "K on DAVI-1's bars"
run optimize "$TMP/split.yaml" --out "$TMP/tsplit.yaml"
grep -q '^# The full form: the source.s comments, units and structure are not kept,' "$TMP/tsplit.yaml"
check "split scalar: the full form, said in the header" $? "$rc $(grep -A1 'full form' "$TMP/tsplit.yaml" | head -2)" "# The full form: ... because ..."
run solve "$TMP/tsplit.yaml"
check "split scalar: the full form solves" "$rc" "$rc ($err)" 0

# modes: the mode shapes.
run modes "$SRC/problems/kaman1968/case01.yaml"
[ "$rc" = 0 ] && [[ $out == *"mode shapes (translations in ft, rotations in rad"* ]] && [[ $out == *"U.pitch"* ]] &&
    [ "$(echo "$out" | grep -c '+1\.000')" -ge 6 ]
check "modes text: the mode shapes" $? "$rc $(echo "$out" | tail -3 | head -1)" "a shapes table, each mode with +1.000"

# JSON null: not excited only; the notches listed.
run solve --json "$TUNE"
if command -v python3 >/dev/null; then
    msg=$(python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
e = d["effectivity"]["N/rev"]
n = [(x["harmonic"], x["direction"]) for x in d["effectivity_notches"]]
if e["yaw"] is not None: print("yaw (not excited) is", e["yaw"]); sys.exit(1)
if not n or any(e[dd] != 1e12 for h, dd in n if h == "N/rev"): print("notches", n, e); sys.exit(1)
' "$TMP/out")
    check "solve --json: null only where not excited, notches at 1e12 listed" $? "\"$msg\"" "yaw null, notches 1e12"
fi

# Units written the ways engineers write them read as the canonical ones:
# solve --json gives the same bytes (each spelling is the same factor).
CASE01="$SRC/problems/kaman1968/case01.yaml"
"$BIN" solve --json "$CASE01" >"$TMP/ref.json" 2>/dev/null
spell() { # DESCRIPTION SED-EXPRESSION
    sed "$2" "$CASE01" >"$TMP/spell.yaml"
    "$BIN" solve --json "$TMP/spell.yaml" >"$TMP/spell.json" 2>"$TMP/err"
    cmp -s "$TMP/ref.json" "$TMP/spell.json"
    check "units spelt $1: solve --json is case01's" $? "$(head -c 300 "$TMP/err")$(diff "$TMP/ref.json" "$TMP/spell.json" | head -3)" "the same bytes"
}
spell "lbs/ft" 's|"95996.375 lbf/ft"|"95996.375 lbs/ft"|'
spell "lb-ft^-1 and lbf ft⁻¹" 's|K: "95996.375 lbf/ft"|K: "95996.375 lb-ft^-1"|; s|Kx: "5000000 lbf/ft"|Kx: "5000000 lbf ft⁻¹"|'
spell "slug-ft^2, slug-ft2, lb-ft-s^2" 's|{xx: 140, yy: 524, zz: 492}|{xx: "140 slug-ft^2", yy: "524 slug-ft2", zz: "492 lb-ft-s^2"}|'
spell "RPM" 's|"413 rpm"|"413 RPM"|'
spell "rev/min" 's|"413 rpm"|"413 rev/min"|'
spell "ft/sec^2" 's|"32.2 ft/s^2"|"32.2 ft/sec^2"|'
spell "lbs" 's|"4.1699 lbf"|"4.1699 lbs"|'

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
