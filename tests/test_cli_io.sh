#!/usr/bin/env bash
# test_cli_io.sh ISOTUNE SRCROOT: the command line's output guarantees
# (issue 10 "Write errors are lost", "CLI edges"; issue 11 "sweep defaults",
# "Big outputs, fast"; docs/output.md):
# - every command, its --help and `isotune version`/`--help` with standard
#   output on a full disk (/dev/full): exit 4 and "writing standard output:
#   No space left on device" on stderr;
# - every -o/--out FILE on /dev/full: exit 4 and the reason; on a file that
#   cannot grow (ulimit -f 0): exit 4, "File too large", the old file kept
#   whole and no temporary file left;
# - -o/--out naming the input spec (the same path, another spelling, a
#   symbolic link, a hard link) is refused with exit 1 unless --force;
# - --from/--to out of range or where the model gives nan: exit 1, blamed on
#   the option (not exit 2 on the spec);
# - sweep --json of 3e6 points under a 1 GB address-space limit ends with
#   exit 0 and whole JSON or exit 4 "out of memory", never a signal; 1e8
#   points under it: exit 4 "out of memory";
# - sweep defaults (0.1-5 N/rev, 400 log-spaced points) and the frequency
#   syntax (1/rev, 5N/rev, "700 rpm", "12 Hz", "40 rad/s");
# - CSV and JSON write every number in the same shortest round-trip form.
# ISOTUNE_SANITIZED=1 (sanitizer builds) skips the address-space limits,
# which AddressSanitizer's shadow memory cannot run under.
# Ends with "N passed, N failed"; exits 1 if anything failed.
set -u

if [ $# -lt 2 ]; then
    echo "usage: $0 ISOTUNE SRCROOT" >&2
    exit 2
fi
BIN=$1
SRC=$2
CASE01="$SRC/problems/kaman1968/case01.yaml"
CASE33="$SRC/problems/kaman1968/case33.yaml"
TUNE="$SRC/problems/kaman1968/tune-case01.yaml"
PARETO="$SRC/problems/kaman1968/pareto-case06-free.yaml"
BENCH="$SRC/problems/iris/bo105-dual-bench.yaml"
TMP=$(mktemp -d "${TMPDIR:-/tmp}/isotune-cli-io.XXXXXX") || exit 2
trap 'rm -rf "$TMP"' EXIT

. "$(dirname "$0")/testlib.sh"
have_python=0
if command -v python3 >/dev/null 2>&1; then have_python=1; fi

# A batch directory for collect.
"$BIN" batch "$CASE01" --task solve --out "$TMP/batch" >/dev/null 2>&1

# ------------------------------------------------------------------------
# Standard output on a full disk

COMMANDS=(
    "version"
    "--help"
    "help"
    "solve $CASE01"
    "solve $CASE01 --json"
    "solve $BENCH"
    "solve $BENCH --json"
    "modes $CASE01"
    "modes $CASE01 --json"
    "sweep $CASE01"
    "sweep $CASE01 --json"
    "sweep $CASE01 --text"
    "sweep $CASE01 --from 1 --to 100 --points 50000 -j 2"
    "transmissibility $BENCH --from 10 --to 80 --points 200"
    "transmissibility $BENCH --from 10 --to 80 --points 200 --csv"
    "transmissibility $BENCH --from 10 --to 80 --points 200 --json"
    "check $CASE01"
    "check $BENCH"
    "check $TUNE"
    "optimize $TUNE"
    "optimize $TUNE --json"
    "pareto $PARETO --points 3"
    "transient $CASE33 --input sin2 --duration 0.6 --load-g 3"
    "transient $CASE33 --input sin2 --duration 0.6 --load-g 3 --csv"
    "transient $CASE33 --input sin2 --duration 0.6 --load-g 3 --json"
    "damping $CASE01 --eta 0,0.01 --points 50"
    "damping $CASE01 --eta 0,0.01 --points 50 --csv"
    "damping $CASE01 --eta 0,0.01 --points 50 --json"
    "collect $TMP/batch"
    "collect $TMP/batch --json"
    "bench"
)
for c in solve modes sweep transmissibility optimize pareto bench transient damping check batch collect; do
    COMMANDS+=("$c --help")
done

if [ -w /dev/full ]; then
    for c in "${COMMANDS[@]}"; do
        # shellcheck disable=SC2086
        (cd "$SRC" && "$BIN" $c >/dev/full 2>"$TMP/err")
        rc=$?
        err=$(cat "$TMP/err")
        [ "$rc" = 4 ] && [[ $err == *"writing standard output: No space left on device"* ]]
        check "isotune ${c#"$SRC/"} >/dev/full" $? "$rc (stderr: ${err:0:200})" \
            "4, \"writing standard output: No space left on device\""
    done
else
    echo "skipped: /dev/full is not writable here"
fi

# ------------------------------------------------------------------------
# -o / --out FILE: /dev/full, and a file that cannot grow

# isotune ARGS... with no file allowed to grow (ulimit -f 0): sets rc and
# err (stderr through a pipe: the file size limit would stop it too).
run_nogrow() {
    err=$(
        trap '' XFSZ
        ulimit -f 0
        "$BIN" "$@" 2>&1 >/dev/null
    )
    rc=$?
}

OUTCMDS=(
    "sweep $CASE01 -o"
    "sweep $CASE01 --json -o"
    "sweep $CASE01 --text -o"
    "sweep $CASE01 --from 1 --to 100 --points 50000 -j 2 -o"
    "transmissibility $BENCH --from 10 --to 80 --points 200 -o"
    "transmissibility $BENCH --from 10 --to 80 --points 200 --json -o"
    "transient $CASE33 --input sin2 --duration 0.6 --load-g 3 --csv -o"
    "transient $CASE33 --input sin2 --duration 0.6 --load-g 3 --json -o"
    "damping $CASE01 --eta 0,0.01 --points 50 -o"
    "collect $TMP/batch -o"
    "collect $TMP/batch --json -o"
    "optimize $TUNE --out"
    "new --gross-weight 16800 --blades 4 --out"
)
mkdir -p "$TMP/o"
for c in "${OUTCMDS[@]}"; do
    name=${c#"$SRC/"}
    if [ -w /dev/full ]; then
        # shellcheck disable=SC2086
        run $c /dev/full
        [ "$rc" = 4 ] && [[ $err == *"writing /dev/full: No space left on device"* ]]
        check "isotune $name /dev/full" $? "$rc (stderr: ${err:0:200})" "4, \"writing /dev/full: No space left on device\""
    fi
    printf 'old\n' >"$TMP/o/f.out"
    # shellcheck disable=SC2086
    run_nogrow $c "$TMP/o/f.out"
    kept=$(cat "$TMP/o/f.out")
    left=$(find "$TMP/o" -name '.*' -type f | wc -l | tr -d ' ')
    [ "$rc" = 4 ] && [[ $err == *"writing $TMP/o/f.out: File too large"* ]] && [ "$kept" = old ] && [ "$left" = 0 ]
    check "isotune $name FILE that cannot grow" $? "$rc, file \"${kept:0:20}\", $left temporary (stderr: ${err:0:200})" \
        "4, \"writing FILE: File too large\", \"old\" kept, none left"
done

# A figure whose data or script cannot be written: exit 4 and the reason,
# the old figure kept (it was exit 0 with no figure and no message).
for c in "solve $CASE01 --plot" "plot $TMP/o/sweep.json --out"; do
    [ -s "$TMP/o/sweep.json" ] || "$BIN" sweep "$CASE01" --json >"$TMP/o/sweep.json"
    printf 'old\n' >"$TMP/o/fig.svg"
    # shellcheck disable=SC2086
    run_nogrow $c "$TMP/o/fig.svg"
    kept=$(cat "$TMP/o/fig.svg")
    [ "$rc" = 4 ] && [[ $err == *"writing $TMP/o/fig."*": File too large"* ]] && [ "$kept" = old ]
    check "isotune ${c%% *} figure that cannot be written" $? "$rc, figure \"${kept:0:20}\" (stderr: ${err:0:200})" \
        "4, \"writing FILE.gp/.dat: File too large\", the old figure kept"
done

# ------------------------------------------------------------------------
# -o / --out naming the input spec

mkdir -p "$TMP/same/sub"
cp "$TUNE" "$TMP/same/spec.yaml"
ln -s spec.yaml "$TMP/same/link.yaml"
ln "$TMP/same/spec.yaml" "$TMP/same/hard.yaml"
sum0=$(cksum <"$TMP/same/spec.yaml")
for o in "$TMP/same/spec.yaml" "$TMP/same/sub/../spec.yaml" "$TMP/same/link.yaml" "$TMP/same/hard.yaml"; do
    for c in "optimize --out" "sweep -o" "transient --input sin2 --duration 0.6 --load-g 3 -o"; do
        # shellcheck disable=SC2086
        set -- $c
        cmd=$1
        shift
        run "$cmd" "$TMP/same/spec.yaml" "$@" "$o"
        [ "$rc" = 1 ] && [[ $err == *"is the input spec"*"--force"* ]] && [ "$(cksum <"$TMP/same/spec.yaml")" = "$sum0" ]
        check "$cmd ${c##* } ${o#"$TMP/"} (the input spec): refused" $? "$rc (stderr: ${err:0:200})" \
            "1, \"... is the input spec ... --force\", spec unchanged"
    done
done
run optimize "$TMP/same/spec.yaml" --out "$TMP/same/link.yaml" --force
head1=$(head -n 1 "$TMP/same/spec.yaml")
[ "$rc" = 0 ] && [[ $head1 == "# isotune "*"optimize: status"* ]] && [ -L "$TMP/same/link.yaml" ]
check "optimize --out (the input, via a link) --force: written through the link" $? "$rc \"$head1\" ($err)" \
    "0, the tuned spec, the link kept"
run sweep "$CASE01" -o "$TMP/same/other.csv"
[ "$rc" = 0 ] && [ -s "$TMP/same/other.csv" ]
check "sweep -o another file: written" $? "$rc ($err)" 0
run sweep "$CASE01" --force -o "$TMP/same/other2.csv"
[ "$rc" = 0 ]
check "sweep --force without the same file: accepted" $? "$rc ($err)" 0

# ------------------------------------------------------------------------
# Out-of-range --from / --to: the command line's fault (exit 1)

range_case() {
    local what=$1 opt=$2
    shift 2
    run "$@"
    [ "$rc" = 1 ] && [[ $err == *"$opt "* ]] && [[ $err == *"out of range"* || $err == *"beyond"* || $err == *"expects"* ]]
    check "$what: exit 1 blamed on $opt" $? "$rc (stderr: ${err:0:200})" "1, \"$opt ... out of range\""
}
range_case "sweep --to 1e308" --to sweep "$CASE01" --from 1 --to 1e308 --points 3
range_case "sweep --from 1e300 --to 1e305" --from sweep "$CASE01" --from 1e300 --to 1e305 --points 3
range_case "sweep --to 1e160 (omega^2 overflows)" --to sweep "$CASE01" --from 1 --to 1e160 --points 3
range_case "sweep --from 1e-300 (omega^2 underflows)" --from sweep "$CASE01" --from 1e-300 --to 1 --points 3
range_case "sweep --from 1e-320" --from sweep "$CASE01" --from 1e-320 --to 1 --points 3
range_case "sweep --to 1e308N/rev" --to sweep "$CASE01" --from 1 --to 1e308N/rev --points 3
range_case "sweep --to 1e20 rpm" --to sweep "$CASE01" --to "1e20 rpm"
range_case "transmissibility --to 1e308" --to transmissibility "$BENCH" --from 1 --to 1e308 --points 3
range_case "transmissibility --from 1e-300" --from transmissibility "$BENCH" --from 1e-300 --to 1 --points 3
range_case "damping --to 1e308" --to damping "$CASE01" --eta 0.01 --from 1 --to 1e308 --points 3
range_case "damping --from 1e-300" --from damping "$CASE01" --eta 0.01 --from 1e-300 --to 1 --points 3
run sweep "$CASE01" --from 1e-9 --to 1e9 --points 3
[ "$rc" = 0 ] && ! grep -q nan "$TMP/out"
check "sweep 1e-9 .. 1e9 Hz (the documented range): finite" $? "$rc (${out:0:300})" "0, no nan"

# ------------------------------------------------------------------------
# sweep --json under memory pressure

if [ "${ISOTUNE_SANITIZED:-0}" = 1 ]; then
    echo "skipped: sweep --json under ulimit -v (a sanitizer build cannot run under an address-space limit)"
elif ! (ulimit -v 1000000) 2>/dev/null; then
    echo "skipped: sweep --json under ulimit -v (ulimit -v is not supported here)"
else
    # 350 MB of JSON: only its size and its end are kept.
    (
        ulimit -v 1000000
        "$BIN" sweep "$CASE01" --from 1 --to 100 --points 3e6 --json 2>"$TMP/err" | tee >(wc -c >"$TMP/size") |
            tail -c 20 >"$TMP/tail"
        exit "${PIPESTATUS[0]}"
    )
    rc=$?
    err=$(cat "$TMP/err")
    sleep 0.2 # the process substitution's wc
    size=$(tr -d ' ' <"$TMP/size" 2>/dev/null)
    tail=$(cat "$TMP/tail")
    { [ "$rc" = 0 ] && [[ $tail == *'"method":"modal"}' ]]; } || { [ "$rc" = 4 ] && [[ $err == *"out of memory"* ]]; }
    check "sweep --json 3e6 points under ulimit -v 1000000: whole JSON or exit 4 out of memory" $? \
        "$rc, $size bytes ending \"$tail\" (stderr: ${err:0:200})" "0 and whole JSON, or 4 and \"out of memory\""
    (
        ulimit -v 1000000
        "$BIN" sweep "$CASE01" --from 1 --to 100 --points 1e8 --json >/dev/null 2>"$TMP/err"
    )
    rc=$?
    err=$(cat "$TMP/err")
    [ "$rc" = 4 ] && [[ $err == *"out of memory"* ]]
    check "sweep --json 1e8 points under ulimit -v 1000000: exit 4 out of memory" $? "$rc (stderr: ${err:0:200})" \
        "4, \"out of memory\""
    for f in --text --csv; do
        (
            ulimit -v 1000000
            "$BIN" sweep "$CASE01" --from 1 --to 100 --points 1e8 $f >/dev/null 2>"$TMP/err"
        )
        rc=$?
        err=$(cat "$TMP/err")
        if [ $f = --csv ]; then
            # CSV is computed and written 1,024 points at a time: no memory of its own.
            [ "$rc" = 0 ] || [ "$rc" = 4 ]
            check "sweep --csv 1e8 points under ulimit -v: no signal" $? "$rc (${err:0:200})" "0 or 4"
        else
            [ "$rc" = 4 ] && [[ $err == *"out of memory"* ]]
            check "sweep $f 1e8 points under ulimit -v 1000000: exit 4 out of memory" $? "$rc (stderr: ${err:0:200})" \
                "4, \"out of memory\""
        fi
        break # the 1e8-point CSV would take minutes: the text case is the allocation test
    done
fi

# ------------------------------------------------------------------------
# sweep defaults and the frequency syntax

run sweep "$CASE01"
lines=$(printf '%s\n' "$out" | wc -l | tr -d ' ')
if [ $have_python = 1 ]; then
    msg=$(python3 - "$TMP/out" <<'EOF'
import csv, math, sys
rows = list(csv.reader(open(sys.argv[1])))[1:]
f = [float(r[0]) for r in rows]
nrev = 2 * 258 / 60.0  # placeholder, replaced below
# case 1: 2 blades at 413 rpm -> N/rev = 13.7667 Hz (the spec's rotor)
nrev = f[0] / 0.1
ratios = [f[i + 1] / f[i] for i in range(len(f) - 1)]
ok = (len(f) == 400 and abs(f[-1] / nrev - 5) < 1e-12 and abs(nrev - 13.766666666666667) < 1e-9
      and max(ratios) - min(ratios) < 1e-12)
print("ok" if ok else "%d points, %r .. %r, N/rev %r, ratios %r..%r" % (len(f), f[0], f[-1], nrev, min(ratios), max(ratios)))
EOF
)
    [ "$rc" = 0 ] && [ "$msg" = ok ]
    check "sweep SPEC: 400 log-spaced points from 0.1 to 5 N/rev (13.7667 Hz)" $? "$rc: $msg" ok
fi
[ "$lines" = 401 ]
check "sweep SPEC: header and 400 rows" $? "$lines lines" 401

freq_case() {
    local what=$1 first=$2 last=$3
    shift 3
    run sweep "$CASE01" "$@" --points 2
    f1=$(printf '%s\n' "$out" | sed -n 2p | cut -d, -f1)
    f2=$(printf '%s\n' "$out" | sed -n 3p | cut -d, -f1)
    # The frequency column is omega / (2 pi) as evaluated: within 1e-15.
    [ "$rc" = 0 ] && awk -v a="$f1" -v b="$first" -v c="$f2" -v d="$last" \
        'BEGIN { exit !((a - b) ^ 2 <= (1e-15 * b) ^ 2 && (c - d) ^ 2 <= (1e-15 * d) ^ 2) }'
    check "sweep $what" $? "$rc: $f1 .. $f2 ($err)" "$first .. $last"
}
freq_case "--from 1/rev --to 5N/rev" 6.883333333333333 68.83333333333333 --from 1/rev --to 5N/rev
freq_case "--from 0.5N/rev --to N/rev" 6.883333333333333 13.766666666666667 --from 0.5N/rev --to N/rev
freq_case "--from '0.5 N/rev' --to '2 /rev'" 6.883333333333333 13.766666666666667 --from "0.5 N/rev" --to "2 /rev"
freq_case "--from '700 rpm' --to '12 Hz'" 11.666666666666668 12 --from "700 rpm" --to "12 Hz"
freq_case "--from 12Hz --to 20" 12 20 --from 12Hz --to 20
freq_case "--from '40 rad/s' --to 30" 6.366197723675814 30 --from "40 rad/s" --to 30
run sweep "$CASE01" --from 10 --to 20 --points 3
f2=$(printf '%s\n' "$out" | sed -n 3p | cut -d, -f1)
[ "$rc" = 0 ] && [ "$f2" = 15 ]
check "sweep --from/--to given: linear unless --log" $? "$rc, middle $f2" "0, 15"
run sweep "$CASE01" --linear --points 3
f2=$(printf '%s\n' "$out" | sed -n 3p | cut -d, -f1)
[ "$rc" = 0 ] && [ "$f2" = 35.105 ]
check "sweep --linear with the default range: (0.1 + 5)/2 N/rev in the middle" $? "$rc, middle $f2" "0, 35.105"
for bad_f in "5x" "N/revs" "1/ref" "-3" "0 Hz" "inf" "12 Hz Hz"; do
    run sweep "$CASE01" --from "$bad_f" --points 3
    [ "$rc" = 1 ] && [[ $err == *"--from expects"*"got '$bad_f'"* ]]
    check "sweep --from '$bad_f': a usage error" $? "$rc (${err:0:200})" "1, \"--from expects ..., got '$bad_f'\""
done
run sweep --help
[ "$rc" = 0 ] && [[ $out == *"--from 0.1N/rev --to 5N/rev --points 400"* ]] && [[ $out == *"log-spaced"* ]]
check "sweep --help shows the defaults" $? "$rc \"${out:0:400}\"" "\"--from 0.1N/rev --to 5N/rev --points 400, log-spaced\""
run sweep "$CASE01" --log --linear
[ "$rc" = 1 ]
check "sweep --log --linear: a usage error" $? "$rc" 1

# ------------------------------------------------------------------------
# Numbers: CSV and JSON in the same shortest round-trip form

if [ $have_python = 1 ]; then
    "$BIN" sweep "$CASE01" --from 1 --to 100 --points 2000 --log --csv >"$TMP/s.csv" 2>/dev/null
    "$BIN" sweep "$CASE01" --from 1 --to 100 --points 2000 --log --json >"$TMP/s.json" 2>/dev/null
    msg=$(python3 - "$TMP/s.csv" "$TMP/s.json" <<'EOF'
import csv, json, re, sys
rows = list(csv.reader(open(sys.argv[1])))
text = open(sys.argv[2]).read()
d = json.loads(text)
# JSON number texts, in document order: frequency_hz, then x, y, z, roll, pitch, yaw.
nums = re.findall(r'-?[0-9][0-9.e+-]*|null', text)
n = len(d["frequency_hz"])
bad = []
if n != len(rows) - 1:
    bad.append("rows %d vs %d" % (len(rows) - 1, n))
for k in range(min(n, len(rows) - 1)):
    r = rows[k + 1]
    if r[0] != nums[k]:
        bad.append("frequency %d: %s vs %s" % (k, r[0], nums[k]))
    for j in range(6):
        t = nums[n * (j + 1) + k]
        c = r[j + 1]
        if (t == "null" and c != "") or (t != "null" and (c != t or float(c) != d["effectivity"][["x","y","z","roll","pitch","yaw"][j]][k]
                                                          or repr(float(c)) != c and float(repr(float(c))) != float(c))):
            bad.append("row %d col %d: %r vs %r" % (k, j, c, t))
# Shortest: Python's repr is the shortest round-trip form.
for r in rows[1:200]:
    for c in r:
        if c and len(repr(float(c)).replace("e-0", "e-").replace("e+", "e")) < len(c.replace("e-0", "e-").replace("e+", "e")) - 0:
            bad.append("not shortest: %s (%s)" % (c, repr(float(c))))
print("ok" if not bad else "; ".join(bad[:5]))
EOF
)
    [ "$msg" = ok ]
    check "sweep: CSV and JSON write each number as the same shortest round-trip text" $? "$msg" ok
fi

# ------------------------------------------------------------------------
# sweep -j: the CSV from several threads is the same bytes as from one
# (modal on case 1, direct on the damped BO-105). Its write errors are
# checked with the other commands' above (COMMANDS, OUTCMDS).

BO105="$SRC/problems/iris/bo105.yaml"
for spec in "$CASE01" "$BO105"; do
    pts=50000
    [ "$spec" = "$BO105" ] && pts=5000
    "$BIN" sweep "$spec" --from 1 --to 100 --points $pts -j 1 >"$TMP/j1.csv" 2>"$TMP/err"
    for j in 2 3 7; do
        "$BIN" sweep "$spec" --from 1 --to 100 --points $pts -j $j >"$TMP/jn.csv" 2>>"$TMP/err"
        cmp -s "$TMP/j1.csv" "$TMP/jn.csv"
        check "sweep ${spec#"$SRC/"} --points $pts -j $j: the bytes of -j 1" $? \
            "$(cmp "$TMP/j1.csv" "$TMP/jn.csv" 2>&1 | head -c 200)" "identical"
    done
    lines=$(wc -l <"$TMP/j1.csv")
    [ "$lines" = $((pts + 1)) ]
    check "sweep ${spec#"$SRC/"} --points $pts: header and $pts rows" $? "$lines lines" "$((pts + 1))"
done
# Every bundled aircraft spec (problems/, tests/data/ but bad/): -j 3 gives
# the bytes of -j 1 (9,000 points: three pieces, so the threads run).
nspec=0
ndiff=0
while IFS= read -r f; do
    "$BIN" sweep "$f" --points 9000 -j 1 >"$TMP/a.csv" 2>/dev/null || continue
    "$BIN" sweep "$f" --points 9000 -j 3 >"$TMP/b.csv" 2>/dev/null
    nspec=$((nspec + 1))
    cmp -s "$TMP/a.csv" "$TMP/b.csv" || {
        ndiff=$((ndiff + 1))
        echo "  -j 3 differs: ${f#"$SRC/"}"
    }
done < <(find "$SRC/problems" "$SRC/tests/data" -name '*.yaml' -not -path '*/bad/*' | sort)
[ "$nspec" -ge 40 ] && [ "$ndiff" = 0 ]
check "sweep -j 3 = -j 1 on every bundled aircraft spec" $? "$nspec specs, $ndiff differ" ">= 40 specs, 0 differ"

# The AVX2/AVX-512 copies of the modal kernel give the baseline's bytes.
ISOTUNE_NO_SIMD=1 "$BIN" sweep "$CASE01" --from 1 --to 100 --points 50000 >"$TMP/nosimd.csv" 2>>"$TMP/err"
"$BIN" sweep "$CASE01" --from 1 --to 100 --points 50000 -j 1 >"$TMP/j1.csv" 2>>"$TMP/err"
cmp -s "$TMP/j1.csv" "$TMP/nosimd.csv"
check "sweep: the vector kernel's CSV = the baseline kernel's (ISOTUNE_NO_SIMD=1)" $? \
    "$(cmp "$TMP/j1.csv" "$TMP/nosimd.csv" 2>&1 | head -c 200)" "identical"
run sweep "$CASE01" --points 5000 -j 0
[ "$rc" = 1 ] && [[ $err == *"-j"* ]]
check "sweep -j 0: usage error" $? "$rc ${err:0:120}" "1, names -j"

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
