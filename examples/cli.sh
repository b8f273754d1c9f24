#!/usr/bin/env bash
# examples/cli.sh: a tour of the `isotune` command line.
#
# usage: examples/cli.sh [ISOTUNE]     (default build/isotune)
# Run from the source root (the paths below are relative to it). Not a test:
# it only shows the commands and what they print.
set -u
ISOTUNE=${1:-build/isotune}
case01=problems/kaman1968/case01.yaml
run() { printf '\n$ %s\n' "$*"; "$@"; }

# 1. The main job: natural frequencies, effectivity at 1/rev .. 4N/rev,
#    static deflection, isolator weight, notches, in the spec's own units.
run "$ISOTUNE" solve "$case01"

# 2. The same as JSON (SI, the unit in each key's name) for scripts.
printf '\n$ %s solve %s --json | python3 -m json.tool | head -20\n' "$ISOTUNE" "$case01"
"$ISOTUNE" solve "$case01" --json | python3 -m json.tool | head -20

# 3. Natural frequencies with the kinetic-energy split of each mode
#    (--json adds the mass-normalised mode shapes).
run "$ISOTUNE" modes "$case01"

# 4. Effectivity against frequency, as CSV for a plot. An empty field is a
#    direction the hub forces do not excite; "inf" is an exact notch.
csv=$(mktemp "${TMPDIR:-/tmp}/isotune-sweep.XXXXXX")
run "$ISOTUNE" sweep "$case01" --from 5 --to 60 --points 12 --csv -o "$csv"
cat "$csv"
rm -f "$csv"

# 5. Transmissibility of one bench unit: the BO-105 dual-frequency IRIS bar,
#    with its two notches (4/rev, 8/rev), TR at each and the bucket widths.
run "$ISOTUNE" transmissibility problems/iris/bo105-dual-bench.yaml --from 10 --to 70 --points 61

# 6. Validate a spec without solving. A bad one is reported as
#    file:line:col: key: what was expected, with exit code 2 (invalid input);
#    1 is a usage error, 3 a model that cannot be solved, 4 an output error,
#    5 and 6 an infeasible and a failed optimize (docs/exit-codes.md).
run "$ISOTUNE" check tests/data/bad/unit_wrong_dim_K.yaml
echo "exit code: $?"
