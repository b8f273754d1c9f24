#!/bin/sh
# The independent check (tools/indep_check.py, tools/indep_transient.py): a
# numpy model written from docs/physics.md against solve, modes, sweep and
# transient on the hand-written specs of tests/data/phys (inclined bars,
# products of inertia, far hub and response point, dual bars, 3-8
# isolators, mixed units, 3-7 blades), and the ground-resonance check on
# tests/data/resonance (tools/indep_resonance.py). Skipped (77) without a Python that
# has numpy, scipy and PyYAML.
BIN=$1
SRC=$2
PY=
for p in python3 /usr/bin/python3; do
    if command -v "$p" >/dev/null 2>&1 && "$p" -c 'import numpy, scipy, yaml' 2>/dev/null; then
        PY=$p
        break
    fi
done
if [ -z "$PY" ]; then
    echo "SKIP: no python3 with numpy, scipy and yaml"
    exit 77
fi
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
pass=0
fail=0
for f in "$SRC"/tests/data/phys/*.yaml "$SRC"/problems/kaman1968/case01.yaml "$SRC"/problems/iris/bo105.yaml; do
    if "$PY" "$SRC/tools/indep_check.py" "$BIN" "$f" --tol 1e-9; then pass=$((pass + 1)); else fail=$((fail + 1)); fi
done
# transient: undamped copies (the modal method, exact on both sides)
for f in "$SRC"/tests/data/phys/*.yaml; do
    b=$(basename "$f" .yaml)
    grep -v '^ *\(C\|eta\|Cx\|eta_x\|C3\|eta3\):' "$f" >"$TMP/$b.yaml"
    for d in all z,pitch; do
        if "$PY" "$SRC/tools/indep_transient.py" "$BIN" "$TMP/$b.yaml" 0.25 2.5 "$d" --tol 1e-9; then
            pass=$((pass + 1))
        else
            fail=$((fail + 1))
        fi
    done
done
# ground resonance (tools/indep_resonance.py): the cyclic equations from a
# one-blade Lagrangian, and the Floquet exponents of N individual blades in
# the rotating frame, against isotune resonance's max Re lambda at each point
for f in "$SRC"/examples/ground-resonance.yaml "$SRC"/tests/data/resonance/*.yaml; do
    if "$PY" "$SRC/tools/indep_resonance.py" --check "$BIN" "$f"; then pass=$((pass + 1)); else fail=$((fail + 1)); fi
done
if "$PY" "$SRC/tools/indep_resonance.py" --check "$BIN" "$SRC/tests/data/resonance/dual_bars_gear.yaml" --eta-hz 20; then
    pass=$((pass + 1))
else
    fail=$((fail + 1))
fi
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
