#!/usr/bin/env bash
# test_new.sh ISOTUNE SRCROOT: isotune new (docs/new.md).
#
# - the generated spec passes check (no mechanism), solves, and optimizes to
#   "optimal" (exit 0) at 2000, 5000, 16800 and 40000 lb, RT and RET, and
#   for --compound;
# - stdout and --out give the same bytes; --out is atomic (no file after a
#   failed write, no temporary file left);
# - the gross weight in lbf, lb, kgf, kN or a bare number in lb;
# - bad or missing options: exit 1 with the option named;
# - outside the family's range: a warning on stderr and in the header.
# Ends with "N passed, N failed"; exits 1 if anything failed.
set -u

if [ $# -lt 2 ]; then
    echo "usage: $0 ISOTUNE SRCROOT" >&2
    exit 2
fi
BIN=$1
TMP=$(mktemp -d "${TMPDIR:-/tmp}/isotune-new.XXXXXX") || exit 2
trap 'rm -rf "$TMP"' EXIT

. "$(dirname "$0")/testlib.sh"
# expect_rc DESCRIPTION EXPECTED OBSERVED
expect_rc() {
    if [ "$3" -eq "$2" ]; then ok; else bad "$1: exit $3, expected $2"; fi
}
# expect_grep DESCRIPTION PATTERN FILE
expect_grep() {
    if grep -q -- "$2" "$3"; then ok; else bad "$1: '$2' not in $3: $(head -c 400 "$3")"; fi
}

# --- generated specs: check, solve, optimize --------------------------------
for gw in 2000 5000 16800 40000; do
    for cfg in RT RET; do
        f=$TMP/new-$gw-$cfg.yaml
        "$BIN" new --gross-weight "$gw lbf" --blades 4 --config $cfg --out "$f" >"$TMP/out" 2>"$TMP/err"
        expect_rc "new $gw lb $cfg" 0 $?
        [ -s "$TMP/out" ] && bad "new --out $gw: stdout not empty" || ok
        [ -s "$TMP/err" ] && bad "new $gw lb $cfg: unexpected stderr: $(cat "$TMP/err")" || ok
        "$BIN" check "$f" >"$TMP/check" 2>&1
        expect_rc "check $gw lb $cfg ($(cat "$TMP/check"))" 0 $?
        expect_grep "check $gw lb $cfg: 4 variables" "design problem: 4 variables" "$TMP/check"
        "$BIN" solve "$f" >"$TMP/solve" 2>&1
        expect_rc "solve $gw lb $cfg" 0 $?
        expect_grep "solve $gw lb $cfg: static deflection" "Static deflection      0.1 in" "$TMP/solve"
        "$BIN" optimize "$f" --out "$TMP/tuned.yaml" >"$TMP/opt" 2>&1
        expect_rc "optimize $gw lb $cfg ($(sed -n 2p "$TMP/opt"))" 0 $?
        expect_grep "optimize $gw lb $cfg: optimal" "nlopt:LD_SLSQP: optimal" "$TMP/opt"
        "$BIN" solve "$TMP/tuned.yaml" >/dev/null 2>&1
        expect_rc "solve the tuned spec $gw lb $cfg" 0 $?
    done
done
for b in 4 5 6; do
    f=$TMP/compound-$b.yaml
    "$BIN" new --gross-weight 20000 --blades $b --compound --out "$f"
    expect_rc "new --compound $b blades" 0 $?
    expect_grep "compound: speed range" 'speed_range: \["178.5 rpm", "210 rpm"\]' "$f"
    expect_grep "compound: conditions" "{name: rpm85, speed: 0.85}" "$f"
    "$BIN" optimize "$f" >"$TMP/opt" 2>&1
    expect_rc "optimize --compound $b blades ($(sed -n 2p "$TMP/opt"))" 0 $?
done

# --- stdout = --out; units; rpm ---------------------------------------------
"$BIN" new --gross-weight "16800 lbf" --blades 4 >"$TMP/a.yaml"
expect_rc "new to stdout" 0 $?
"$BIN" new --gross-weight "16800 lbf" --blades 4 --out "$TMP/b.yaml"
cmp -s "$TMP/a.yaml" "$TMP/b.yaml" && ok || bad "stdout and --out differ"
"$BIN" new --gross-weight 16800 --blades 4 >"$TMP/c.yaml"
cmp -s "$TMP/a.yaml" "$TMP/c.yaml" && ok || bad "a bare 16800 is not 16800 lbf"
"$BIN" new --gross-weight "16800 lb" --blades 4 >"$TMP/c.yaml"
cmp -s "$TMP/a.yaml" "$TMP/c.yaml" && ok || bad "16800 lb is not 16800 lbf"
"$BIN" new --gross-weight "7620 kgf" --blades 4 >"$TMP/d.yaml"
expect_rc "7620 kgf" 0 $?
expect_grep "7620 kgf = 16799.22 lbf" 'weight: "16799.22' "$TMP/d.yaml"
"$BIN" new --gross-weight "74.7 kN" --blades 4 >"$TMP/d.yaml"
expect_grep "74.7 kN = 16793.23 lbf" 'weight: "16793.228' "$TMP/d.yaml"
"$BIN" new --gross-weight "16800 lbf" --blades 4 --rpm 258 >"$TMP/e.yaml"
expect_grep "--rpm 258" 'speed: "258 rpm"' "$TMP/e.yaml"
expect_grep "--rpm: the relation's value kept in a comment" "the family's relation gives 226.142 rpm" "$TMP/e.yaml"
expect_grep "fit comment: rpm" "rpm = 3585.29 GW^-0.28404 rpm (n = 5, 2000-100000 lb, scatter +-0.19 %)" "$TMP/a.yaml"
expect_grep "fit comment: hub" "hub height above the aircraft cg = 0.244343 GW^0.27661 ft (n = 5" "$TMP/a.yaml"
expect_grep "header: the settings" "#   gross weight 16800 lb, 4 blades, upper body RT" "$TMP/a.yaml"
grep -q WARNING "$TMP/a.yaml" && bad "16800 lb: unexpected warning" || ok

# --- extrapolation -----------------------------------------------------------
"$BIN" new --gross-weight 500 --blades 3 --out "$TMP/x.yaml" 2>"$TMP/err"
expect_rc "500 lb (extrapolated)" 0 $?
expect_grep "500 lb: warning on stderr" "isotune new: warning: gross weight 500 lb is outside the 1968 family's 2000-100000 lb" "$TMP/err"
expect_grep "500 lb: warning in the header" "# WARNING: gross weight 500 lb is outside" "$TMP/x.yaml"
"$BIN" check "$TMP/x.yaml" >/dev/null 2>&1
expect_rc "500 lb: check" 0 $?
"$BIN" new --gross-weight 300000 --blades 9 >/dev/null 2>"$TMP/err"
expect_grep "9 blades: warning" "9 blades is outside the 1968 helicopter family's 2-7" "$TMP/err"
# A given rpm far from the family's: the bars (1/rpm^2) outweigh the aircraft.
"$BIN" new --gross-weight 16800 --blades 4 --rpm 1 >/dev/null 2>"$TMP/err"
expect_grep "--rpm 1: rpm warning" "1 rpm is 0.00442 x the family's 226.142 rpm" "$TMP/err"
expect_grep "--rpm 1: bar weight warning" "the four bars weigh 5.074e+06 lb" "$TMP/err"
"$BIN" new --gross-weight 16800 --blades 4 --rpm 258 >/dev/null 2>"$TMP/err"
[ -s "$TMP/err" ] && bad "--rpm 258 (1.14 x the family's): unexpected warning: $(cat "$TMP/err")" || ok

# --- usage errors: exit 1, the option named ----------------------------------
usage() { # DESCRIPTION PATTERN ARGS...
    local d=$1 p=$2
    shift 2
    "$BIN" new "$@" >"$TMP/out" 2>"$TMP/err"
    expect_rc "$d" 1 $?
    expect_grep "$d: message" "$p" "$TMP/err"
    [ -s "$TMP/out" ] && bad "$d: stdout not empty" || ok
}
usage "no --gross-weight" "--gross-weight is required" --blades 4
usage "no --blades" "--blades is required" --gross-weight 16800
usage "gross weight a length" "--gross-weight: expected a gross weight" --gross-weight "12 ft" --blades 4
usage "gross weight not a number" "--gross-weight: expected a gross weight" --gross-weight heavy --blades 4
usage "gross weight 0" "--gross-weight '0': gross_weight must be from 1 lbf to 1e9 lbf (got 0 lbf)" --gross-weight 0 --blades 4
usage "gross weight -5 lbf, echoed as given" "--gross-weight '-5 lbf': gross_weight must be from 1 lbf to 1e9 lbf (got -5 lbf)" --gross-weight "-5 lbf" --blades 4
usage "gross weight 100 lbf: the relations give no model" "below about 127 lbf the 1968 relations, extrapolated, give a model that does not build" --gross-weight "100 lbf" --blades 3
usage "gross weight negative" "--gross-weight" --gross-weight "-5 kN" --blades 4
usage "blades 0" "--blades" --gross-weight 16800 --blades 0
usage "blades 65 (the spec allows 1 to 64)" "an integer from 1 to 64" --gross-weight 16800 --blades 65
"$BIN" new --gross-weight 16800 --blades 64 2>/dev/null | "$BIN" check - >/dev/null 2>"$TMP/err"
expect_rc "blades 64: the spec new writes passes check" 0 $?
usage "blades not an integer" "--blades" --gross-weight 16800 --blades four
usage "rpm negative" "--rpm" --gross-weight 16800 --blades 4 --rpm -3
usage "config unknown" "--config" --gross-weight 16800 --blades 4 --config RTE
usage "unknown option" "unknown option --weight" --weight 16800 --blades 4
usage "positional argument" "unexpected argument" spec.yaml --gross-weight 16800 --blades 4

# --- output failures: exit 4, nothing partial --------------------------------
echo keep >"$TMP/keep.yaml"
"$BIN" new --gross-weight 16800 --blades 0 --out "$TMP/keep.yaml" 2>/dev/null
expect_rc "bad option with --out" 1 $?
[ "$(cat "$TMP/keep.yaml")" = keep ] && ok || bad "a refused command changed its --out file"
"$BIN" new --gross-weight 16800 --blades 4 --out "$TMP/no/such/dir/s.yaml" 2>"$TMP/err"
expect_rc "--out in a missing directory" 4 $?
if [ -w /dev/full ]; then
    "$BIN" new --gross-weight 16800 --blades 4 --out /dev/full 2>"$TMP/err"
    expect_rc "--out /dev/full" 4 $?
fi
left=$(find "$TMP" -name '*.tmp*' | wc -l)
[ "$left" -eq 0 ] && ok || bad "temporary files left: $left"

# --- help ----------------------------------------------------------------------
"$BIN" new --help >"$TMP/out"
expect_rc "new --help" 0 $?
expect_grep "help: options" "--gross-weight W --blades N" "$TMP/out"
"$BIN" --help >"$TMP/out"
expect_grep "isotune --help lists new" "  new --gross-weight" "$TMP/out"

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
