#!/usr/bin/env bash
# test_batch.sh ISOTUNE SRCROOT: isotune batch and isotune collect.
#
# - a batch with a broken spec among good ones: exit 7, the error record
#   (status, exit code, message with file:line:col), its summary row, the good
#   results byte-identical to `isotune solve SPEC --json`;
# - resume: a rerun recomputes nothing (inode and mtime of every file kept);
#   a changed spec is recomputed, a spec that became broken loses its result;
# - unique stems for specs of the same name in different folders;
# - --shard I/N and the Slurm array variables partition the cases;
# - SIGKILL of the whole process group at 5 seeded moments, each followed by
#   a resume: every result equals an uninterrupted run's, no temporary file
#   is left, no finished result is rewritten, summary.csv always parses;
# - SIGTERM / SIGINT (twice): exit 143 / 130, nothing partial left;
# - --case-timeout: a timeout record, no case record, a rerun finishes it;
# - collect: CSV and JSON over the directory, the same rows in the same
#   order as summary.csv, interrupted cases listed, objective_unit;
# - stale results: a changed spec that then times out, or is another
#   shard's (pending), shows no old figures in summary.csv or collect;
# - stems: unique (a/dup b/dup a-dup a-dup-2), stable across runs given
#   other specs, "X.error" reserved (and no phantom case in collect);
# - a spec named "-x.yaml"; --plot refused up front for --task optimize;
#   published_differs keeps the command's stderr as the message;
# - mpirun -n 2: the same results as the local batch, spread over both ranks;
#   --task pareto cases on both ranks give the plain command's reports;
#   SIGTERM mid-case on both ranks (slowed by $SLOW_NLOPT): the summary,
#   the message, no temporary, then a resume (skipped with a message where
#   mpirun, MPI support or the hook is missing).
# Ends with "N passed, N failed"; exits 1 if anything failed.
set -u

if [ $# -lt 2 ]; then
    echo "usage: $0 ISOTUNE SRCROOT" >&2
    exit 2
fi
BIN=$1
SRC=$2
TMP=$(mktemp -d "${TMPDIR:-/tmp}/isotune-batch.XXXXXX") || exit 2
trap 'rm -rf "$TMP"' EXIT

. "$(dirname "$0")/testlib.sh"
have_python=0
command -v python3 >/dev/null 2>&1 && have_python=1

# temporaries DIR: the hidden files (temporaries) left in DIR
temporaries() { find "$1" -maxdepth 1 -name '.*' -type f | wc -l | tr -d ' '; }
# stamps DIR: "name inode mtime" of every result and record
stamps() { (cd "$1" && for f in *.json *.done; do [ -e "$f" ] && stat -c '%n %i %y' "$f"; done) | sort; }
# same_results A B: every A/*.json equals B's, without optimize's "seconds" line
same_results() {
    local a=$1 b=$2 f n=0
    for f in "$a"/*.json; do
        n=$((n + 1))
        if ! diff <(grep -v '"seconds"' "$f") <(grep -v '"seconds"' "$b/$(basename "$f")") >/dev/null 2>&1; then
            echo "$(basename "$f") differs"
            return 1
        fi
    done
    [ "$n" = "$(ls "$b"/*.json 2>/dev/null | wc -l | tr -d ' ')" ] || { echo "$n vs $(ls "$b"/*.json | wc -l) results"; return 1; }
}
# csv_ok FILE NROWS: a CSV with a header and NROWS rows of the header's width
csv_ok() {
    [ $have_python = 1 ] || return 0
    python3 - "$1" "$2" <<'EOF'
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
n = int(sys.argv[2])
if len(rows) != n + 1 or any(len(r) != len(rows[0]) for r in rows):
    print("rows %d (want %d) widths %s" % (len(rows) - 1, n, sorted({len(r) for r in rows})))
    sys.exit(1)
EOF
}
# started DIR: wait (up to 20 s) for a batch to have written its first
# summary (its signal handlers are in place by then)
started() {
    local k
    for k in $(seq 2000); do
        [ -e "$1/summary.csv" ] && return 0
        sleep 0.01
    done
}
# field CSV CASE COLUMN: one cell of summary.csv
field() {
    python3 - "$1" "$2" "$3" <<'EOF'
import csv, sys
for r in csv.DictReader(open(sys.argv[1], newline="")):
    if r["case"] == sys.argv[2]:
        print(r[sys.argv[3]])
EOF
}

# ------------------------------------------------------------------------
# A batch with a broken spec among good ones

S="$TMP/specs"
mkdir -p "$S"
for k in 01 02 03 04; do cp "$SRC/problems/kaman1968/case$k.yaml" "$S/"; done
cp "$SRC/tests/data/bad/nan_dot.yaml" "$S/broken.yaml"
OUT="$TMP/solve"
run batch "$S"/*.yaml --task solve --out "$OUT" -j 2
check "batch with a broken spec: exit 7" $([ "$rc" = 7 ]; echo $?) "$rc (stderr: $err)" 7
[ -z "$err" ]
check "batch: quiet on stderr when it is not a terminal" $? "\"$err\"" "nothing"
for k in 01 02 03 04; do
    "$BIN" solve "$S/case$k.yaml" --json >"$TMP/single.json" 2>/dev/null
    cmp -s "$TMP/single.json" "$OUT/case$k.json"
    check "case$k.json is byte-identical to solve --json" $? "$(cmp "$TMP/single.json" "$OUT/case$k.json" 2>&1)" "no difference"
    [ -e "$OUT/case$k.done" ] && [ ! -e "$OUT/case$k.error.json" ]
    check "case$k: a record, no error file" $? "$(ls "$OUT" | grep "case$k" | tr '\n' ' ')" "case$k.json case$k.done"
done
[ ! -e "$OUT/broken.json" ] && [ -e "$OUT/broken.error.json" ]
check "broken: an error file, no result" $? "$(ls "$OUT" | grep broken | tr '\n' ' ')" "broken.error.json broken.done"
if [ $have_python = 1 ]; then
    msg=$(python3 - "$OUT/broken.error.json" "$S/broken.yaml" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1]))
want = {"case": "broken", "spec": sys.argv[2], "task": "solve", "status": "invalid_input", "exit_code": 2}
bad = {k: d.get(k) for k in want if d.get(k) != want[k]}
if bad: print("fields %s, want %s" % (bad, want)); sys.exit(1)
loc = sys.argv[2] + ":24:8: isolators[0].K:"
if loc not in d["message"] or 'got ".nan"' not in d["message"]:
    print("message %r lacks %r" % (d["message"], loc)); sys.exit(1)
EOF
    )
    check "broken.error.json: status, exit code, message with file:line:col" $? "$msg" "invalid_input, 2, $S/broken.yaml:24:8"
    msg=$(csv_ok "$OUT/summary.csv" 5)
    check "summary.csv: a header and 5 rows" $? "$msg" "5 rows"
    st="$(field "$OUT/summary.csv" broken status) $(field "$OUT/summary.csv" broken exit_code) $(field "$OUT/summary.csv" case01 status)"
    [ "$st" = "invalid_input 2 ok" ]
    check "summary rows: the broken case and a good one" $? "\"$st\"" "\"invalid_input 2 ok\""
    want=$(python3 -c "import json; print(repr(json.load(open('$OUT/case03.json'))['static_deflection_m']))")
    got=$(field "$OUT/summary.csv" case03 static_deflection_m)
    [ -n "$got" ] && python3 -c "import sys; sys.exit(0 if float('$got') == $want else 1)"
    check "summary static_deflection_m = the result's" $? "$got" "$want"
    got=$(field "$OUT/summary.csv" case01 E_z_Nrev_ratio)
    want=$(python3 -c "import json; print(repr(json.load(open('$OUT/case01.json'))['effectivity']['N/rev']['z']))")
    [ -n "$got" ] && python3 -c "import sys; sys.exit(0 if float('$got') == $want else 1)"
    check "summary E_z_Nrev_ratio = the result's effectivity N/rev z" $? "$got" "$want"
    # N/rev written as "2/rev" on case 1's two blades (and 1/rev as
    # "1.0/rev"): the columns are the harmonic's, found by frequency, not
    # left empty (an empty cell reads "not excited").
    H="$TMP/harm"
    mkdir -p "$H"
    { cat "$SRC/problems/kaman1968/case01.yaml"; echo 'harmonics: ["1.0/rev", "2/rev", "4/rev"]'; } >"$H/nrev2.yaml"
    run batch "$H/nrev2.yaml" --task solve --out "$H/out"
    got="$(field "$H/out/summary.csv" nrev2 E_z_Nrev_ratio) $(field "$H/out/summary.csv" nrev2 E_pitch_Nrev_ratio) $(field "$H/out/summary.csv" nrev2 E_z_1rev_ratio)"
    want=$(python3 -c "import json; e = json.load(open('$H/out/nrev2.json'))['effectivity']; print(repr(e['2/rev']['z']), repr(e['2/rev']['pitch']), repr(e['1.0/rev']['z']))")
    [ "$rc" = 0 ] && python3 -c "import sys; g, w = '$got'.split(), '$want'.split(); sys.exit(0 if len(g) == 3 and all(float(a) == float(b) for a, b in zip(g, w)) else 1)"
    check "summary: N/rev written 2/rev, 1/rev written 1.0/rev on two blades give the N/rev and 1/rev columns" $? "$rc \"$got\"" "$want"
    got=$("$BIN" collect "$H/out" | python3 -c "import csv, sys; r = next(csv.DictReader(sys.stdin)); print(r['E_z_Nrev_ratio'])")
    [ "$got" = "$(field "$H/out/summary.csv" nrev2 E_z_Nrev_ratio)" ]
    check "collect: the same N/rev column as summary.csv" $? "$got" "$(field "$H/out/summary.csv" nrev2 E_z_Nrev_ratio)"
    # An exact notch (case 11, tuned exactly at N/rev: y, z and roll) is
    # inf in the CSVs, as sweep --csv writes it (docs/output.md), also with
    # N/rev written "7/rev"; collect --json keeps the JSON cap 1e12. The
    # summary wrote 1000000000000 where sweep --csv wrote inf.
    N="$TMP/notch"
    mkdir -p "$N"
    cp "$SRC/problems/kaman1968/case11.yaml" "$N/c11.yaml"
    { cat "$N/c11.yaml"; echo 'harmonics: ["1/rev", "7/rev"]'; } >"$N/c11r.yaml"
    run batch "$N/c11.yaml" "$N/c11r.yaml" --task solve --out "$N/out"
    brc=$rc
    sw=$("$BIN" sweep "$N/c11.yaml" --from N/rev --to 2N/rev --points 2 --linear | sed -n 2p | cut -d, -f3,4,2)
    got="$(field "$N/out/summary.csv" c11 E_x_Nrev_ratio),$(field "$N/out/summary.csv" c11 E_y_Nrev_ratio),$(field "$N/out/summary.csv" c11 E_z_Nrev_ratio)"
    gotr="$(field "$N/out/summary.csv" c11r E_z_Nrev_ratio) $(field "$N/out/summary.csv" c11r E_roll_Nrev_ratio) $(field "$N/out/summary.csv" c11r E_pitch_Nrev_ratio)"
    gotc=$("$BIN" collect "$N/out" | python3 -c "import csv, sys; print(' '.join(r['E_z_Nrev_ratio'] for r in csv.DictReader(sys.stdin)))")
    gotj=$("$BIN" collect "$N/out" --json | python3 -c "import json, sys; d = json.load(sys.stdin); d = d['cases'] if isinstance(d, dict) else d; print(' '.join(repr(r['E_z_Nrev_ratio']) for r in d))")
    [ "$brc" = 0 ] && [ "${got#*,}" = "inf,inf" ] && [ "${sw#*,}" = "inf,inf" ] &&
        python3 -c "import sys; sys.exit(0 if abs(float('${got%%,*}') / float('${sw%%,*}') - 1) < 1e-12 else 1)" &&
        [[ $gotr == "inf inf "* ]] && [ "${gotr##* }" != inf ] && [ "$gotc" = "inf inf" ] && [ "$gotj" = "1000000000000 1000000000000" ]
    check "summary.csv and collect: an exact notch is inf, as in sweep --csv; collect --json the cap" $? \
        "rc $brc, summary x,y,z $got (sweep $sw), 7/rev z roll pitch $gotr, collect $gotc, collect --json $gotj" \
        "inf,inf as sweep, inf inf <finite>, inf inf, 1000000000000 x2"
    head -n 1 "$OUT/summary.csv" | grep -q "isolator_weight_n" && head -n 1 "$OUT/summary.csv" | grep -q "static_deflection_m"
    check "summary header: units in the names" $? "$(head -n 1 "$OUT/summary.csv")" "isolator_weight_n, static_deflection_m"
fi
left=$(temporaries "$OUT")
check "no temporary file left" $([ "$left" = 0 ]; echo $?) "$left" 0

# collect: CSV and JSON
run collect "$OUT"
check "collect: exit 0" "$rc" "$rc ($err)" 0
printf '%s\n' "$out" >"$TMP/collect.csv"
if [ $have_python = 1 ]; then
    msg=$(csv_ok "$TMP/collect.csv" 5)
    check "collect CSV: 5 rows" $? "$msg" "5 rows"
    cmp -s <(sort "$TMP/collect.csv") <(sort "$OUT/summary.csv")
    check "collect CSV: the summary's rows" $? "$(diff <(sort "$TMP/collect.csv") <(sort "$OUT/summary.csv") | head -3)" "the same rows"
    run collect "$OUT" --json -o "$TMP/collect.json"
    msg=$(python3 - "$TMP/collect.json" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1]))
st = {r["case"]: (r["status"], r["exit_code"], r["result"], r["error"]) for r in d}
want = {"broken": ("invalid_input", 2, None, "broken.error.json"), "case01": ("ok", 0, "case01.json", None)}
if len(d) != 5 or any(st.get(k) != v for k, v in want.items()):
    print(len(d), st); sys.exit(1)
if not isinstance(d[1]["isolator_weight_n"], float): print("weight", d[1]["isolator_weight_n"]); sys.exit(1)
EOF
    )
    check "collect --json -o: 5 cases, status, exit code, files, numbers" $? "$msg" "5 rows as expected"
fi

# Standard input is no batch case (it could be neither hashed nor read
# again: a result without a record, lost by collect).
run batch - --task solve --out "$TMP/bstdin" <"$SRC/problems/kaman1968/case01.yaml"
[ "$rc" = 1 ] && [[ $err == *"'-' (standard input) cannot be a batch case"* ]] && [ ! -e "$TMP/bstdin/-.json" ]
check "batch -: refused, exit 1, nothing written" $? "$rc ($err)" "1"
# A directory with solve and optimize cases: each row fills its own task's
# columns only (the optimize row had its optimum in the solve columns too,
# and the solve row its figures in the opt_ columns).
MIX="$TMP/mix"
run batch "$SRC/problems/kaman1968/case01.yaml" --task solve --out "$MIX"
run batch "$SRC/problems/kaman1968/tune-case01.yaml" --task optimize --out "$MIX"
run collect "$MIX"
printf '%s\n' "$out" >"$TMP/mix.csv"
if [ $have_python = 1 ]; then
    msg=$(python3 - "$TMP/mix.csv" <<'EOF'
import csv, sys
r = {x["case"]: x for x in csv.DictReader(open(sys.argv[1]))}
s, o = r["case01"], r["tune-case01"]
e = []
if not s["isolator_weight_n"] or s["opt_isolator_weight_n"] or s["opt_E_z_Nrev_ratio"]: e.append("solve row: %s / %s" % (s["isolator_weight_n"], s["opt_isolator_weight_n"]))
if o["isolator_weight_n"] or o["E_z_Nrev_ratio"] or not o["opt_isolator_weight_n"]: e.append("optimize row: %s / %s" % (o["isolator_weight_n"], o["opt_isolator_weight_n"]))
if o.get("objective_unit") != "N": e.append("objective_unit %r, want 'N' (tune-case01.json's)" % o.get("objective_unit"))
if e: print("; ".join(e)); sys.exit(1)
EOF
    )
    check "collect, solve and optimize mixed: each row its own task's columns" $? "$msg" "solve: plain columns; optimize: opt_ columns"
fi

# ------------------------------------------------------------------------
# Resume

before=$(stamps "$OUT")
sleep 0.02
run batch "$S"/*.yaml --task solve --out "$OUT" -j 2
after=$(stamps "$OUT")
[ "$rc" = 7 ] && [ "$before" = "$after" ]
check "rerun: nothing recomputed (inode, mtime), exit 7 again" $? "$rc, $(diff <(echo "$before") <(echo "$after") | head -2)" "7, no change"
if [ $have_python = 1 ]; then
    st="$(field "$OUT/summary.csv" broken status) $(field "$OUT/summary.csv" case02 status)"
    [ "$st" = "invalid_input ok" ]
    check "rerun: the summary keeps every row" $? "\"$st\"" "\"invalid_input ok\""
fi

# A changed spec is recomputed; the others are not.
echo "# changed" >>"$S/case02.yaml"
before=$(stamps "$OUT" | grep -v case02)
c2=$(stat -c '%i %y' "$OUT/case02.json")
run batch "$S"/*.yaml --task solve --out "$OUT" -j 2
[ "$rc" = 7 ] && [ "$(stamps "$OUT" | grep -v case02)" = "$before" ] && [ "$(stat -c '%i %y' "$OUT/case02.json")" != "$c2" ]
check "a changed spec is recomputed, only it" $? "$rc, case02 $(stat -c '%i %y' "$OUT/case02.json") (was $c2)" "7, a new case02.json"
"$BIN" solve "$S/case02.yaml" --json | cmp -s - "$OUT/case02.json"
check "the recomputed result equals solve --json" $? "differs" "equal"

# A spec that became broken loses its result and gets an error file.
sed -i 's/^rotor:.*/rotor: {blades: 2.5, speed: "413 rpm"}/' "$S/case04.yaml"
run batch "$S"/*.yaml --task solve --out "$OUT"
[ "$rc" = 7 ] && [ ! -e "$OUT/case04.json" ] && [ -e "$OUT/case04.error.json" ] && [ -e "$OUT/case04.done" ]
check "a spec that became broken: no result, an error file, a record" $? "$rc, $(ls "$OUT" | grep case04 | tr '\n' ' ')" "7, case04.done case04.error.json"
cp "$SRC/problems/kaman1968/case04.yaml" "$S/"
run batch "$S"/*.yaml --task solve --out "$OUT"
[ "$rc" = 7 ] && [ -e "$OUT/case04.json" ] && [ ! -e "$OUT/case04.error.json" ]
check "fixed again: the result is back, the error file gone" $? "$rc, $(ls "$OUT" | grep case04 | tr '\n' ' ')" "case04.done case04.json"

# Usage
run batch "$S/case01.yaml" --out "$TMP/x"
check "no --task: exit 1" $([ "$rc" = 1 ]; echo $?) "$rc" 1
run batch "$S/case01.yaml" --task solve
check "no --out: exit 1" $([ "$rc" = 1 ]; echo $?) "$rc" 1
run batch "$S/case01.yaml" --task solve --out "$TMP/x" --shard 2/2
check "--shard 2/2: exit 1" $([ "$rc" = 1 ]; echo $?) "$rc ($err)" 1

# --task pareto: refused while the command is absent; once it exists, a
# case's exit code and report are the single command's.
if "$BIN" pareto --help >/dev/null 2>&1; then
    P="$SRC/problems/kaman1968/tune-case04.yaml"
    "$BIN" pareto "$P" --json >"$TMP/pareto.json" 2>/dev/null
    prc=$?
    run batch "$P" --task pareto --out "$TMP/pareto"
    code=$(sed -n 's/^exit_code //p' "$TMP/pareto/tune-case04.done" 2>/dev/null)
    [ -z "$code" ] && code=$(python3 -c "import json; print(json.load(open('$TMP/pareto/tune-case04.error.json'))['exit_code'])" 2>/dev/null)
    same=0
    if [ "$prc" = 0 ]; then
        diff <(grep -v '"seconds"' "$TMP/pareto.json") <(grep -v '"seconds"' "$TMP/pareto/tune-case04.json") >/dev/null 2>&1
        same=$?
    fi
    [ "$code" = "$prc" ] && [ $same = 0 ]
    check "--task pareto: the case's exit code and report are the single command's" $? "exit $code, report differs: $same" "exit $prc"
else
    run batch "$S/case01.yaml" --task pareto --out "$TMP/pareto"
    [ "$rc" = 1 ] && [[ $err == *"no pareto command"* ]] && [ ! -e "$TMP/pareto" ]
    check "--task pareto without the pareto command: exit 1, a message, nothing written" $? "$rc \"$err\"" "1"
fi

# ------------------------------------------------------------------------
# Stems: specs of the same name in different folders

mkdir -p "$TMP/a" "$TMP/b"
cp "$S/case01.yaml" "$TMP/a/dup.yaml"
cp "$S/case03.yaml" "$TMP/b/dup.yaml"
run batch "$TMP/b/dup.yaml" "$TMP/a/dup.yaml" "$S/case02.yaml" --task solve --out "$TMP/dup"
"$BIN" solve "$TMP/b/dup.yaml" --json | cmp -s - "$TMP/dup/b-dup.json"
r1=$?
[ "$rc" = 0 ] && [ -e "$TMP/dup/a-dup.json" ] && [ $r1 = 0 ] && [ -e "$TMP/dup/case02.json" ]
check "same stem in two folders: a-dup.json, b-dup.json (each its own spec's)" $? "$rc, $(ls "$TMP/dup" | tr '\n' ' ')" "a-dup.json b-dup.json case02.json"

# A stem is stable: given b/dup.yaml alone, the same DIR keeps b-dup for it
# (it was "dup": recomputed under a second name, listed twice by collect).
before=$(stamps "$TMP/dup")
run batch "$TMP/b/dup.yaml" --task solve --out "$TMP/dup"
n=$("$BIN" collect "$TMP/dup" | tail -n +2 | wc -l)
[ "$rc" = 0 ] && [ "$(stamps "$TMP/dup")" = "$before" ] && [ "$n" = 3 ] && [ ! -e "$TMP/dup/dup.json" ]
check "rerun with b/dup.yaml alone: its stem b-dup kept, nothing recomputed, 3 cases" $? "$rc, $n cases, $(ls "$TMP/dup" | tr '\n' ' ')" "0, 3 cases, no dup.json"
# and the other way round: dup first, then both: b keeps "dup", a gets a-dup
run batch "$TMP/b/dup.yaml" --task solve --out "$TMP/dup2"
run batch "$TMP/a/dup.yaml" "$TMP/b/dup.yaml" --task solve --out "$TMP/dup2"
"$BIN" solve "$TMP/a/dup.yaml" --json | cmp -s - "$TMP/dup2/a-dup.json"
r1=$?
"$BIN" solve "$TMP/b/dup.yaml" --json | cmp -s - "$TMP/dup2/dup.json"
[ "$rc" = 0 ] && [ $r1 = 0 ] && [ $? = 0 ] && [ "$(ls "$TMP/dup2"/*.done | wc -l)" = 2 ]
check "b/dup.yaml first (dup), then with a/dup.yaml: dup.json is b's, a-dup.json a's" $? "$rc, $(ls "$TMP/dup2" | tr '\n' ' ')" "0, a-dup dup"

# De-duplication never gives two cases one stem (a/dup -> a-dup, taken by
# a-dup.yaml; a-dup-2 taken by a-dup-2.yaml).
U="$TMP/uniq"
mkdir -p "$U/a" "$U/b"
cp "$S/case01.yaml" "$U/a/dup.yaml"
cp "$S/case02.yaml" "$U/b/dup.yaml"
cp "$S/case03.yaml" "$U/a-dup.yaml"
cp "$S/case04.yaml" "$U/a-dup-2.yaml"
(cd "$U" && "$BIN" batch a/dup.yaml b/dup.yaml a-dup.yaml a-dup-2.yaml --task solve --out out >/dev/null 2>&1)
rc=$?
if [ $have_python = 1 ]; then
    msg=$(cd "$U" && python3 - "$BIN" <<'EOF2'
import csv, subprocess, sys
rows = list(csv.DictReader(open("out/summary.csv")))
stems = [r["case"] for r in rows]
bad = []
if len(set(stems)) != 4: bad.append("stems %s" % stems)
for r in rows:
    want = subprocess.run([sys.argv[1], "solve", r["spec"], "--json"], capture_output=True).stdout
    if open("out/" + r["case"] + ".json", "rb").read() != want: bad.append(r["case"] + " is not " + r["spec"])
if bad: print("; ".join(bad)); sys.exit(1)
EOF2
    )
    [ "$rc" = 0 ] && [ -z "$msg" ]
    check "a/dup b/dup a-dup a-dup-2: four stems, each result its own spec's" $? "$rc, $msg" "0, 4 distinct"
    "$BIN" collect "$U/out" >"$TMP/uniq-collect.csv"
    cmp -s "$U/out/summary.csv" "$TMP/uniq-collect.csv"
    check "summary.csv and collect in the same order (by case)" $? "$(diff "$U/out/summary.csv" "$TMP/uniq-collect.csv" | head -4)" "identical"
fi

# "X.error" is reserved: foo.error.yaml's result would be foo's error file.
E="$TMP/errstem"
mkdir -p "$E"
cp "$S/case01.yaml" "$E/foo.yaml"
cp "$S/case02.yaml" "$E/foo.error.yaml"
run batch "$E/foo.yaml" "$E/foo.error.yaml" --task solve --out "$E/out"
"$BIN" solve "$E/foo.yaml" --json | cmp -s - "$E/out/foo.json"
r1=$?
"$BIN" solve "$E/foo.error.yaml" --json | cmp -s - "$E/out/foo_error.json"
r2=$?
n=$("$BIN" collect "$E/out" | tail -n +2 | wc -l)
[ "$rc" = 0 ] && [ $r1 = 0 ] && [ $r2 = 0 ] && [ ! -e "$E/out/foo.error.json" ] && [ "$n" = 2 ]
check "foo.yaml + foo.error.yaml: stems foo and foo_error, each its own result, 2 cases" $? \
    "$rc, $r1$r2, $n cases, $(ls "$E/out" | tr '\n' ' ')" "0, 00, 2 cases"
# an older directory where case foo.error's result is foo.error.json: no
# phantom case foo
mkdir -p "$E/old"
mv "$E/out/foo_error.json" "$E/old/foo.error.json"
mv "$E/out/foo_error.done" "$E/old/foo.error.done"
got=$("$BIN" collect "$E/old" | tail -n +2 | cut -d, -f1,4 | tr '\n' ' ')
[ "$got" = "foo.error,ok " ]
check "collect: a result named X.error.json with X.error's record is no case X" $? "$got" "foo.error,ok"

# A spec path starting with '-' is a spec for the nested command too.
mkdir -p "$TMP/dash"
cp "$S/case01.yaml" "$TMP/dash/-x.yaml"
(cd "$TMP/dash" && "$BIN" batch --task solve --out d -- -x.yaml >/dev/null 2>"$TMP/err")
rc=$?
(cd "$TMP/dash" && "$BIN" solve --json -- -x.yaml) | cmp -s - "$TMP/dash/d/-x.json"
r1=$?
check "batch -- -x.yaml: exit 0, the result is solve's" $([ "$rc" = 0 ] && [ $r1 = 0 ]; echo $?) "$rc ($(cat "$TMP/err"), $(ls "$TMP/dash/d" | tr '\n' ' '))" "0, -x.json"

# --plot draws solve cases only: refused before any case runs
run batch "$SRC/problems/kaman1968/tune-case01.yaml" --task optimize --out "$TMP/plotopt" --plot "$TMP/plotopt.svg"
[ "$rc" = 1 ] && [ ! -e "$TMP/plotopt" ] && [[ $err == *"--task solve"* ]]
check "batch --task optimize --plot: exit 1 up front, nothing run" $? "$rc ($err), $(ls "$TMP/plotopt" 2>&1 | head -c 80)" "1, no directory"

# published_differs keeps the command's line on stderr in the message column
cp "$S/case01.yaml" "$TMP/pd.yaml"
printf 'published:\n  - {figure: effectivity, at: N/rev, direction: z, min: 1.0e9}\n' >>"$TMP/pd.yaml"
run batch "$TMP/pd.yaml" --task solve --out "$TMP/pd"
if [ $have_python = 1 ]; then
    "$BIN" collect "$TMP/pd" >"$TMP/pd-collect.csv"
    got="$(field "$TMP/pd/summary.csv" pd status)|$(field "$TMP/pd/summary.csv" pd message)"
    got2="$(field "$TMP/pd-collect.csv" pd message)"
    [ "$rc" = 0 ] && [[ $got == "published_differs|"*"not reproduced"* ]] && [ "$got2" = "${got#*|}" ]
    check "published_differs: the command's stderr in the message column (summary and collect)" $? "$rc, $got / $got2" "0, published_differs|...not reproduced..."
fi

# ------------------------------------------------------------------------
# Shards

ALL=("$SRC"/problems/kaman1968/case0*.yaml)
run batch "${ALL[@]}" --task solve --out "$TMP/sh0" --shard 0/3
r0=$rc
run batch "${ALL[@]}" --task solve --out "$TMP/sh1" --shard 1/3
r1=$rc
SLURM_ARRAY_TASK_ID=7 SLURM_ARRAY_TASK_MIN=5 SLURM_ARRAY_TASK_COUNT=3 "$BIN" batch "${ALL[@]}" --task solve --out "$TMP/sh2" >/dev/null 2>&1
r2=$?
SLURM_STEP_NUM_TASKS=3 SLURM_PROCID=1 "$BIN" batch "${ALL[@]}" --task solve --out "$TMP/sh1s" >/dev/null 2>&1
s1s=$(cd "$TMP/sh1s" && ls *.done | tr '\n' ' ')
s0=$(cd "$TMP/sh0" && ls *.done | tr '\n' ' ')
s1=$(cd "$TMP/sh1" && ls *.done | tr '\n' ' ')
s2=$(cd "$TMP/sh2" && ls *.done | tr '\n' ' ')
union=$(printf '%s\n' $s0 $s1 $s2 | sort | tr '\n' ' ')
all=$(for f in "${ALL[@]}"; do basename "$f" .yaml; done | sed 's/$/.done/' | sort | tr '\n' ' ')
[ "$r0$r1$r2" = 000 ] && [ "$union" = "$all" ] && [ "$(printf '%s\n' $s0 $s1 $s2 | sort | uniq -d)" = "" ]
check "--shard 0/3, 1/3 and the Slurm array's third task partition the cases" $? "$r0$r1$r2: [$s0] [$s1] [$s2]" "000, a partition of [$all]"
[ "$s1s" = "$s1" ]
check "srun -n 3 without MPI (SLURM_PROCID=1 of SLURM_STEP_NUM_TASKS=3) = --shard 1/3" $? "[$s1s]" "[$s1]"
[ "$s0" = "case01.done case04.done case07.done " ] && [ "$s2" = "case03.done case06.done case09.done " ]
check "shards: cases i with i % N == I in the sorted order" $? "[$s0] [$s2]" "[case01 case04 case07] [case03 case06 case09]"
if [ $have_python = 1 ]; then
    st="$(field "$TMP/sh0/summary.csv" case02 status) $(field "$TMP/sh0/summary.csv" case01 status)"
    [ "$st" = "pending ok" ]
    check "a shard's summary: the other shards' cases pending" $? "\"$st\"" "\"pending ok\""
fi

# ------------------------------------------------------------------------
# SIGKILL at random moments, then a resume

TUNE=("$SRC"/problems/kaman1968/tune-*.yaml)
REF="$TMP/ref"
run batch "${TUNE[@]}" --task optimize --out "$REF" -j 2
check "optimize batch (reference): exit 0" "$rc" "$rc ($err)" 0
K="$TMP/killed"
RANDOM=20261215
seen_finished=""
rewritten=0
badcsv=0
for round in 1 2 3 4 5; do
    delay=$(printf '0.%03d' $((20 + RANDOM % 380)))
    setsid "$BIN" batch "${TUNE[@]}" --task optimize --out "$K" -j 2 >/dev/null 2>&1 &
    pid=$!
    sleep "$delay"
    kill -KILL -- "-$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    # What was finished before this round must be untouched.
    now=$(stamps "$K")
    while read -r line; do
        [ -z "$line" ] && continue
        grep -qxF "$line" <<<"$now" || { rewritten=$((rewritten + 1)); echo "  rewritten: $line"; }
    done <<<"$seen_finished"
    # Finished now: results with a record.
    seen_finished=$(cd "$K" 2>/dev/null && for f in *.done; do [ -e "$f" ] || continue; s=${f%.done}; stat -c '%n %i %y' "$f" "$s.json" 2>/dev/null; done | sort)
    if [ -e "$K/summary.csv" ]; then csv_ok "$K/summary.csv" ${#TUNE[@]} >/dev/null || badcsv=$((badcsv + 1)); fi
    echo "  kill round $round after ${delay} s: $(ls "$K"/*.done 2>/dev/null | wc -l | tr -d ' ') finished, $(temporaries "$K") temporaries"
done
run batch "${TUNE[@]}" --task optimize --out "$K" -j 2
check "resume after the kills: exit 0" "$rc" "$rc ($err)" 0
now=$(stamps "$K")
while read -r line; do
    [ -z "$line" ] && continue
    grep -qxF "$line" <<<"$now" || { rewritten=$((rewritten + 1)); echo "  rewritten: $line"; }
done <<<"$seen_finished"
check "no finished result rewritten by a resume" $([ $rewritten = 0 ]; echo $?) "$rewritten rewritten" 0
msg=$(same_results "$REF" "$K")
check "after kills and resume: every result equals the uninterrupted run's" $? "$msg" "equal"
left=$(temporaries "$K")
check "after kills and resume: no temporary file" $([ "$left" = 0 ]; echo $?) "$left" 0
check "summary.csv parsed after every kill" $([ $badcsv = 0 ]; echo $?) "$badcsv bad" 0
n=$(ls "$K"/*.done | wc -l | tr -d ' ')
check "every case has a record" $([ "$n" = ${#TUNE[@]} ]; echo $?) "$n" "${#TUNE[@]}"

# SIGTERM: exit 143, nothing partial; the resume finishes.
T="$TMP/term"
"$BIN" batch "${TUNE[@]}" --task optimize --out "$T" -j 2 >/dev/null 2>"$TMP/term.err" &
pid=$!
started "$T"
sleep 0.05
kill -TERM "$pid"
wait "$pid"
rc=$?
left=$(temporaries "$T")
nres=$(ls "$T"/*.json 2>/dev/null | grep -cv '\.error\.json$')
ndone=$(ls "$T"/*.done 2>/dev/null | wc -l | tr -d ' ')
if [ "$rc" = 0 ]; then
    echo "  (the batch finished before SIGTERM)"
    ok
else
    [ "$rc" = 143 ] && [ "$left" = 0 ] && [ "$nres" = "$ndone" ] && grep -q "signal 15" "$TMP/term.err"
    check "SIGTERM: exit 143, no temporary, a record for each result, a message" $? \
        "$rc, $left temporaries, $nres results / $ndone records, \"$(cat "$TMP/term.err")\"" "143, 0, equal"
fi
# collect and summary.csv agree on every case collect lists, and an
# interrupted case is among them (it was dropped: no file told of it).
if [ $have_python = 1 ] && [ "$rc" != 0 ]; then
    "$BIN" collect "$T" >"$TMP/term-collect.csv" 2>/dev/null
    msg=$(python3 - "$T/summary.csv" "$TMP/term-collect.csv" <<'EOF2'
import csv, sys
s = {r["case"]: r for r in csv.DictReader(open(sys.argv[1]))}
c = {r["case"]: r for r in csv.DictReader(open(sys.argv[2]))}
bad = [k for k in c if c[k] != s.get(k)]
intr = [k for k in s if s[k]["status"] == "interrupted"]
missing = [k for k in intr if k not in c]
if bad or missing: print("rows differ: %s; interrupted not in collect: %s" % (bad, missing)); sys.exit(1)
EOF2
    )
    check "after SIGTERM: collect lists the interrupted cases, its rows are the summary's" $? "$msg" "the same rows"
fi
run batch "${TUNE[@]}" --task optimize --out "$T" -j 2
msg=$(same_results "$REF" "$T")
[ "$rc" = 0 ] && [ -z "$msg" ]
check "after SIGTERM, the resume gives the uninterrupted results" $? "$rc $msg" "0, equal"

# SIGINT twice: exits at once with 130, nothing partial.
I="$TMP/int"
"$BIN" batch "${TUNE[@]}" --task optimize --out "$I" -j 2 >/dev/null 2>&1 &
pid=$!
started "$I"
sleep 0.03
kill -INT "$pid"
kill -INT "$pid" 2>/dev/null
wait "$pid"
rc=$?
left=$(temporaries "$I")
if [ "$rc" = 0 ]; then
    echo "  (the batch finished before SIGINT)"
    ok
else
    [ "$rc" = 130 ] && [ "$left" = 0 ]
    check "SIGINT twice: exit 130, no temporary" $? "$rc, $left" "130, 0"
fi

# ------------------------------------------------------------------------
# --case-timeout

SEP="$SRC/problems/kaman1968/tune-case06-separation.yaml"
run batch "$SEP" "$SRC/problems/kaman1968/tune-case04.yaml" --task optimize --out "$TMP/to" --case-timeout 0.002
st=""
[ $have_python = 1 ] && st="$(field "$TMP/to/summary.csv" tune-case06-separation status)"
[ "$rc" = 7 ] && [ ! -e "$TMP/to/tune-case06-separation.done" ] && [ -e "$TMP/to/tune-case06-separation.error.json" ] &&
    [ "$(temporaries "$TMP/to")" = 0 ] && { [ $have_python = 0 ] || [ "$st" = timeout ]; }
check "--case-timeout: exit 7, status timeout, an error file, no record, no temporary" $? \
    "$rc, $st, $(ls -a "$TMP/to" | tr '\n' ' ')" "7, timeout"
run batch "$SEP" "$SRC/problems/kaman1968/tune-case04.yaml" --task optimize --out "$TMP/to"
[ "$rc" = 0 ] && [ -e "$TMP/to/tune-case06-separation.done" ] && [ ! -e "$TMP/to/tune-case06-separation.error.json" ]
check "after a timeout, a rerun without the limit finishes the case" $? "$rc, $(ls "$TMP/to" | tr '\n' ' ')" "0"

# Stale results: the spec changes, and the rerun ends the case as a timeout
# (or, for another shard's case, leaves it pending): neither summary.csv nor
# collect may show the old result's figures.
ST="$TMP/stale"
mkdir -p "$TMP/stale-specs"
cp "$SEP" "$SRC/problems/kaman1968/tune-case01.yaml" "$TMP/stale-specs/"
STS=("$TMP/stale-specs/tune-case01.yaml" "$TMP/stale-specs/tune-case06-separation.yaml")
run batch "${STS[@]}" --task optimize --out "$ST"
r0=$rc
echo "# changed" >>"$TMP/stale-specs/tune-case06-separation.yaml"
run batch "${STS[@]}" --task optimize --out "$ST" --case-timeout 0.002
if [ $have_python = 1 ]; then
    "$BIN" collect "$ST" >"$TMP/stale-collect.csv"
    got="$(field "$ST/summary.csv" tune-case06-separation status)/$(field "$ST/summary.csv" tune-case06-separation objective_value)/$(field "$TMP/stale-collect.csv" tune-case06-separation status)/$(field "$TMP/stale-collect.csv" tune-case06-separation objective_value)"
    [ "$r0" = 0 ] && [ "$got" = "timeout//timeout/" ] && [ ! -e "$ST/tune-case06-separation.json" ]
    check "changed spec, rerun times out: no old result or figures (summary/collect)" $? \
        "$r0, $got, $(ls "$ST" | tr '\n' ' ')" "0, timeout//timeout/, no tune-case06-separation.json"
fi
# the same for another shard's case: pending in the summary and in collect
SH="$TMP/stale-shard"
run batch "${STS[@]}" --task optimize --out "$SH"
echo "# changed" >>"$TMP/stale-specs/tune-case06-separation.yaml"
run batch "${STS[@]}" --task optimize --out "$SH" --shard 0/2
if [ $have_python = 1 ]; then
    "$BIN" collect "$SH" >"$TMP/stale-collect.csv"
    got="$(field "$SH/summary.csv" tune-case06-separation status)/$(field "$SH/summary.csv" tune-case06-separation objective_value)/$(field "$TMP/stale-collect.csv" tune-case06-separation status)/$(field "$TMP/stale-collect.csv" tune-case06-separation objective_value)"
    [ "$got" = "pending//pending/" ]
    check "changed spec of another shard: pending, no old figures (summary/collect)" $? "$got" "pending//pending/"
    cmp -s "$SH/summary.csv" "$TMP/stale-collect.csv"
    check "summary.csv and collect: the same rows in the same order" $? "$(diff "$SH/summary.csv" "$TMP/stale-collect.csv" | head -4)" "identical"
fi

# ------------------------------------------------------------------------
# MPI

if ! command -v mpirun >/dev/null 2>&1; then
    echo "  mpirun not found: MPI tests skipped"
elif ! grep -aq 'libmpi\.so\.40' "$BIN"; then # dlopen'd under a launcher (src/cli/mpi.c), not linked
    echo "  isotune built without MPI: MPI tests skipped"
else
    M="$TMP/mpi"
    # Shared memory only (no network probing); root needs --allow-run-as-root.
    # Open MPI leaks at MPI_Finalize: no leak check for the ranks (ASan build).
    MPIRUN=(mpirun --oversubscribe -n 2 --mca btl self,vader --mca plm isolated)
    [ "$(id -u)" = 0 ] && MPIRUN+=(--allow-run-as-root)
    ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 "${MPIRUN[@]}" "$BIN" batch "${TUNE[@]}" \
        --task optimize --out "$M" -j 1 >"$TMP/mpi.out" 2>&1
    rc=$?
    if [ "$rc" != 0 ] && grep -q "plm" "$TMP/mpi.out"; then
        MPIRUN=(mpirun --oversubscribe -n 2 --mca btl self,vader)
        [ "$(id -u)" = 0 ] && MPIRUN+=(--allow-run-as-root)
        ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 "${MPIRUN[@]}" "$BIN" batch "${TUNE[@]}" \
            --task optimize --out "$M" -j 1 >"$TMP/mpi.out" 2>&1
        rc=$?
    fi
    check "mpirun -n 2 batch: exit 0" "$rc" "$rc ($(head -c 600 "$TMP/mpi.out"))" 0
    msg=$(same_results "$REF" "$M")
    check "mpirun -n 2: the same results as the local batch" $? "$msg" "equal"
    r1=$(grep -l "rank 1 " "$M"/*.done 2>/dev/null | wc -l | tr -d ' ')
    r0=$(grep -l "rank 0 " "$M"/*.done 2>/dev/null | wc -l | tr -d ' ')
    [ "$r0" -gt 0 ] && [ "$r1" -gt 0 ] && [ $((r0 + r1)) = ${#TUNE[@]} ]
    check "mpirun -n 2: cases ran on both ranks" $? "rank 0: $r0, rank 1: $r1" "both > 0, ${#TUNE[@]} in all"
    cp "$SRC/problems/kaman1968/tune-case04.yaml" "$TMP/mpi-good.yaml"
    ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 "${MPIRUN[@]}" "$BIN" batch "$S/broken.yaml" \
        "$TMP/mpi-good.yaml" --task solve --out "$TMP/mpi2" >"$TMP/mpi.out" 2>&1
    rc=$?
    [ "$rc" = 7 ] && [ -e "$TMP/mpi2/broken.error.json" ] && [ -e "$TMP/mpi2/mpi-good.json" ]
    check "mpirun -n 2 with a broken spec: exit 7, its error file, the other result" $? \
        "$rc, $(ls "$TMP/mpi2" | tr '\n' ' ')" "7"
    # SIGTERM to mpirun, then a resume under mpirun: the local guarantees.
    MT="$TMP/mpi-term"
    ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 "${MPIRUN[@]}" "$BIN" batch "${TUNE[@]}" \
        --task optimize --out "$MT" -j 1 >"$TMP/mpi.out" 2>&1 &
    pid=$!
    started "$MT"
    sleep 0.05
    kill -TERM "$pid"
    wait "$pid"
    trc=$?
    ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 "${MPIRUN[@]}" "$BIN" batch "${TUNE[@]}" \
        --task optimize --out "$MT" -j 1 >"$TMP/mpi.out" 2>&1
    rc=$?
    msg=$(same_results "$REF" "$MT")
    r=$?
    left=$(temporaries "$MT")
    [ $r = 0 ] && [ "$rc" = 0 ] && [ "$left" = 0 ]
    check "mpirun: SIGTERM (mpirun exit $trc), then a resume: the local results, no temporary" $? "$rc, $msg, $left" "0, equal, 0"
    before=$(stamps "$M")
    ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 "${MPIRUN[@]}" "$BIN" batch "${TUNE[@]}" \
        --task optimize --out "$M" >/dev/null 2>&1
    rc=$?
    [ "$rc" = 0 ] && [ "$(stamps "$M")" = "$before" ]
    check "mpirun resume: nothing recomputed" $? "$rc" "0, no change"
    # isotune pareto under mpirun: the chains spread over the ranks, and the
    # front is byte-identical to the local -j 1 front.
    PF="$SRC/problems/kaman1968/pareto-case06-free.yaml"
    "$BIN" pareto "$PF" --points 21 --json > "$TMP/pareto-local.json" 2>/dev/null
    ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 "${MPIRUN[@]}" "$BIN" pareto "$PF" --points 21 \
        --json > "$TMP/pareto-mpi.json" 2>"$TMP/mpi.out"
    rc=$?
    [ "$rc" = 0 ] && cmp -s "$TMP/pareto-local.json" "$TMP/pareto-mpi.json"
    check "mpirun -n 2 pareto: the local front, byte for byte" $? "$rc ($(head -c 300 "$TMP/mpi.out"))" "0, identical"
    # pareto as a batch case, on rank 0 (forked) and on rank 1 (in-process):
    # the plain command's report, never MPI inside (it hung in a collective,
    # and rank 1's case was "ok" with no result).
    MP="$TMP/mpi-pareto"
    PS=("$PF" "$SRC/problems/kaman1968/tune-case01.yaml" "$SRC/problems/kaman1968/tune-case04.yaml")
    ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 timeout 120 "${MPIRUN[@]}" "$BIN" batch "${PS[@]}" \
        --task pareto --out "$MP" >"$TMP/mpi.out" 2>&1
    rc=$?
    same=0
    for p in "${PS[@]}"; do
        b=$(basename "$p" .yaml)
        "$BIN" pareto "$p" --json 2>/dev/null | cmp -s - "$MP/$b.json" && same=$((same + 1))
    done
    r1=$(grep -l "rank 1 " "$MP"/*.done 2>/dev/null | wc -l | tr -d ' ')
    [ "$rc" = 0 ] && [ $same = 3 ] && [ "$r1" -gt 0 ]
    check "mpirun -n 2 batch --task pareto: exit 0, each report the plain command's, rank 1 ran some" $? \
        "$rc, $same of 3 equal, rank 1 ran $r1 ($(head -c 300 "$TMP/mpi.out"))" "0, 3 of 3, > 0"
    # SIGTERM to mpirun while both ranks are mid-case (each NLopt evaluation
    # slowed): rank 1 stops its case too, and rank 0 writes the final summary
    # and its message before mpirun's kill; nothing partial is left.
    if [ -n "${SLOW_NLOPT:-}" ] && [ -e "${SLOW_NLOPT:-}" ]; then
        MS="$TMP/mpi-slow"
        rm -f "$TMP/marker"
        SLOW_NLOPT_US=300000 SLOW_NLOPT_MARKER="$TMP/marker" ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0:verify_asan_link_order=0 \
            "${MPIRUN[@]}" -x LD_PRELOAD="$SLOW_NLOPT" -x SLOW_NLOPT_US -x SLOW_NLOPT_MARKER -x ASAN_OPTIONS \
            "$BIN" batch "${TUNE[@]:0:4}" --task optimize --out "$MS" >/dev/null 2>"$TMP/mpi-slow.err" &
        pid=$!
        for k in $(seq 600); do [ -e "$TMP/marker" ] && break; sleep 0.05; done
        sleep 0.7
        kill -TERM "$pid"
        wait "$pid"
        left=$(temporaries "$MS")
        nint=$(grep -c ',interrupted,' "$MS/summary.csv" 2>/dev/null)
        grep -q "stopped by signal 15" "$TMP/mpi-slow.err" && [ "$left" = 0 ] && [ "$nint" -ge 2 ]
        check "mpirun, SIGTERM mid-case on both ranks: the stop message, both cases interrupted, no temporary" $? \
            "\"$(head -c 300 "$TMP/mpi-slow.err")\", $nint interrupted, $left temporaries" "the message, >= 2, 0"
        ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 "${MPIRUN[@]}" "$BIN" batch "${TUNE[@]:0:4}" \
            --task optimize --out "$MS" >/dev/null 2>&1
        rc=$?
        n=$(ls "$MS"/*.done | wc -l | tr -d ' ')
        [ "$rc" = 0 ] && [ "$n" = 4 ] && [ "$(temporaries "$MS")" = 0 ]
        check "mpirun: after that SIGTERM, a rerun resumes and finishes" $? "$rc, $n records" "0, 4"
    else
        echo "  SLOW_NLOPT not set: the MPI mid-case SIGTERM test skipped"
    fi
fi

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
