#!/usr/bin/env bash
# sweep_csv.sh ISOTUNE SRCROOT [RUNS]: the "Big outputs, fast" benchmark
# (issue 11, docs/output.md "Speed"): the whole process of a 100,000-point
# `isotune sweep --csv` (case 1, 1 to 100 Hz, to a file), best and median of
# RUNS (20) wall times, and CPU time; then, where python3 has numpy, the
# numpy reference (bench/sweep_numpy.py, the same work vectorised plus
# savetxt) and the ratio. Prints figures; asserts nothing (`meson
# benchmark`).
set -u
BIN=$1
SRC=$2
RUNS=${3:-20}
CASE01="$SRC/problems/kaman1968/case01.yaml"
TMP=$(mktemp -d "${TMPDIR:-/tmp}/isotune-bench-sweep.XXXXXX") || exit 2
trap 'rm -rf "$TMP"' EXIT

ms() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", (b - a) * 1000 }'; }
# best_median LABEL OUT CMD...: RUNS wall times of CMD, its stdout to OUT
# (/dev/null or a file), redirected by bash itself as for the numpy
# reference, with no shell in between.
# With FRESH=1, OUT is removed before each run, outside the timing, so the
# run writes a new file. Otherwise the shell truncates the previous run's
# 11 MB before isotune starts, which costs ~3 ms on ext4 by itself
# (docs/output.md, "Where the file time goes").
best=
FRESH=0
best_median() {
    local label=$1 out=$2 times=() t0 t1 sorted median
    shift 2
    for ((i = 0; i < RUNS; i++)); do
        [ "$FRESH" = 1 ] && rm -f "$out"
        t0=$EPOCHREALTIME
        "$@" >"$out" || exit 1
        t1=$EPOCHREALTIME
        times+=("$(ms "$t0" "$t1")")
    done
    sorted=$(printf '%s\n' "${times[@]}" | sort -n)
    best=$(printf '%s\n' "$sorted" | head -n 1)
    median=$(printf '%s\n' "$sorted" | sed -n "$(((RUNS + 1) / 2))p")
    echo "isotune sweep --csv, 100,000 points, $label ($RUNS runs): best $best ms, median $median ms wall"
}
SWEEP=("$BIN" sweep "$CASE01" --from 1 --to 100 --points 100000 --csv)
best_median "-j 1, > file" "$TMP/s.csv" "${SWEEP[@]}" -j 1
best_median "default -j, -o file (atomic: fsync and rename)" /dev/null "${SWEEP[@]}" -o "$TMP/o.csv"
best_median "default -j, > /dev/null" /dev/null "${SWEEP[@]}"
best_null=$best
best_median "default -j, > file (as numpy's savetxt writes it)" "$TMP/s.csv" "${SWEEP[@]}"
best_file=$best
FRESH=1
best_median "default -j, > new file" "$TMP/f.csv" "${SWEEP[@]}"
best_new=$best
FRESH=0
# CPU time of the same runs (user + sys), from bash's times.
cpu=$( (
    for ((i = 0; i < RUNS; i++)); do "${SWEEP[@]}" >"$TMP/s.csv"; done
    times
) | tail -n 1 | awk -v n="$RUNS" '{ split($1, u, /[ms]/); split($2, s, /[ms]/); printf "%.2f", (u[1] * 60 + u[2] + s[1] * 60 + s[2]) * 1000 / n }')
bytes=$(wc -c <"$TMP/s.csv" | tr -d ' ')
echo "default -j, > file: $cpu ms CPU (user + sys, all threads) per run; $bytes bytes"

PY=
for p in python3 /usr/bin/python3; do
    if "$p" -c 'import numpy' 2>/dev/null; then PY=$p; break; fi
done
if [ -z "$PY" ]; then
    echo "numpy reference: skipped (no python3 with numpy)"
    exit 0
fi
# numpy_best FRESH: the best of 5 numpy runs, to the previous run's file
# (FRESH=0) or to a new one (1).
numpy_best() {
    local t0 t1 t b=
    for ((i = 0; i < 5; i++)); do
        [ "$1" = 1 ] && rm -f "$TMP/n.csv"
        t0=$EPOCHREALTIME
        line=$("$PY" "$SRC/bench/sweep_numpy.py" "$CASE01" "$BIN" "$TMP/n.csv") || exit 1
        t1=$EPOCHREALTIME
        t=$(ms "$t0" "$t1")
        if [ -z "$b" ] || awk -v a="$t" -v b="$b" 'BEGIN { exit !(a < b) }'; then b=$t; fi
    done
    nb=$b
}
numpy_best 0
nbest=$nb
numpy_best 1
nbest_new=$nb
ncpu=$( (
    for ((i = 0; i < 3; i++)); do "$PY" "$SRC/bench/sweep_numpy.py" "$CASE01" "$BIN" "$TMP/n.csv" >/dev/null; done
    times
) | tail -n 1 | awk '{ split($1, u, /[ms]/); split($2, s, /[ms]/); printf "%.2f", (u[1] * 60 + u[2] + s[1] * 60 + s[2]) * 1000 / 3 }')
echo "$line"
echo "numpy reference, whole process: best of 5 $nbest ms wall to the previous file, $nbest_new ms to a new file; $ncpu ms CPU per run"
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", a / b }'; }
echo "isotune against numpy (wall, best against best): $(ratio "$nbest_new" "$best_new")x both to a new file, $(ratio "$nbest" "$best_file")x both to the previous file, $(ratio "$nbest_new" "$best_null")x (isotune to /dev/null); $(ratio "$ncpu" "$cpu")x in CPU"
