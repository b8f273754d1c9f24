#!/usr/bin/env bash
# perf_sweep.sh ISOTUNE [RUNS] [SRCROOT]: CPU time (perf stat task-clock,
# user + sys of the whole process) of RUNS (20) runs of the 100,000-point
# `isotune sweep --csv > /dev/null` (case 1, 1 to 100 Hz); prints the min
# and the median in ms, and instructions/cycles where the machine counts
# them (not on every VM). Used for the figures of docs/speed.md.
set -u
BIN=$1
RUNS=${2:-20}
SRC=${3:-$(dirname "$0")/..}
CASE01="$SRC/problems/kaman1968/case01.yaml"
out=()
for ((i = 0; i < RUNS; i++)); do
    out+=("$(perf stat -x, -e task-clock,instructions,cycles "$BIN" sweep "$CASE01" --from 1 --to 100 \
        --points 100000 --csv 2>&1 >/dev/null | awk -F, '$3 == "task-clock" { t = $1 } $3 ~ /^instructions/ { n = $1 } $3 ~ /^cycles/ { c = $1 } END { if (n !~ /^[0-9]/) n = "n/a"; if (c !~ /^[0-9]/) c = "n/a"; print t, n, c }')")
done
printf '%s\n' "${out[@]}" | sort -n -k1,1 | awk -v n="$RUNS" '{ t[NR] = $1; ins[NR] = $2; cyc[NR] = $3 }
END { m = int((n + 1) / 2); printf "task-clock ms: min %.2f median %.2f (of %d); instructions %s cycles %s (median run)\n", t[1], t[m], n, ins[m], cyc[m] }'
