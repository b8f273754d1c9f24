#!/usr/bin/env bash
# test_plot.sh ISOTUNE SRCROOT: the figures (docs/plots.md).
#
# - --plot with an extension other than .svg/.png/.pdf exits 1 before any
#   work, on each of solve, sweep, transmissibility, pareto, transient,
#   batch and plot --out;
# - without gnuplot on PATH: exit 4 with "gnuplot not found (apt-get install
#   gnuplot-nox)", the result itself is printed as without --plot, FILE.gp
#   and FILE.dat are written, no figure;
# - a gnuplot that fails: exit 4, no figure and no temporary file;
# - with gnuplot: each figure is valid SVG (tests/svgcheck.py) with the
#   expected series (titles in order), axis labels and markers (harmonics,
#   notch, bucket, knee, 1968 Table IX points); the printed result is the
#   same as without --plot; `gnuplot FILE.gp` started elsewhere draws the
#   same figure again; .png and .pdf; `isotune plot` on each saved JSON
#   result, on a batch directory and on collect --json; results it cannot
#   draw exit 2.
# Ends with "N passed, N failed"; exits 77 (skipped) after the checks that
# need no gnuplot when gnuplot or python3 is missing, 1 if anything failed.
set -u

if [ $# -lt 2 ]; then
    echo "usage: $0 ISOTUNE SRCROOT" >&2
    exit 2
fi
BIN=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
SRC=$(cd "$2" && pwd)
CHECK="$SRC/tests/svgcheck.py"
K68="$SRC/problems/kaman1968"
CASE01="$K68/case01.yaml"
TABLE9="$K68/pareto-case06-table9.yaml"
BENCH="$SRC/problems/iris/bo105-bench.yaml"
TMP=$(mktemp -d "${TMPDIR:-/tmp}/isotune-plot.XXXXXX") || exit 2
trap 'rm -rf "$TMP"' EXIT

. "$(dirname "$0")/testlib.sh"
TRANS=(transient "$CASE01" --input sin2 --duration 0.2 --load-g 3)
SWEEP=(sweep "$CASE01" --from 2 --to 40 --points 300 --log)
TRB=(transmissibility "$BENCH" --from 5 --to 100 --points 400 --log)

# ---- bad extensions: exit 1, nothing computed --------------------------------
for args in "solve $CASE01" "sweep $CASE01 --from 2 --to 40 --points 3" \
    "transmissibility $BENCH --from 5 --to 100 --points 3" "pareto $TABLE9" \
    "transient $CASE01 --input sin2 --duration 0.2 --load-g 3" "batch $CASE01 --task solve --out $TMP/b0"; do
    for ext in fig.jpg fig fig.svg.txt; do
        # shellcheck disable=SC2086
        run $args --plot "$TMP/$ext"
        [ "$rc" = 1 ] && [[ $err == *".svg, .png or .pdf"* ]] && [ -z "$out" ] && [ ! -e "$TMP/b0" ]
        check "${args%% *} --plot $ext: exit 1 before any work" $? "$rc (${err:0:120}; stdout ${#out} bytes)" "1, no output"
    done
done
echo '{}' >"$TMP/empty.json"
run plot "$TMP/empty.json" --out "$TMP/fig.gif"
[ "$rc" = 1 ] && [[ $err == *".svg, .png or .pdf"* ]]
check "plot --out fig.gif: exit 1" $? "$rc ($err)" 1
run solve "$BENCH" --plot "$TMP/b.svg"
[ "$rc" = 1 ] && [[ $err == *"transmissibility --plot"* ]]
check "solve --plot on a bench rig: exit 1, says use transmissibility" $? "$rc ($err)" 1

# ---- no gnuplot on PATH: exit 4, the result printed, script and data written --
mkdir -p "$TMP/nopath"
"$BIN" solve "$CASE01" >"$TMP/solve.txt" 2>/dev/null
PATH="$TMP/nopath" "$BIN" solve "$CASE01" --plot "$TMP/ng/s.svg" >"$TMP/out" 2>"$TMP/err"
rc=$?
[ "$rc" = 4 ] # (the folder does not exist: cannot write)
check "solve --plot into a missing folder: exit 4" $? "$rc" 4
mkdir -p "$TMP/ng"
PATH="$TMP/nopath" "$BIN" solve "$CASE01" --plot "$TMP/ng/s.svg" >"$TMP/out" 2>"$TMP/err"
rc=$?
err=$(cat "$TMP/err")
[ "$rc" = 4 ] && [[ $err == *"gnuplot not found (apt-get install gnuplot-nox)"* ]]
check "solve --plot without gnuplot: exit 4 with the message" $? "$rc ($err)" "4, gnuplot not found (apt-get install gnuplot-nox)"
cmp -s "$TMP/out" "$TMP/solve.txt"
check "solve --plot without gnuplot: the report is still printed in full" $? "$(wc -c <"$TMP/out") bytes" "$(wc -c <"$TMP/solve.txt") bytes"
[ -s "$TMP/ng/s.gp" ] && [ -s "$TMP/ng/s.dat" ] && [ ! -e "$TMP/ng/s.svg" ]
check "solve --plot without gnuplot: s.gp and s.dat written, no s.svg" $? "$(ls "$TMP/ng" | tr '\n' ' ')" "s.dat s.gp"
PATH="$TMP/nopath" "$BIN" "${TRANS[@]}" -o "$TMP/ng/t.txt" --plot "$TMP/ng/t.svg" >/dev/null 2>"$TMP/err"
rc=$?
[ "$rc" = 4 ] && [ -s "$TMP/ng/t.txt" ] && [ -s "$TMP/ng/t.dat" ]
check "transient -o FILE --plot without gnuplot: exit 4, FILE written" $? "$rc" 4
# a gnuplot that fails: no figure, no temporary file
mkdir -p "$TMP/badgp" "$TMP/bf"
printf '#!/bin/sh\necho "gnuplot: broken" >&2\nexit 1\n' >"$TMP/badgp/gnuplot"
chmod +x "$TMP/badgp/gnuplot"
PATH="$TMP/badgp:$PATH" "$BIN" "${SWEEP[@]}" --plot "$TMP/bf/w.svg" >/dev/null 2>"$TMP/err"
rc=$?
err=$(cat "$TMP/err")
[ "$rc" = 4 ] && [[ $err == *"gnuplot failed"* ]] && [ "$(ls "$TMP/bf" | tr '\n' ' ')" = "w.dat w.gp " ]
check "sweep --plot, gnuplot fails: exit 4, no figure, no temporary" $? "$rc, files: $(ls -A "$TMP/bf" | tr '\n' ' ') ($err)" "4, w.dat w.gp"

if ! command -v gnuplot >/dev/null 2>&1 || ! command -v python3 >/dev/null 2>&1; then
    echo "gnuplot or python3 not found: the figures are not checked (apt-get install gnuplot-nox)"
    echo "$pass passed, $fail failed"
    [ $fail -eq 0 ] || exit 1
    exit 77
fi

# svg DESCRIPTION FILE CHECKS...: tests/svgcheck.py
svg() {
    local d=$1 f=$2
    shift 2
    local msg
    msg=$(python3 "$CHECK" "$f" "$@" 2>&1)
    check "$d" $? "$msg" "$*"
}

# ---- the figures of the commands ----------------------------------------------
cd "$TMP" || exit 2
run solve "$CASE01" --plot "$TMP/s.svg"
[ "$rc" = 0 ] && [ -z "$err" ]
check "solve --plot: exit 0, quiet" $? "$rc ($err)" 0
cmp -s "$TMP/out" "$TMP/solve.txt"
check "solve --plot: the report is the same as without --plot" $? "differs" same
H="--text 1/rev --text N/rev --text 2N/rev --text 3N/rev --text 4N/rev"
# shellcheck disable=SC2086
svg "solve figure: five directions and the points at the harmonics, labels, harmonics" "$TMP/s.svg" --series 6 \
    --titles 'x|y|z|roll|pitch|at the harmonics' --text 'frequency (Hz)' \
    --text 'effectivity (unisolated / isolated response)' --text 'Kaman 1968 case 1 (HS, RT, 2000 lb)' $H
# the harmonic points are the report's: N/rev z 317.879 (README case 1)
grep -q '^13.76666667 317.878527' "$TMP/s.dat"
check "solve figure data: the N/rev z point is the report's 317.879" $? "$(grep -c '^13.766' "$TMP/s.dat") N/rev rows" "13.76666667 317.878527..."
# the curve spans 0.1 to 5 N/rev
first=$(awk '!/^#/ && NF {print $1; exit}' "$TMP/s.dat")
[ "$first" = "1.376666667" ]
check "solve figure: the curve starts at 0.1 N/rev" $? "$first" 1.376666667
# the script draws the same figure again from anywhere
cp "$TMP/s.svg" "$TMP/s0.svg"
rm "$TMP/s.svg"
(cd / && gnuplot "$TMP/s.gp") 2>"$TMP/err"
cmp -s "$TMP/s.svg" "$TMP/s0.svg"
check "gnuplot s.gp started in /: the same s.svg beside the script" $? "$(ls "$TMP"/s.svg 2>&1) $(cat "$TMP/err")" "identical"
grep -q "^# isotune figure: effectivity against frequency (solve)" "$TMP/s.gp" && grep -q "gnuplot s.gp" "$TMP/s.gp"
check "s.gp: says what it is and how to run it" $? "$(head -2 "$TMP/s.gp")" "# isotune figure: ..."

"$BIN" "${SWEEP[@]}" >"$TMP/sweep.csv" 2>/dev/null
run "${SWEEP[@]}" --plot "$TMP/w.svg"
[ "$rc" = 0 ] && cmp -s "$TMP/out" "$TMP/sweep.csv"
check "sweep --plot: exit 0, the CSV the same as without --plot" $? "$rc ($err)" 0
svg "sweep figure: one curve per excited direction, the harmonics in range" "$TMP/w.svg" --series 5 \
    --titles 'x|y|z|roll|pitch' --text 'frequency (Hz)' --text 1/rev --text N/rev --text 2N/rev --no-text 3N/rev

run "${TRB[@]}" --plot "$TMP/tb.svg"
[ "$rc" = 0 ]
check "transmissibility --plot (bench): exit 0" $? "$rc ($err)" 0
svg "bench TR figure: TR and resonances, notch, bucket, TR 0.1" "$TMP/tb.svg" --series 2 --titles 'TR|resonances' \
    --text 'transmissibility |TR|' --text 'frequency (Hz)' --text 'notch 28.27 Hz' --text 'bucket 11.7 %' \
    --text 'TR 0.1' --text '19.15 Hz' --no-text N/rev
grep -q "set object rect from 26.94384475, graph 0 to 30.25098055, graph 1" "$TMP/tb.gp"
check "bench TR figure: the bucket 26.94 to 30.25 Hz is shaded" $? "$(grep 'object rect' "$TMP/tb.gp")" "26.94384475 to 30.25098055"
run transmissibility "$CASE01" --element "DAVI-1 vert" --from 3 --to 70 --points 400 --log --plot "$TMP/ta.svg"
[ "$rc" = 0 ]
check "transmissibility --plot (aircraft element): exit 0" $? "$rc ($err)" 0
# shellcheck disable=SC2086
svg "aircraft TR figure: harmonics, notch, bucket" "$TMP/ta.svg" --series 2 --text 'notch 13.77 Hz' \
    --text 'bucket 9.1 %' $H

run pareto "$TABLE9" --plot "$TMP/p.svg"
[ "$rc" = 0 ]
check "pareto --plot: exit 0" $? "$rc ($err)" 0
svg "Table IX front: front, the 1968 points, the knee; lb and in" "$TMP/p.svg" --series 3 \
    --titles 'front|Kaman 1968, Table IX|knee' --text 'static deflection (in)' --text 'isolator weight (lb)' --text knee
n9=$(awk '/^# index/ {b = /Table IX/} b && !/^#/ && NF' "$TMP/p.dat" | wc -l)
[ "$n9" = 4 ] && grep -q '^0.05 91.602' "$TMP/p.dat" && grep -q '^0.125 36.64' "$TMP/p.dat"
check "Table IX points in p.dat: 4, from 0.05 in 91.602 lb to 0.125 in 36.64 lb" $? "$n9" 4

# A sweep with no feasible point: exit 5 (no front), and the figure draws its
# points as "limit not met", not as feasible points off the front.
run pareto "$TABLE9" --objectives static_deflection,isolator_weight --points 3 --range "10 lb:40 lb" \
    --plot "$TMP/pinf.svg"
nbad=$(awk '/^# index/ {b = /without a feasible design/} b && !/^#/ && NF' "$TMP/pinf.dat" | wc -l)
[ "$rc" = 5 ] && [[ $err == *"no front"* ]] && [ "$nbad" = 3 ] && ! grep -q 'not on the front' "$TMP/pinf.gp"
check "pareto, no feasible point: exit 5, its 3 points drawn as 'limit not met'" $? "$rc, $nbad points ($err)" \
    "5, 3 points"
svg "infeasible sweep figure: one series, limit not met" "$TMP/pinf.svg" --series 1 \
    --titles 'limit not met (no feasible design)'

"$BIN" "${TRANS[@]}" >"$TMP/tran.txt" 2>/dev/null
run "${TRANS[@]}" --plot "$TMP/t.svg"
[ "$rc" = 0 ]
check "transient --plot: exit 0 (text report)" $? "$rc ($err)" 0
cmp -s "$TMP/out" "$TMP/tran.txt" && [[ $out == *"DAVI-1 vert"* ]]
check "transient --plot: the text report is the same as without --plot" $? "${out:0:80}" "$(head -c 80 "$TMP/tran.txt")"
svg "transient figure: one curve per isolator" "$TMP/t.svg" --series 4 \
    --titles 'DAVI-1 vert|DAVI-2 vert|DAVI-3 vert|DAVI-4 vert' --text 'time (s)' \
    --text 'isolator deflection (in, + extension)'

run batch "$K68/case01.yaml" "$K68/case04.yaml" "$K68/case08.yaml" --task solve --out "$TMP/b" --plot "$TMP/bt.svg"
[ "$rc" = 0 ] && [ -s "$TMP/b/summary.csv" ]
check "batch --plot: exit 0, the summary written" $? "$rc ($err)" 0
svg "batch figure: the cases, labelled" "$TMP/bt.svg" --series 1 --titles cases --text 'gross weight (lb)' \
    --text 'isolator weight (% of gross weight)' --text 1 --text 4 --text 8

for ext in png pdf; do
    run solve "$CASE01" --plot "$TMP/s.$ext"
    magic=$(head -c 4 "$TMP/s.$ext" | tr -dc 'A-Za-z%')
    want=$([ $ext = png ] && echo PNG || echo %PDF)
    [ "$rc" = 0 ] && [ "$magic" = "$want" ]
    check "solve --plot s.$ext: a $ext file" $? "$rc, magic $magic" "0, $want"
done
ls -A "$TMP" | grep -q '\.tmp' && bad "a temporary file was left: $(ls -A "$TMP" | grep '\.tmp')" || ok

# ---- isotune plot on saved results ----------------------------------------------
"$BIN" solve "$CASE01" --json >"$TMP/r-solve.json"
run plot "$TMP/r-solve.json"
[ "$rc" = 0 ] && [ -s "$TMP/r-solve.svg" ] && [ -s "$TMP/r-solve.gp" ]
check "plot solve.json: exit 0, r-solve.svg beside it" $? "$rc ($err)" 0
# shellcheck disable=SC2086
svg "plot solve.json: the points at the harmonics" "$TMP/r-solve.svg" --series 1 --titles 'at the harmonics' $H
run plot "$TMP/r-solve.json" --spec "$CASE01" --out "$TMP/r-solve2.svg"
# shellcheck disable=SC2086
svg "plot solve.json --spec: the curves as well" "$TMP/r-solve2.svg" --series 6 $H
"$BIN" "${SWEEP[@]}" --json >"$TMP/r-sweep.json"
run plot "$TMP/r-sweep.json" --out "$TMP/r-sweep.svg"
svg "plot sweep.json: five curves, no harmonics" "$TMP/r-sweep.svg" --series 5 --no-text N/rev
run plot "$TMP/r-sweep.json" --spec "$CASE01" --out "$TMP/r-sweep2.svg"
svg "plot sweep.json --spec: the harmonics" "$TMP/r-sweep2.svg" --series 5 --text N/rev --text 1/rev
"$BIN" "${TRB[@]}" --json >"$TMP/r-tr.json"
run plot "$TMP/r-tr.json"
svg "plot tr.json" "$TMP/r-tr.svg" --series 2 --text 'notch 28.27 Hz'
"$BIN" pareto "$TABLE9" --json >"$TMP/r-pareto.json"
run plot "$TMP/r-pareto.json" --units imperial
svg "plot pareto.json --units imperial: as pareto --plot" "$TMP/r-pareto.svg" --series 3 --text 'static deflection (in)'
run plot "$TMP/r-pareto.json" --out "$TMP/r-pareto-si.svg"
svg "plot pareto.json: SI by default" "$TMP/r-pareto-si.svg" --series 3 --text 'static deflection (mm)' \
    --text 'isolator weight (N)'
"$BIN" "${TRANS[@]}" --json >"$TMP/r-tran.json"
run plot "$TMP/r-tran.json" --spec "$CASE01"
svg "plot transient.json --spec: in" "$TMP/r-tran.svg" --series 4 --text 'isolator deflection (in, + extension)'
# resonance --json: the Coleman diagram. Its data are the JSON's numbers:
# every mode at each speed (rpm = rad/s x 60/2 pi), the lag modes (lag
# share >= the setting), the regressing lag of each point, the least lag
# damping; the operating range and each unstable range shaded; --units
# changes nothing (rpm, Hz, ratios).
GR="$SRC/examples/ground-resonance.yaml"
"$BIN" resonance "$GR" --json >"$TMP/r-res.json"
run plot "$TMP/r-res.json"
[ "$rc" = 0 ] && [ -s "$TMP/r-res.svg" ]
check "plot resonance.json: exit 0, r-res.svg" $? "$rc ($err)" 0
svg "plot resonance.json: the Coleman diagram's two panels, series and labels" "$TMP/r-res.svg" \
    --text 'rotor speed (rpm)' --text 'mode frequency (Hz, fixed frame)' --text 'damping ratio -Re/|lambda|' \
    --text 'regressing lag' --text 'lag modes (lag share >= 0.2)' --text 'least lag damping 0.0119' --text operating
sed 's|lag_damper: "60 lbf ft s/rad"|lag_damper: "20 lbf ft s/rad"|' "$GR" >"$TMP/gr-weak.yaml"
"$BIN" resonance "$TMP/gr-weak.yaml" --json >"$TMP/r-resw.json" 2>/dev/null
run plot "$TMP/r-resw.json" --units imperial
[ "$rc" = 0 ]
check "plot resonance.json of the weak damper (unstable): exit 0" $? "$rc ($err)" 0
"$BIN" plot "$TMP/r-resw.json" --out "$TMP/r-resw-si.svg" >/dev/null 2>&1
cmp -s <(grep -v '^# isotune' "$TMP/r-resw.dat") <(grep -v '^# isotune' "$TMP/r-resw-si.dat")
check "plot resonance.json: --units imperial and SI give the same data (rpm, Hz)" $? "differ" same
for f in r-res r-resw; do
    msg=$(python3 - "$TMP/$f.json" "$TMP/$f.dat" "$TMP/$f.gp" <<'EOF2'
import json, math, re, sys
d = json.load(open(sys.argv[1]))
blocks, cur = [], None
for line in open(sys.argv[2]):
    if line.startswith("# index"):
        cur = []
        blocks.append(cur)
    elif line.strip() and not line.startswith("#"):
        cur.append([float("nan") if x == "?" else float(x) for x in line.split()])
rpm = 2 * math.pi / 60
share = d["settings"]["lag_share"]
def num(x): return float("nan") if x is None else float(x)
want = [[], [], [], []]
for p in d["points"]:
    w = p["rotor_speed_rad_per_s"] / rpm
    for m in p["modes"]:
        want[0].append([w, m["frequency_hz"], m["damping_ratio"], m["real_per_s"], m["lag_share"]])
        if m["lag_share"] >= share: want[1].append([w, m["frequency_hz"], m["damping_ratio"]])
    want[2].append([w, num(p["lag_mode_hz"]), num(p["lag_damping_ratio"])])
op = d["operating"]
want[3].append([op["least_lag_damping_at_rad_per_s"] / rpm, op["lag_mode_frequency_hz"], op["least_lag_damping_ratio"]])
e = []
if len(blocks) != 4: e.append("%d blocks" % len(blocks))
def same(a, b):
    if math.isnan(a) or math.isnan(b): return math.isnan(a) and math.isnan(b)
    return abs(a - b) <= 1e-9 * max(abs(b), 1e-300) or abs(a - b) < 1e-300
for k in range(min(4, len(blocks))):
    if len(blocks[k]) != len(want[k]): e.append("block %d: %d rows, JSON %d" % (k, len(blocks[k]), len(want[k]))); continue
    bad = sum(1 for r, w in zip(blocks[k], want[k]) if len(r) != len(w) or not all(same(a, b) for a, b in zip(r, w)))
    if bad: e.append("block %d: %d rows differ from the JSON" % (k, bad))
if len(want[0]) != 15 * len(d["points"]): e.append("modes %d" % len(want[0]))
gp = open(sys.argv[3]).read()
red = re.findall(r"set object rect from ([-0-9.e+]+), graph 0 to ([-0-9.e+]+), graph 1 fc rgb '#d62728'", gp)
ur = d["unstable_ranges"]
w0, w1 = d["points"][0]["rotor_speed_rad_per_s"] / rpm, d["points"][-1]["rotor_speed_rad_per_s"] / rpm
if len(red) != len(ur): e.append("%d red bands, %d ranges" % (len(red), len(ur)))
for (a, b), u in zip(red, ur):
    if not (same(float(a), max(u["from_rad_per_s"] / rpm, w0)) and same(float(b), min(u["to_rad_per_s"] / rpm, w1))): e.append("band %s %s vs %s" % (a, b, u))
lo, hi = d["rotor"]["operating_range_rad_per_s"]
if lo == hi and not re.search(r"set arrow from %.10g, graph 0" % (lo / rpm), gp): e.append("no operating line at %.10g rpm" % (lo / rpm))
if e: print("; ".join(e)); sys.exit(1)
print("%d modes, %d lag, %d red" % (len(want[0]), len(want[1]), len(red)))
EOF2
)
    rc=$?
    check "plot $f.json: every .dat column is the JSON's number, the bands its ranges ($msg)" $rc "$msg" "no complaint"
done
n=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["unstable_ranges"]))' "$TMP/r-resw.json")
[ "$n" = 2 ]
check "the weak damper: two unstable ranges (the sweep's start, and one over 413 rpm), shaded" $? "$n" 2
# A sweep above the operating speed (--from 1.3 --to 2: 536.9 to 826 rpm):
# the operating speed's dashed line at 413 rpm and its least-damping circle
# (solved there) were outside the axis (set xrange [536.9:826]): the
# diagram showed no operating speed at all.
"$BIN" resonance "$GR" --from 1.3 --to 2 --json >"$TMP/r-above.json" 2>/dev/null
run plot "$TMP/r-above.json"
xr=$(sed -n 's/^set xrange \[\(.*\)\]$/\1/p' "$TMP/r-above.gp")
awk -v r="$xr" 'BEGIN { split(r, a, ":"); exit !(a[1] <= 413 && 413 <= a[2] && a[2] >= 826) }' &&
    grep -q '^set arrow from 413, graph 0' "$TMP/r-above.gp"
check "plot resonance.json --from 1.3: the axis takes the operating speed (413 rpm) in" $? "$rc, xrange [$xr]" "[x0 <= 413 : 826]"
# A stiff in-plane rotor (lag spring 200000 lbf ft/rad: nu 1.51/rev at
# 413 rpm, 1 near 620 rpm) to 2.2 x operating: no regressing-lag mode at
# 571.83 and 696.08 rpm (lag_mode_hz null). gnuplot joins the points on
# either side of a '?' row, so the regressing lag was drawn as one line
# across both speeds (2 path starts in the damping panel: the key's sample
# and the line); it is 3 lines, one per run of speeds that have the mode.
sed 's|lag_damper: "60 lbf ft s/rad"|lag_damper: "60 lbf ft s/rad"\n    lag_stiffness: "200000 lbf ft/rad"|' "$GR" >"$TMP/gr-stiff.yaml"
"$BIN" resonance "$TMP/gr-stiff.yaml" --to 2.2 --json >"$TMP/r-stiff.json" 2>/dev/null
run plot "$TMP/r-stiff.json"
msg=$(python3 - "$TMP/r-stiff.json" "$TMP/r-stiff.svg" <<'EOF2'
import json, re, sys
d = json.load(open(sys.argv[1]))
runs, prev = 0, False
for p in d["points"]:
    have = p["lag_mode_hz"] is not None
    runs += have and not prev
    prev = have
t = open(sys.argv[2]).read()
starts = []
for m in re.finditer(r"<title>regressing lag</title>", t):
    end = t.find("<g id=", m.end())
    starts.append(sum(x.count("M") for x in re.findall(r"d='([^']*)'", t[m.end():end if end > 0 else len(t)])))
print(runs, starts[-1] - 1 if starts else -1)
EOF2
)
[ "$rc" = 0 ] && [ "$msg" = "3 3" ]
check "plot resonance.json: the regressing lag breaks where a speed has none (runs, damping-panel lines)" $? "$rc, $msg" "0, 3 3"
python3 -c 'import json, sys
d = json.load(open(sys.argv[1]))
for p in d["points"]: del p["modes"]
json.dump(d, open(sys.argv[2], "w"))' "$TMP/r-res.json" "$TMP/r-res-old.json"
run plot "$TMP/r-res-old.json"
[ "$rc" = 2 ] && [[ $err == *"no modes to draw"* ]] && [ ! -e "$TMP/r-res-old.gp" ]
check "plot of a resonance.json without points[].modes: exit 2, no script" $? "$rc ($err)" 2
# a two-bladed rotor's Floquet result: no Coleman diagram (frequencies modulo Omega)
"$BIN" resonance "$SRC/examples/ground-resonance-two-blades.yaml" --points 3 --json >"$TMP/r-res2.json"
run plot "$TMP/r-res2.json"
[ "$rc" = 2 ] && [[ $err == *"a Floquet result"* ]] && [ ! -e "$TMP/r-res2.gp" ]
check "plot of a Floquet resonance.json (two blades): exit 2, no script" $? "$rc ($err)" 2
run plot "$TMP/r-res.json" --out "$TMP/r-res.png"
[ "$rc" = 0 ] && [ "$(head -c 4 "$TMP/r-res.png" | tr -dc 'A-Za-z')" = PNG ]
check "plot resonance.json --out .png" $? "$rc ($err)" "0, PNG"
run plot "$TMP/b" --units imperial
[ "$rc" = 0 ]
check "plot BATCH_DIR: exit 0" $? "$rc ($err)" 0
svg "plot BATCH_DIR: DIR/summary.svg" "$TMP/b/summary.svg" --series 1 --text 1 --text 4 --text 8
"$BIN" collect "$TMP/b" --json >"$TMP/r-collect.json"
run plot "$TMP/r-collect.json"
svg "plot collect.json: SI" "$TMP/r-collect.svg" --series 1 --text 'gross weight (N)'
[ "$(grep -vc '^#' "$TMP/r-collect.dat")" = 3 ] && [ "$(grep -vc '^#' "$TMP/b/summary.dat")" = 3 ]
check "plot collect.json and BATCH_DIR: the same cases" $? "$(grep -vc '^#' "$TMP/r-collect.dat")" \
    "3 and 3"

run plot "$TMP/empty.json"
[ "$rc" = 2 ] && [[ $err == *"no keys it knows"* ]]
check "plot {}: exit 2" $? "$rc ($err)" 2
echo "not json" >"$TMP/bad.json"
run plot "$TMP/bad.json"
[ "$rc" = 2 ]
check "plot of a file that is not JSON: exit 2" $? "$rc ($err)" 2
run plot "$TMP/missing.json"
[ "$rc" = 2 ]
check "plot of a missing file: exit 2" $? "$rc ($err)" 2
echo '{"history": {"time_s": [0, 1]}}' >"$TMP/h.json"
run plot "$TMP/h.json"
[ "$rc" = 2 ] && [ ! -e "$TMP/h.gp" ]
check "plot of a transient without isolators: exit 2, no script" $? "$rc ($err)" 2
run plot --help
[ "$rc" = 0 ] && [[ $out == *"usage: isotune plot RESULT.json|BATCH_DIR"* ]]
check "plot --help" $? "$rc" 0

# More unstable ranges than the report lists (ranges_truncated): the ones
# past the list looked stable in the diagram. The weak damper's JSON with
# its last range dropped from the list and the flag set stands for it: that
# range is shaded again from the points' unstable flags (edges at sweep
# points), and a label says so.
python3 - "$TMP/r-resw.json" "$TMP/r-trunc.json" <<'EOF2'
import json, sys
d = json.load(open(sys.argv[1]))
d["ranges_truncated"] = True
d["unstable_ranges"] = d["unstable_ranges"][:-1]
json.dump(d, open(sys.argv[2], "w"))
EOF2
run plot "$TMP/r-trunc.json"
n0=$(grep -c "^set object rect .*#d62728" "$TMP/r-resw.gp")
n1=$(grep -c "^set object rect .*#d62728" "$TMP/r-trunc.gp")
[ "$rc" = 0 ] && [ "$n1" = "$n0" ] && grep -q "more unstable ranges than the report lists: 1 more shaded" "$TMP/r-trunc.gp"
check "plot resonance.json, ranges truncated: the unlisted range shaded from the points, and labelled" $? \
    "$rc, $n1 red rects (untruncated $n0)" "$n0 and the label"
# An unlisted range of one sweep point (common where there are more than
# 16): its shading was a rect from that speed to itself, drawn as nothing.
# Its edges are now half-way to the stable points on either side.
python3 - "$TMP/r-trunc.json" "$TMP/r-trunc1.json" <<'EOF2'
import json, sys
d = json.load(open(sys.argv[1]))
last = max(r["to_rad_per_s"] for r in d["unstable_ranges"])
pts = d["points"]
bad = [i for i, p in enumerate(pts) if p["unstable"] and p["rotor_speed_rad_per_s"] > last]
for i in bad[1:]: pts[i]["unstable"] = False
k = bad[0]
print(pts[k - 1]["rotor_speed_rad_per_s"], pts[k]["rotor_speed_rad_per_s"], pts[k + 1]["rotor_speed_rad_per_s"], file=open(sys.argv[2] + ".w", "w"))
json.dump(d, open(sys.argv[2], "w"))
EOF2
run plot "$TMP/r-trunc1.json"
msg=$(python3 - "$TMP/r-trunc1.gp" "$TMP/r-trunc1.json.w" <<'EOF2'
import math, re, sys
w0, w1, w2 = [float(x) * 60 / (2 * math.pi) for x in open(sys.argv[2]).read().split()]
rects = [tuple(map(float, m.groups())) for m in re.finditer(r"set object rect from ([-0-9.e+]+), graph 0 to ([-0-9.e+]+), graph 1 fc rgb '#d62728'", open(sys.argv[1]).read())]
want = (0.5 * (w0 + w1), 0.5 * (w1 + w2))
print("" if any(abs(a - want[0]) < 1e-6 * w1 and abs(b - want[1]) < 1e-6 * w1 for a, b in rects) else "rects %r, want %r" % (rects, want))
EOF2
)
[ "$rc" = 0 ] && [ -z "$msg" ] && grep -q "more unstable ranges than the report lists: 1 more shaded" "$TMP/r-trunc1.gp"
check "plot resonance.json, an unlisted range of one sweep point: shaded half-way to its neighbours (not zero width)" $? \
    "$rc, \"$msg\"" "a rect of the neighbours' midpoints"
# An exact notch at a sweep point (tune-case01 is tuned to N/rev exactly;
# 5 points from 0.5 to 1.5 N/rev put one on it): E is infinite in y, z and
# roll there, and gnuplot joined 10.3 Hz (E_z 0.69) to 17.2 Hz (1.69)
# across the '?', drawing no notch at all. Those three values are NaN now,
# which ends each of their lines there (x and pitch stay whole: 4 segments
# each against 2 + 2 for y, z and roll in the SVG), and a dashed line in each
# direction's colour marks 13.7667 Hz.
run sweep "$SRC/problems/kaman1968/tune-case01.yaml" --from 0.5N/rev --to 1.5N/rev --points 5 --plot "$TMP/sw-notch.svg"
na=$(grep -c "^set arrow from 13.76666667, graph 0 to 13.76666667, graph 1 nohead dt 2 lw 2" "$TMP/sw-notch.gp")
row=$(grep "^ 13.76666667 " "$TMP/sw-notch.dat")
[ "$rc" = 0 ] && [ "$na" = 3 ] && [[ $row == " 13.76666667 8.611903648 NaN NaN NaN 23.36792244" ]] &&
    grep -q "an exact notch at a sweep point" "$TMP/sw-notch.gp"
check "sweep --plot through an exact notch: NaN in the notched directions, a dashed marker each (y, z, roll)" $? \
    "$rc, $na markers, row '$row'" "0, 3 markers, NaN NaN NaN"
msg=$(python3 - "$TMP/sw-notch.svg" <<'EOF2'
import re, sys
svg = open(sys.argv[1]).read()
# each curve is one path of 'M x,y L x,y ...' in its colour: count the moves
cols = {"x": "rgb( 31, 119, 180)", "y": "rgb(255, 127,  14)", "z": "rgb( 44, 160,  44)"}
out = []
for k, c in cols.items():
    ps = [m.group(1) for m in re.finditer(r"<path stroke='%s'\s+d='([^']*)'" % re.escape(c), svg)]
    curve = max(ps, key=lambda p: p.count("L"), default="")
    out.append("%s:%d" % (k, curve.count("M")))
print(" ".join(out))
EOF2
)
# (each colour's path starts with the key's sample: one move more)
[ "$msg" = "x:2 y:3 z:3" ]
check "sweep --plot through an exact notch: x's curve whole, y's and z's broken at the notch (SVG moves)" $? "$msg" "x:2 y:3 z:3"
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
