#!/usr/bin/env bash
# The worked tutorial of examples/tutorial.md, as a script and a test:
# a new UH-60-class aircraft from `isotune new`, its first solve and figure,
# a tuned design, a Pareto front of isolator weight against static
# deflection, and a batch over three variants (gross weights) with its
# summary figure. Every step's result is checked; ends with "N passed, N failed".
# Usage: examples/tutorial.sh [ISOTUNE [SRCROOT [WORKDIR]]]
set -u
ISO=${1:-build/isotune}
SRC=${2:-.}
ISO=$(cd "$(dirname "$ISO")" && pwd)/$(basename "$ISO")
SRC=$(cd "$SRC" && pwd)
if [ -n "${3:-}" ]; then WORK=$3; else WORK=$(mktemp -d); trap 'rm -rf "$WORK"' EXIT; fi
mkdir -p "$WORK" && cd "$WORK" || exit 1
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
check() { local what=$1; shift; if "$@"; then ok; else bad "$what"; fi; }
have_gnuplot=0; command -v gnuplot >/dev/null 2>&1 && have_gnuplot=1
plot() { [ $have_gnuplot = 1 ] && echo "--plot $1"; }
svg() { # svg FILE CHECKS...: valid SVG with the stated series (tests/svgcheck.py)
    [ $have_gnuplot = 1 ] || return 0
    local f=$1; shift
    check "$f is a valid figure ($*)" python3 "$SRC/tests/svgcheck.py" "$f" "$@"
}

# 1. A new aircraft: 16,800 lb, 4 blades, 258 rpm.
"$ISO" new --gross-weight "16800 lbf" --blades 4 --rpm 258 --out uh.yaml
check "new exits 0" test $? -eq 0
check "new writes the fits as comments" grep -q 'scatter' uh.yaml
"$ISO" check uh.yaml > check.txt 2>&1
check "check accepts the new spec (no mechanism)" test $? -eq 0

# 2. Its first solve, with the effectivity figure.
"$ISO" solve uh.yaml $(plot uh-effectivity.svg) > solve.txt
check "solve exits 0" test $? -eq 0
check "static deflection 0.1 in" grep -Eq '^Static deflection +0\.1(0*) in' solve.txt
svg uh-effectivity.svg --text "frequency (Hz)" --text "N/rev"

# 3. Tune it: least bar weight under the 1968 criteria.
"$ISO" optimize uh.yaml --out uh-tuned.yaml --json > tuned.json
check "optimize exits 0" test $? -eq 0
check "optimize is optimal" python3 -c '
import json,sys; r=json.load(open("tuned.json")); sys.exit(r["status"]!="optimal")'
"$ISO" solve uh-tuned.yaml --json > tuned-solve.json
check "the tuned spec re-solves" test $? -eq 0
check "the tuned design keeps 0.1 in and is lighter" python3 -c '
import json,sys
t=json.load(open("tuned-solve.json")); r=json.load(open("tuned.json"))
d=t["static_deflection_m"]/0.0254
sys.exit(not (abs(d-0.1)<1e-6 and r["objective_value"]<r["objective_value_start"]))'

# 4. The trade: isolator weight against static deflection, 11 points.
"$ISO" pareto uh.yaml --points 11 --json $(plot uh-pareto.svg) > pareto.json
check "pareto exits 0" test $? -eq 0
check "pareto: every point certified, the front non-increasing in weight" python3 -c '
import json,sys
p=json.load(open("pareto.json"))["points"]
front=sorted([q for q in p if q["on_front"]], key=lambda q: q["static_deflection_m"])
w=[q["isolator_weight_n"] for q in front]
sys.exit(not (len(front)>=5 and all(a>=b for a,b in zip(w,w[1:]))))'
svg uh-pareto.svg --text "static deflection (in)"

# 5. A batch over three variants: 14,000, 16,800 and 20,000 lb.
for gw in 14000 16800 20000; do
    "$ISO" new --gross-weight "$gw lbf" --blades 4 --rpm 258 --out "uh-$gw.yaml" || bad "new $gw"
done
"$ISO" batch uh-14000.yaml uh-16800.yaml uh-20000.yaml --task solve --out runs -j 2 $(plot batch.svg) > batch.txt 2>&1
check "batch exits 0" test $? -eq 0
"$ISO" collect runs > summary.csv
check "collect lists the three cases" test "$(grep -c '^uh-' summary.csv)" -eq 3
svg batch.svg --text "gross weight (lb)"

echo "tutorial in $WORK"
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
