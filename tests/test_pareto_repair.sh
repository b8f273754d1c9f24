#!/usr/bin/env bash
# test_pareto_repair.sh ISOTUNE SRCROOT: `isotune pareto` on the generated
# 16,800 lb helicopter (tests/data/pareto/uh-new16800.yaml), 11 points:
# - -j 1 and -j 2 give byte-identical JSON (the repair runs in the parent,
#   after the chains);
# - the weight is non-increasing in the limit over the feasible points
#   (1e-9 relative), points 8-10 are at or below 16.54 lb and carry
#   "repaired": true with a "repaired_from" source, n_repaired counts them;
# - the text report notes the repairs per point and in the summary.
# Ends with "N passed, N failed"; exits 1 if anything failed.
set -u
if [ $# -lt 2 ]; then
    echo "usage: $0 ISOTUNE SRCROOT" >&2
    exit 2
fi
BIN=$1
SRC=$2
UH="$SRC/tests/data/pareto/uh-new16800.yaml"
TMP=$(mktemp -d "${TMPDIR:-/tmp}/isotune-prepair.XXXXXX") || exit 2
trap 'rm -rf "$TMP"' EXIT
pass=0
fail=0
check() {
    if [ "$2" -eq 0 ]; then pass=$((pass + 1)); else
        fail=$((fail + 1))
        printf 'FAIL: %s: observed %s, expected %s\n' "$1" "$3" "$4"
    fi
}

"$BIN" pareto "$UH" --points 11 --json -j 1 >"$TMP/j1.json" 2>"$TMP/err1"
r1=$?
"$BIN" pareto "$UH" --points 11 --json -j 2 >"$TMP/j2.json" 2>"$TMP/err2"
r2=$?
[ "$r1" = 0 ] && [ "$r2" = 0 ] && cmp -s "$TMP/j1.json" "$TMP/j2.json"
check "pareto uh16800 -j 1 and -j 2: byte-identical JSON" $? \
    "exit $r1/$r2, $(cmp "$TMP/j1.json" "$TMP/j2.json" 2>&1) $(cat "$TMP/err1" "$TMP/err2")" "0/0, identical"

if command -v python3 >/dev/null 2>&1; then
    msg=$(python3 - "$TMP/j1.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
P = d["points"]
bad = []
feas = [p for p in P if p["status"] in ("optimal", "feasible")]
if len(feas) != 11: bad.append("%d feasible points, expected 11" % len(feas))
for a, b in zip(feas, feas[1:]):
    if b["isolator_weight_n"] > a["isolator_weight_n"] * (1 + 1e-9):
        bad.append("point %d (%.9g N) heavier than point %d (%.9g N)" % (b["index"], b["isolator_weight_n"],
                   a["index"], a["isolator_weight_n"]))
lbf = 4.4482216152605
for p in P[8:11]:
    if not p["isolator_weight_n"] <= 16.54 * lbf: bad.append("point %d: %.6f lb > 16.54 lb" % (p["index"], p["isolator_weight_n"] / lbf))
    if p["repaired"] is not True or p["repaired_from"] is None or p["chain_result"] is None:
        bad.append("point %d: repaired %r from %r" % (p["index"], p["repaired"], p["repaired_from"]))
for p in P[:8]:
    if p["repaired"] is not False or p["repaired_from"] is not None: bad.append("point %d repaired" % p["index"])
if d["n_repaired"] != 3: bad.append("n_repaired %r, expected 3" % d["n_repaired"])
print("; ".join(bad) if bad else "no complaint")
PY
)
    [ "$msg" = "no complaint" ]
    check "pareto uh16800 --json: monotone, points 8-10 repaired and at or below 16.54 lb" $? "$msg" "no complaint"
else
    echo "SKIP: python3 not found; JSON not checked"
fi

out=$("$BIN" pareto "$UH" --points 11 2>&1)
rc=$?
[ "$rc" = 0 ] && [[ $out == *"repaired from point 7"* ]] && [[ $out == *"repaired: 3 points"* ]] &&
    [[ $out != *"limit not active"* ]]
check "pareto uh16800 text: repair notes per point and in the summary, no stale 'limit not active'" $? \
    "$rc $(printf '%s' "$out" | grep -c repaired) lines with 'repaired'" "0, notes"

# --out DIR: each point's spec holds that point's design, the repaired ones
# too (the repair runs in the parent after the workers wrote their specs):
# solve of DIR/point-NNN.yaml gives the report's weight and deflection.
"$BIN" pareto "$UH" --points 11 --json -j 2 --out "$TMP/out" >"$TMP/jo.json" 2>"$TMP/erro"
ro=$?
if [ "$ro" = 0 ] && command -v python3 >/dev/null 2>&1; then
    msg=$(python3 - "$BIN" "$TMP/jo.json" <<'PY'
import json, subprocess, sys
d = json.load(open(sys.argv[2]))
bad = []
for p in d["points"]:
    if p["status"] not in ("optimal", "feasible"): continue
    r = subprocess.run([sys.argv[1], "solve", p["spec"], "--json"], capture_output=True, text=True)
    if r.returncode != 0:
        bad.append("point %d: solve exit %d" % (p["index"], r.returncode)); continue
    s = json.loads(r.stdout)
    for k in ("isolator_weight_n", "static_deflection_m"):
        if abs(s[k] - p[k]) > 1e-9 * abs(p[k]):
            bad.append("point %d%s: %s %.12g in its spec, %.12g in the report" %
                       (p["index"], " (repaired)" if p["repaired"] else "", k, s[k], p[k]))
print("; ".join(bad) if bad else "no complaint")
PY
)
    [ "$msg" = "no complaint" ]
    check "pareto uh16800 --out: every point's spec (repaired ones too) solves to its reported values" $? \
        "$msg" "no complaint"
else
    check "pareto uh16800 --out -j 2" 1 "exit $ro $(cat "$TMP/erro")" "0"
fi

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
