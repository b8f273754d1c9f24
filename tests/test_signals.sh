#!/usr/bin/env bash
# test_signals.sh ISOTUNE SRCROOT: SIGINT and SIGTERM during optimize, pareto
# and batch (issue 10, docs/signals.md).
#
# Every run is slowed by the LD_PRELOAD hook tests/slow_nlopt.c ($SLOW_NLOPT:
# each NLopt evaluation sleeps SLOW_NLOPT_US) and the signal is sent once the
# hook's marker file exists (the optimizer is running), not after a guessed
# sleep only.
# - optimize, SIGINT: exit 130, JSON status "interrupted", a finite objective,
#   a design block with every variable, the reason says so; SIGTERM: 143;
#   text output says interrupted; --out is not written without --out-always,
#   and with it the tuned spec's header says interrupted and the spec checks;
# - two signals: exit 130 at once (within the evaluation in flight), nothing
#   on stdout;
# - multistart -j 2: the finished starts make the result (interrupted,
#   starts >= 1);
# - pareto -j 2: exit 130, status interrupted; every point that finished
#   equals the uninterrupted run's point bit for bit;
# - batch -j 2 interrupted after some cases finished, then resumed: exit
#   130, then 0; the finished cases are not computed again (inode and mtime
#   of their files kept) and every result equals an uninterrupted batch's.
# Ends with "N passed, N failed"; exits 1 if anything failed.
set -u

if [ $# -lt 2 ]; then
    echo "usage: $0 ISOTUNE SRCROOT" >&2
    exit 2
fi
BIN=$1
SRC=$2
SLOW=${SLOW_NLOPT:-}
if [ -z "$SLOW" ] || [ ! -e "$SLOW" ]; then
    echo "test_signals.sh: SLOW_NLOPT (the slow_nlopt hook) is not set" >&2
    exit 2
fi
TMP=$(mktemp -d "${TMPDIR:-/tmp}/isotune-signals.XXXXXX") || exit 2
trap 'rm -rf "$TMP"' EXIT
# ASan builds: the hook comes first in the preload list.
export ASAN_OPTIONS="${ASAN_OPTIONS:-}:verify_asan_link_order=0"

. "$(dirname "$0")/testlib.sh"
have_python=0
command -v python3 >/dev/null 2>&1 && have_python=1

# slow_start US ARGS...: start isotune ARGS in the background with each
# evaluation slowed by US microseconds; stdout to $TMP/out, stderr to
# $TMP/err; sets pid. Waits (up to 60 s) for the first evaluation.
slow_start() {
    local us=$1
    shift
    rm -f "$TMP/marker"
    SLOW_NLOPT_MARKER="$TMP/marker" SLOW_NLOPT_US=$us LD_PRELOAD="$SLOW${LD_PRELOAD:+:$LD_PRELOAD}" \
        "$BIN" "$@" >"$TMP/out" 2>"$TMP/err" &
    pid=$!
    local i
    for i in $(seq 1200); do
        [ -e "$TMP/marker" ] && return 0
        kill -0 "$pid" 2>/dev/null || return 1
        sleep 0.05
    done
    return 1
}
# finish: wait for $pid; sets rc
finish() {
    wait "$pid"
    rc=$?
}
# json_check FILE PYTHON-EXPR...: each expression (d is the JSON) is true
json_check() {
    [ $have_python = 1 ] || return 0
    local f=$1
    shift
    python3 - "$f" "$@" <<'EOF'
import json, math, sys
d = json.load(open(sys.argv[1]))
for e in sys.argv[2:]:
    if not eval(e):
        print("false: " + e)
        sys.exit(1)
EOF
}

CASE4="$SRC/problems/kaman1968/tune-case04.yaml"

# ---- optimize, SIGINT -----------------------------------------------------
# GN_ISRES: 20000 evaluations, 1 ms each: 20 s left when the signal comes.
slow_start 1000 optimize "$CASE4" --algorithm nlopt:GN_ISRES --json
sleep 0.2
kill -INT "$pid"
finish
cp "$TMP/out" "$TMP/int.json"
msg=$(json_check "$TMP/int.json" 'd["status"] == "interrupted"' \
    'isinstance(d["objective_value"], float) and math.isfinite(d["objective_value"])' \
    'd["max_violation"] is not None and math.isfinite(d["max_violation"])' \
    'set(d["design"]) == {"R_over_r", "K_n_per_m", "Kx_n_per_m", "z_m"}' \
    'all(isinstance(v, float) and math.isfinite(v) for v in d["design"].values())' \
    '"interrupted" in d["reason"]' 'd["evaluations"] < 20000')
st=$?
[ "$rc" = 130 ] && [ $st = 0 ] && grep -q "interrupted by signal 2" "$TMP/err"
check "optimize SIGINT: exit 130, JSON status interrupted, finite objective, the design" $? \
    "$rc, $msg, \"$(head -c 300 "$TMP/err")\"" "130, status interrupted"

# ---- optimize, SIGTERM, text, --out ---------------------------------------
slow_start 1000 optimize "$CASE4" --algorithm nlopt:GN_ISRES --out "$TMP/tuned.yaml"
sleep 0.2
kill -TERM "$pid"
finish
[ "$rc" = 143 ] && grep -q "nlopt:GN_ISRES: interrupted" "$TMP/out" && [ ! -e "$TMP/tuned.yaml" ] &&
    grep -q "tuned.yaml not written: the result is interrupted" "$TMP/err"
check "optimize SIGTERM: exit 143, the text says interrupted, --out not written" $? \
    "$rc, \"$(head -3 "$TMP/out" | tr '\n' '|')\", $(ls "$TMP" | tr '\n' ' ')" "143, interrupted, no tuned.yaml"

slow_start 1000 optimize "$CASE4" --algorithm nlopt:GN_ISRES --out "$TMP/tuned.yaml" --out-always
sleep 0.2
kill -TERM "$pid"
finish
head -1 "$TMP/tuned.yaml" 2>/dev/null | grep -q "status interrupted" && "$BIN" check "$TMP/tuned.yaml" >/dev/null 2>&1
st=$?
[ "$rc" = 143 ] && [ $st = 0 ]
check "optimize SIGTERM --out-always: the tuned spec says interrupted and checks" $? \
    "$rc, \"$(head -1 "$TMP/tuned.yaml" 2>&1)\"" "143, status interrupted"

# ---- two signals: at once -------------------------------------------------
# 0.5 s per evaluation: the first signal is honoured after the evaluation in
# flight; the second, 50 ms later, ends the process before it.
slow_start 500000 optimize "$CASE4" --json
kill -INT "$pid"
sleep 0.05
t0=$(date +%s.%N)
kill -INT "$pid"
finish
t1=$(date +%s.%N)
dt=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')
[ "$rc" = 130 ] && [ ! -s "$TMP/out" ] && awk -v d="$dt" 'BEGIN { exit !(d < 0.4) }'
check "optimize, two signals: exit 130 at once, nothing printed" $? \
    "$rc, $(wc -c <"$TMP/out") bytes, ${dt} s" "130, 0 bytes, < 0.4 s"

# ---- multistart -j 2 ------------------------------------------------------
slow_start 2000 optimize "$SRC/problems/kaman1968/tune-case01-layout.yaml" -j 2 --json
sleep 1.5
kill -INT "$pid"
finish
msg=$(json_check "$TMP/out" 'd["status"] == "interrupted"' 'math.isfinite(d["objective_value"])' \
    'd["multistart"]["starts"] >= 1' '"interrupted" in d["multistart"]["stop_rule"]' \
    'd["multistart"]["distinct_optima"] >= 1')
st=$?
[ "$rc" = 130 ] && [ $st = 0 ]
check "optimize multistart -j 2, SIGINT: the finished starts make an interrupted result" $? \
    "$rc, $msg, \"$(head -c 200 "$TMP/err")\"" "130, interrupted"

# ---- pareto -j 2 ----------------------------------------------------------
PARETO="$SRC/problems/kaman1968/pareto-case06-free.yaml"
"$BIN" pareto "$PARETO" --points 21 --json >"$TMP/pareto-full.json" 2>/dev/null
slow_start 20000 pareto "$PARETO" --points 21 -j 2 --json
sleep 1.5
kill -INT "$pid"
finish
cp "$TMP/out" "$TMP/pareto-int.json"
msg=""
if [ $have_python = 1 ]; then
    msg=$(python3 - "$TMP/pareto-int.json" "$TMP/pareto-full.json" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1])); f = json.load(open(sys.argv[2]))
assert d["status"] == "interrupted", d["status"]
assert f["status"] == "complete", f["status"]
st = [p["status"] for p in d["points"]]
assert "interrupted" in st or "not run" in st, st
assert any(s == "optimal" for s in st), st
for p, q in zip(d["points"], f["points"]):
    if p["status"] in ("optimal", "feasible"):
        assert p["design"] == q["design"] and p["limit_m"] == q["limit_m"], p["index"]
    if p["status"] in ("interrupted", "not run"):
        assert not p["on_front"], p["index"]
print("ok %d finished" % sum(s == "optimal" for s in st))
EOF
)
fi
st=$?
[ "$rc" = 130 ] && [ $st = 0 ] && grep -q "interrupted by signal 2" "$TMP/err"
check "pareto -j 2, SIGINT: exit 130, status interrupted, finished points equal the full run's" $? \
    "$rc, $msg, \"$(head -c 200 "$TMP/err")\"" "130, equal"

# ---- pareto --out: interrupt, resume ---------------------------------------
# The chains that finished before SIGINT are kept in DIR/.pareto-done, none
# with an interrupted point; the rerun resumes exactly those and its points
# equal the uninterrupted run's.
PD="$TMP/pareto-dir"
slow_start 60000 pareto "$PARETO" --points 21 --chain 4 -j 2 --json --out "$PD"
# a chain takes about 1.3 s at 60 ms per evaluation: some are done, not all
sleep 2
kill -INT "$pid"
finish
r1=$rc
nk=$(ls "$PD/.pareto-done" 2>/dev/null | grep -c '^chain-[0-9]*\.txt$')
"$BIN" pareto "$PARETO" --points 21 --chain 4 --json --out "$PD" >"$TMP/pareto-res.json" 2>"$TMP/err2"
r2=$?
"$BIN" pareto "$PARETO" --points 21 --chain 4 --json >"$TMP/pareto-full4.json" 2>/dev/null
msg=""
if [ $have_python = 1 ]; then
    msg=$(python3 - "$TMP/pareto-res.json" "$TMP/pareto-full4.json" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1])); f = json.load(open(sys.argv[2]))
assert d["status"] == "complete", d["status"]
for p, q in zip(d["points"], f["points"]):
    assert p["status"] == q["status"] and p["design"] == q["design"] and p["limit_m"] == q["limit_m"], p["index"]
print("ok")
EOF
)
fi
st=$?
if [ "$nk" -gt 0 ]; then grep -q "resumed $nk of 6 chains" "$TMP/err2"; else ! grep -q resumed "$TMP/err2"; fi
rs=$?
[ "$r1" = 130 ] && [ "$r2" = 0 ] && [ $st = 0 ] && [ $rs = 0 ] && [ "$nk" -lt 6 ]
check "pareto --out, SIGINT then rerun: the $nk finished chains resumed, the rest run, points equal the full run's" $? \
    "$r1/$r2, $msg, $nk kept, \"$(head -c 200 "$TMP/err2")\"" "130/0, ok, resumed $nk of 6"

# ---- pareto --csv --out: interrupted, into a DIR of an earlier run ----------
# A point with no design (interrupted, or its chain not back) has no spec:
# the CSV named DIR/point-NNN.yaml for it all the same (the JSON gives
# null), which was the earlier run's file (--chain 3 there: nothing of it
# resumes). Now its spec cell is empty, and each named spec is this run's.
PC="$TMP/pareto-csv"
"$BIN" pareto "$PARETO" --points 21 --chain 3 --out "$PC" >/dev/null 2>&1
slow_start 60000 pareto "$PARETO" --points 21 --chain 4 -j 2 --csv --out "$PC"
sleep 2
kill -INT "$pid"
finish
msg=$(python3 - "$TMP/out" "$PC" <<'EOF'
import csv, os, sys
rows = list(csv.DictReader(open(sys.argv[1])))
e, nodesign, named = [], 0, 0
for r in rows:
    if r["status"] in ("not run", "interrupted"):
        nodesign += 1
        if r["spec"]: e.append("point %s (%s) names %s" % (r["index"], r["status"], r["spec"]))
    elif not r["spec"] or not os.path.exists(r["spec"]):
        e.append("point %s: spec %r" % (r["index"], r["spec"]))
    else:
        named += 1
        if "of 21" not in open(r["spec"]).readline(): e.append("point %s: %s" % (r["index"], r["spec"]))
files = sum(1 for f in os.listdir(sys.argv[2]) if f.startswith("point-") and f.endswith(".yaml"))
if len(rows) != 21 or nodesign == 0: e.append("%d rows, %d without a design" % (len(rows), nodesign))
if files != named: e.append("%d point specs in DIR, %d named" % (files, named))
print("; ".join(e[:3]) if e else "ok %d without a design" % nodesign)
EOF
)
[ "$rc" = 130 ] && [[ $msg == ok* ]]
check "pareto --csv --out, SIGINT: no spec named for a point without a design, every named spec this run's" $? \
    "$rc, $msg" "130, ok"

# ---- batch -j 2: interrupt, resume ----------------------------------------
TUNE=("$SRC/problems/kaman1968/tune-case04.yaml" "$SRC/problems/kaman1968/tune-case08.yaml"
    "$SRC/problems/kaman1968/tune-case12.yaml" "$SRC/problems/kaman1968/tune-case27-band.yaml"
    "$SRC/problems/uh60class/tune-uh60class.yaml" "$SRC/problems/iris/yuh61a-tune.yaml")
REF="$TMP/batch-ref"
"$BIN" batch "${TUNE[@]}" --task optimize --out "$REF" -j 2 >/dev/null 2>&1
B="$TMP/batch"
rm -f "$TMP/marker"
SLOW_NLOPT_MARKER="$TMP/marker" SLOW_NLOPT_US=20000 LD_PRELOAD="$SLOW${LD_PRELOAD:+:$LD_PRELOAD}" \
    "$BIN" batch "${TUNE[@]}" --task optimize --out "$B" -j 2 >/dev/null 2>"$TMP/err" &
pid=$!
# wait for the first finished case (up to 120 s)
for i in $(seq 2400); do
    [ -n "$(ls "$B"/*.done 2>/dev/null)" ] && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.05
done
kill -INT "$pid"
finish
# results and records (an interrupted case's error file goes when it is
# computed again)
stamps() { (cd "$1" && for f in *.json *.done; do [[ $f == *.error.json ]] && continue; [ -e "$f" ] && stat -c '%n %i %y' "$f"; done) | sort; }
ndone=$(ls "$B"/*.done 2>/dev/null | wc -l | tr -d ' ')
before=$(stamps "$B")
[ "$rc" = 130 ] && [ "$ndone" -ge 1 ] && [ "$ndone" -lt ${#TUNE[@]} ] && grep -q "not marked done" "$TMP/err" &&
    [ "$(find "$B" -maxdepth 1 -name '.*' -type f | wc -l)" = 0 ]
check "batch -j 2, SIGINT: exit 130, some cases done, no temporary" $? \
    "$rc, $ndone of ${#TUNE[@]} done, \"$(tail -c 200 "$TMP/err")\"" "130, 1..$((${#TUNE[@]} - 1)) done"
grep -q ",interrupted," "$B/summary.csv" || grep -q ",pending," "$B/summary.csv"
check "batch: the summary lists the cases not finished" $? "$(cat "$B/summary.csv" | cut -c1-80 | tr '\n' '|')" \
    "interrupted or pending rows"
"$BIN" batch "${TUNE[@]}" --task optimize --out "$B" -j 2 >/dev/null 2>"$TMP/err"
rc=$?
kept=1
while read -r line; do
    [ -z "$line" ] && continue
    grep -qxF "$line" <(stamps "$B") || kept=0
done <<<"$before"
[ "$rc" = 0 ] && [ $kept = 1 ]
check "batch resume: exit 0, the finished cases were not computed again" $? "$rc, kept $kept" "0, kept 1"
same=1
for f in "$REF"/*.json; do
    diff <(grep -v '"seconds"' "$f") <(grep -v '"seconds"' "$B/$(basename "$f")") >/dev/null 2>&1 || {
        same=0
        echo "  $(basename "$f") differs"
    }
done
[ "$(ls "$REF"/*.json | wc -l)" = "$(ls "$B"/*.json | wc -l)" ] || same=0
check "batch resume: every result equals the uninterrupted batch's" $([ $same = 1 ]; echo $?) "$same" 1

# ---- a signal while a result file is being written -------------------------
# sweep -o: the default action of SIGINT/SIGTERM ends the process, and the
# temporary ".NAME.XXXXXX" beside the result must go with it (and no result
# file appears). 3e7 points: some seconds of writing.
# A background job of a script starts with SIGINT ignored (and isotune
# keeps an ignored signal ignored), so the INT run restores its default
# action first.
dfl_int() { exec python3 -c 'import os, signal, sys; signal.signal(signal.SIGINT, signal.SIG_DFL); os.execv(sys.argv[1], sys.argv[1:])' "$@"; }
for sig in INT TERM; do
    [ $sig = INT ] && [ $have_python = 0 ] && continue
    mkdir -p "$TMP/sw$sig"
    launch=()
    [ $sig = INT ] && launch=(dfl_int)
    "${launch[@]}" "$BIN" sweep "$SRC/problems/kaman1968/case01.yaml" --from 1 --to 100 --points 30000000 \
        -j 1 -o "$TMP/sw$sig/big.csv" >/dev/null 2>"$TMP/err" &
    pid=$!
    seen=0
    for i in $(seq 600); do
        if compgen -G "$TMP/sw$sig/.big.csv.*" >/dev/null; then seen=1; break; fi
        kill -0 "$pid" 2>/dev/null || break
        sleep 0.02
    done
    sleep 0.1
    kill -$sig "$pid"
    finish
    want=$([ $sig = INT ] && echo 130 || echo 143)
    left=$(ls -A "$TMP/sw$sig" | tr '\n' ' ')
    [ $seen = 1 ] && [ "$rc" = "$want" ] && [ -z "$left" ]
    check "sweep -o, SIG$sig while writing: exit $want, no temporary file, no result" $? \
        "seen $seen, rc $rc, left '$left'" "seen 1, rc $want, left ''"
done

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
