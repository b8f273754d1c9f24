#!/usr/bin/env bash
# test_cli.sh ISOTUNE SRCROOT: the isotune command line.
#
# - every tests/data/bad/*.yaml: `isotune solve` exits with its expect-exit,
#   stderr contains its expect-message and, unless expect-where is 0:0, the
#   "file:line:col: " prefix;
# - solve / modes / sweep / check on problems/kaman1968/case01.yaml: exit 0,
#   text, JSON (checked with python3 when available) and CSV output;
# - bad command lines exit 1, a missing or empty file exits 2;
# - every exit code (docs/exit-codes.md): 3 from every command on a model
#   with mechanisms, 4 for output errors, 5 infeasible, 6 failed; optimize
#   --out is not written for those, a tuned spec carries its status header;
#   output files are written atomically (no temporary file left behind);
# - check refuses what optimize refuses, with the same exit code.
# Ends with "N passed, N failed"; exits 1 if anything failed.
set -u

if [ $# -lt 2 ]; then
    echo "usage: $0 ISOTUNE SRCROOT" >&2
    exit 2
fi
BIN=$1
SRC=$2
CASE01="$SRC/problems/kaman1968/case01.yaml"
TMP=$(mktemp -d "${TMPDIR:-/tmp}/isotune-cli.XXXXXX") || exit 2
trap 'rm -rf "$TMP"' EXIT

. "$(dirname "$0")/testlib.sh"

header() { sed -n "s/^# expect-$1:[[:space:]]*//p" "$2" | head -n 1 | sed 's/[[:space:]]*$//'; }

have_python=0
if command -v python3 >/dev/null 2>&1; then have_python=1; fi

# py SCRIPT FILE: run a python check on a JSON file; prints its complaint.
py() {
    python3 - "$2" <<EOF
import json, math, sys
try:
    d = json.load(open(sys.argv[1]))
except Exception as e:
    print("not valid JSON: %s" % e)
    sys.exit(1)
$1
EOF
}

# ------------------------------------------------------------------------
# Bad specs

nbad=0
for f in "$SRC"/tests/data/bad/*.yaml; do
    [ -e "$f" ] || continue
    nbad=$((nbad + 1))
    name=$(basename "$f")
    want_exit=$(header exit "$f")
    want_where=$(header cli-where "$f")
    # The command may locate more than the library does (mechanisms: at the
    # isolators list), so a spec can state its own CLI location.
    [ -n "$want_where" ] || want_where=$(header where "$f")
    want_msg=$(header message "$f")
    issue=$(sed -n 's/^# parser-issue:[[:space:]]*//p' "$f" | head -n 1)
    before=$fail
    if [ -z "$want_exit" ] || [ -z "$want_where" ] || [ -z "$want_msg" ]; then
        bad "$name: incomplete expect-* header"
        continue
    fi
    run solve "$f"
    [ "$rc" = "$want_exit" ]
    check "$name: exit code" $? "$rc (stderr: $err)" "$want_exit"
    # The message without the file name (which may itself contain words).
    rest=${err//"$f"/}
    [[ $rest == *"$want_msg"* ]]
    check "$name: stderr message" $? "\"$err\"" "to contain \"$want_msg\""
    if [ "$want_where" != "0:0" ]; then
        [[ $err == *"$f:$want_where: "* ]]
        check "$name: location prefix" $? "\"$err\"" "to contain \"$f:$want_where: \""
    else
        [[ $err != *"$f:"[0-9]* ]]
        check "$name: no location" $? "\"$err\"" "no \"$f:LINE:COL\" prefix"
    fi
    if [ $fail -ne $before ] && [ -n "$issue" ]; then
        printf '  known parser issue (%s): %s\n' "$name" "$issue"
    fi
done
[ $nbad -ge 30 ]
check "number of bad specs" $? "$nbad" "at least 30"

# ------------------------------------------------------------------------
# solve

run solve "$CASE01"
check "solve case01: exit code" "$rc" "$rc (stderr: $err)" 0
[[ $out == *"Natural frequencies"* ]]
check "solve case01: text report" $? "\"${out:0:200}...\"" "\"Natural frequencies\""

run solve "$CASE01" --json
check "solve --json: exit code" "$rc" "$rc (stderr: $err)" 0
if [ $have_python -eq 1 ]; then
    printf '%s\n' "$out" >"$TMP/solve.json"
    msg=$(py '
need = ["natural_frequencies_hz", "modes", "effectivity", "static_deflection_m",
        "isolator_weight_n", "isolator_weight_fraction", "notch_frequencies_hz"]
bad = [k for k in need if k not in d]
if bad: print("missing keys %s" % bad); sys.exit(1)
if not isinstance(d["natural_frequencies_hz"], list) or len(d["natural_frequencies_hz"]) != 6:
    print("natural_frequencies_hz is not a list of 6: %r" % (d["natural_frequencies_hz"],)); sys.exit(1)
if not isinstance(d["modes"], list) or len(d["modes"]) != 6:
    print("modes is not a list of 6"); sys.exit(1)
E = d["effectivity"]
for h in ["1/rev", "N/rev", "2N/rev", "3N/rev", "4N/rev"]:
    if h not in E: print("effectivity has no %s (has %s)" % (h, list(E))); sys.exit(1)
    miss = [x for x in ["x", "y", "z", "roll", "pitch", "yaw"] if x not in E[h]]
    if miss: print("effectivity[%s] lacks %s" % (h, miss)); sys.exit(1)
for k in ["static_deflection_m", "isolator_weight_n", "isolator_weight_fraction"]:
    if not isinstance(d[k], (int, float)) or not d[k] > 0:
        print("%s is not a positive number: %r" % (k, d[k])); sys.exit(1)
if not isinstance(d["notch_frequencies_hz"], list) or not d["notch_frequencies_hz"]:
    print("notch_frequencies_hz is not a non-empty list"); sys.exit(1)
' "$TMP/solve.json")
    check "solve --json: content" $? "$msg" "valid JSON with the report keys"
else
    echo "SKIP: python3 not found; JSON content not checked"
fi

# ------------------------------------------------------------------------
# modes

run modes "$CASE01" --json
check "modes --json: exit code" "$rc" "$rc (stderr: $err)" 0
if [ $have_python -eq 1 ]; then
    printf '%s\n' "$out" >"$TMP/modes.json"
    msg=$(py '
if len(d.get("modes", [])) != 6: print("%d modes" % len(d.get("modes", []))); sys.exit(1)
if len(d.get("natural_frequencies_hz", [])) != 6: print("natural_frequencies_hz not 6"); sys.exit(1)
' "$TMP/modes.json")
    check "modes --json: 6 modes" $? "$msg" "valid JSON with 6 modes"
fi
run modes "$CASE01"
check "modes (text): exit code" "$rc" "$rc (stderr: $err)" 0

# ------------------------------------------------------------------------
# sweep

run sweep "$CASE01" --from 1 --to 100 --points 50 --csv
check "sweep --csv: exit code" "$rc" "$rc (stderr: $err)" 0
nlines=$(wc -l <"$TMP/out" | tr -d ' ')
[ "$nlines" = 51 ]
check "sweep --csv: line count" $? "$nlines" 51
first=$(head -n 1 "$TMP/out")
[ "$first" = "frequency_hz,E_x,E_y,E_z,E_roll,E_pitch,E_yaw" ]
check "sweep --csv: header" $? "\"$first\"" "\"frequency_hz,E_x,E_y,E_z,E_roll,E_pitch,E_yaw\""
second=$(sed -n 2p "$TMP/out")
last=$(tail -n 1 "$TMP/out")
[[ $second == 1,* && $last == 100,* ]]
check "sweep --csv: first and last frequency" $? "\"$second\" ... \"$last\"" "rows starting 1, and 100,"
nf=$(awk -F, 'NF != 7 { n++ } END { print n + 0 }' "$TMP/out")
[ "$nf" = 0 ]
check "sweep --csv: 7 fields per line" $? "$nf lines with another field count" 0

run sweep "$CASE01" --from 1 --to 100 --points 50 --json
check "sweep --json: exit code" "$rc" "$rc (stderr: $err)" 0
if [ $have_python -eq 1 ]; then
    printf '%s\n' "$out" >"$TMP/sweep.json"
    msg=$(py '
if len(d.get("frequency_hz", [])) != 50: print("frequency_hz has %d entries" % len(d.get("frequency_hz", []))); sys.exit(1)
E = d.get("effectivity", {})
for x in ["x", "y", "z", "roll", "pitch", "yaw"]:
    if len(E.get(x, [])) != 50: print("effectivity.%s has %d entries" % (x, len(E.get(x, [])))); sys.exit(1)
' "$TMP/sweep.json")
    check "sweep --json: content" $? "$msg" "valid JSON with 50 points per direction"
fi

# ------------------------------------------------------------------------
# check, version

run check "$CASE01"
check "check case01: exit code" "$rc" "$rc (stderr: $err)" 0
run version
[ "$rc" = 0 ] && [[ $out == isotune* ]]
check "version" $? "$rc \"$out\"" "0 \"isotune ...\""

# ------------------------------------------------------------------------
# Bad command lines: exit 1

usage_case() {
    local what=$1
    shift
    run "$@"
    [ "$rc" = 1 ]
    check "$what: exit code" $? "$rc (stderr: $err)" 1
    [ -n "$err" ]
    check "$what: says why on stderr" $? "empty stderr" "a message"
}
usage_case "no command"
usage_case "unknown command" frobnicate "$CASE01"
usage_case "unknown option" solve "$CASE01" --frobnicate
# issue 11: --points has a default now (tests/test_cli_io.sh checks the
# defaults); a --to below the default --from is still a usage error.
usage_case "sweep --to below the default --from" sweep "$CASE01" --to 0.01 --points 10
usage_case "sweep --from 0" sweep "$CASE01" --from 0 --to 100 --points 10
usage_case "sweep --points 0" sweep "$CASE01" --from 1 --to 100 --points 0
usage_case "sweep --to < --from" sweep "$CASE01" --from 10 --to 1 --points 10
usage_case "sweep --csv --json" sweep "$CASE01" --from 1 --to 10 --points 5 --csv --json
usage_case "sweep --method bogus" sweep "$CASE01" --from 1 --to 10 --points 5 --method bogus
usage_case "solve without SPEC" solve
usage_case "option missing its value" sweep "$CASE01" --from 1 --to 10 --points

# ------------------------------------------------------------------------
# Unreadable input: exit 2

missing="$SRC/tests/data/bad/no-such-file.yaml"
run solve "$missing"
[ "$rc" = 2 ]
check "missing file: exit code" $? "$rc (stderr: $err)" 2
[[ $err == *"$missing: cannot open"* ]]
check "missing file: message" $? "\"$err\"" "\"$missing: cannot open\""

: >"$TMP/empty.yaml"
run solve "$TMP/empty.yaml"
[ "$rc" = 2 ] && [[ $err == *"empty"* ]]
check "empty file: exit code and message" $? "$rc \"$err\"" "2 and \"empty\""

run check "$SRC/tests/data/bad/missing_rotor.yaml"
[ "$rc" = 2 ]
check "check on a bad spec: exit code" $? "$rc (stderr: $err)" 2

# ------------------------------------------------------------------------
# transmissibility: bench rigs and aircraft elements
# A load that does not deflect the element (z on the lateral bar): exit 1
# naming the cause, not a frequency "beyond the model".
run transmissibility "$SRC/problems/iris/bo105.yaml" --from 20 --to 30 --points 11 --element lateral --load z
[ "$rc" = 1 ] && [[ $err == *"does not deflect \"lateral\""*"choose --load"* ]] && [[ $err != *"beyond"* ]]
check "transmissibility: a load that does not deflect the element" $? "$rc ($err)" "1, 'does not deflect'"

DUAL="$SRC/problems/iris/bo105-dual-bench.yaml"
run transmissibility "$DUAL" --from 10 --to 80 --points 200 --csv
check "transmissibility --csv: exit code" "$rc" "$rc (stderr: $err)" 0
first=$(head -n 1 "$TMP/out")
[ "$first" = "frequency_hz,tr,phase_deg" ]
check "transmissibility --csv: header" $? "\"$first\"" "\"frequency_hz,tr,phase_deg\""
nlines=$(wc -l <"$TMP/out")
[ "$nlines" -eq 201 ]
check "transmissibility --csv: line count" $? "$nlines" 201

run transmissibility "$DUAL" --from 10 --to 80 --points 50 --json
check "transmissibility --json: exit code" "$rc" "$rc (stderr: $err)" 0
if [ $have_python = 1 ]; then
    msg=$(py '
need = ["notch_frequencies_hz", "tr_at_notch", "bucket_width_fraction", "bucket_edges_hz",
        "resonance_frequencies_hz", "frequency_hz", "tr", "phase_deg"]
missing = [k for k in need if k not in d]
if missing: print("missing keys", missing); sys.exit(1)
n = d["notch_frequencies_hz"]
if len(n) != 2 or not (28.2 < n[0] < 28.3 and 56.5 < n[1] < 56.6):
    print("notches", n); sys.exit(1)
if not (0.11 < d["bucket_width_fraction"][0] < 0.13): print("bucket", d["bucket_width_fraction"]); sys.exit(1)
if len(d["tr"]) != 50: print("sweep length", len(d["tr"])); sys.exit(1)
' "$TMP/out")
    check "transmissibility --json: keys and figures" $? "\"$msg\"" "all keys, notches 28.27/56.53 Hz, bucket ~12 %"
fi

run solve "$DUAL"
[ "$rc" = 0 ] && [[ $out == *"bucket at TR 0.1"* ]] && [[ $out == *"Published figures"* ]] && [[ $out != *"DIFFERS"* ]]
check "solve on a bench spec: report and published figures" $? "$rc \"${out:0:120}...\"" "0, buckets, published figures all ok"

run transmissibility "$SRC/problems/iris/yuh61a.yaml" --from 5 --to 40 --points 100 --element vertical-2
[ "$rc" = 0 ] && [[ $out == *"vertical-2"* ]] && [[ $out == *"notch 1"* ]]
check "transmissibility on an aircraft element" $? "$rc \"${out:0:120}...\"" "0 and the notch of vertical-2"

usage_case "transmissibility: unknown element" transmissibility "$SRC/problems/iris/yuh61a.yaml" --from 5 --to 40 --points 10 --element nosuch
usage_case "transmissibility: bad --load" transmissibility "$DUAL" --from 5 --to 40 --points 10 --load w
usage_case "transmissibility: no --points" transmissibility "$DUAL" --from 5 --to 40

run modes "$DUAL"
[ "$rc" = 2 ]
check "modes on a bench spec: input exit (2)" $? "$rc" 2

# ------------------------------------------------------------------------
# optimize

TUNE="$SRC/problems/kaman1968/tune-case04.yaml"
for alg in nlopt:LD_SLSQP ipopt; do
    run optimize "$TUNE" --algorithm "$alg" --json --out "$TMP/tuned.yaml"
    check "optimize $alg --json: exit code" "$rc" "$rc (stderr: $err)" 0
    if [ $have_python = 1 ]; then
        msg=$(py '
need = ["status", "reason", "objective_value", "design", "constraints", "evaluations", "seconds"]
missing = [k for k in need if k not in d]
if missing: print("missing keys", missing); sys.exit(1)
if d["status"] != "optimal": print("status", d["status"]); sys.exit(1)
c = d["constraints"][0]
if not all(k in c for k in ("name", "value", "limit", "margin", "active")): print("constraint keys", c); sys.exit(1)
if not any(c["active"] for c in d["constraints"]): print("no active constraint"); sys.exit(1)
if abs(d["objective_value"] / 4.4482216152605 - 24.4563) > 0.01: print("weight", d["objective_value"]); sys.exit(1)
if set(d["design"]) != {"R_over_r", "K_n_per_m", "Kx_n_per_m", "z_m"}: print("design", d["design"]); sys.exit(1)
' "$TMP/out")
        check "optimize $alg --json: keys and optimum (24.456 lb)" $? "\"$msg\"" "status optimal, weight 24.456 lb"
    fi
    run solve "$TMP/tuned.yaml" --json
    check "optimize $alg --out: the tuned spec solves" "$rc" "$rc (stderr: $err)" 0
    if [ $have_python = 1 ]; then
        msg=$(py '
w = d["isolator_weight_n"] / 4.4482216152605
if abs(w - 24.4563) > 0.01: print("weight", w); sys.exit(1)
if d["static_deflection_m"] > 0.1 * 0.0254 * (1 + 1e-6): print("deflection", d["static_deflection_m"]); sys.exit(1)
' "$TMP/out")
        check "optimize $alg --out: tuned weight and deflection" $? "\"$msg\"" "24.456 lb, <= 0.10 in"
    fi
done
run optimize "$TUNE"
[ "$rc" = 0 ] && [[ $out == *"design variable"* ]] && [[ $out == *"active"* ]]
check "optimize (text): before/after table" $? "$rc \"${out:0:100}...\"" "0, a table with active constraints"
run optimize "$CASE01"
[ "$rc" = 2 ] && [[ $err == *"no design: section"* ]] && [ "$err" = "isotune optimize: $CASE01: the spec has no design: section" ]
check "optimize on a spec without design: exit 2, the path once" $? "$rc \"$err\"" "2 and a message"
usage_case "optimize: unknown algorithm" optimize "$TUNE" --algorithm nlopt:NOPE
usage_case "optimize: no SPEC" optimize
run optimize "$SRC/problems/iris/bo105-dual-tune.yaml" --json --out "$TMP/dual.yaml"
# bo105-dual-tune stops at max_evaluations: feasible, not proven optimal (8)
[ "$rc" = 8 ]
check "optimize a bench design: exit code 8 (feasible, not proven)" $? "$rc (stderr: $err)" 8
run solve "$TMP/dual.yaml"
[ "$rc" = 0 ] && [[ $out == *"notch 2"* ]]
check "tuned dual bench solves" $? "$rc \"${out:0:100}\"" "0 and two notches"
# A coordinate whose optimum is at its origin to rounding (grad-dual-k3.yaml's
# xI ends at 7.08e-14 ft): the tuned spec is written in place and reloads (the
# bounds check refused its start as "1.69e+13 times wider than the start", and
# the writer fell back to the full form, losing the source's layout).
run optimize "$SRC/tests/data/design/grad-dual-k3.yaml" --out "$TMP/dualk3.yaml"
[ "$rc" = 0 ] && ! grep -q "The full form" "$TMP/dualk3.yaml" && grep -q "Comments, units and structure are the" "$TMP/dualk3.yaml"
check "optimize --out: a coordinate ending at its origin is written in place" $? "$rc $(grep -m1 'because' "$TMP/dualk3.yaml")" "0, in place"
run solve "$TMP/dualk3.yaml"
check "the in-place tuned spec with a coordinate at its origin solves" "$rc" "$rc (stderr: $err)" 0
# A dual bar designed in an aircraft (grad-dual-weight.yaml: the Kaman case 1
# DAVIs and a dual bar tuned by its notches to N/rev and 2N/rev): optimal;
# the tuned spec re-solves within every constraint, to the optimum's weight,
# with the dual bar's notches still on N/rev and 2N/rev.
DUALAC="$SRC/tests/data/design/grad-dual-weight.yaml"
run optimize "$DUALAC" --json --out "$TMP/dualac.yaml"
check "optimize a dual-bar aircraft: exit 0" "$rc" "$rc (stderr: $err)" 0
if [ $have_python = 1 ]; then
    cp "$TMP/out" "$TMP/dualac-opt.json"
    msg=$(py '
if d["status"] != "optimal": print("status", d["status"]); sys.exit(1)
if abs(d["objective_value"] / 4.4482216152605 - 55.255) > 0.01: print("weight", d["objective_value"]); sys.exit(1)
bad = [c["name"] for c in d["constraints"] if c["g"] > 1e-6]
if bad: print("violated", bad); sys.exit(1)
if not any(c["active"] and c["name"].startswith("E_z(2N/rev)") for c in d["constraints"]): print("E_z(2N/rev) not active"); sys.exit(1)
' "$TMP/out")
    check "optimize a dual-bar aircraft --json: optimal, 55.255 lb, E_z(2N/rev) active" $? "\"$msg\"" "optimal within its constraints"
fi
run solve "$TMP/dualac.yaml" --json
check "optimize a dual-bar aircraft --out: the tuned spec solves" "$rc" "$rc (stderr: $err)" 0
if [ $have_python = 1 ]; then
    msg=$(python3 - "$TMP/out" "$TMP/dualac-opt.json" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1]))
o = json.load(open(sys.argv[2]))
tol = 1e-6
fail = []
if abs(d["isolator_weight_n"] - o["objective_value"]) > 1e-9 * o["objective_value"]: fail.append("weight %r" % d["isolator_weight_n"])
if d["static_deflection_m"] > 0.05 * 0.0254 * (1 + tol): fail.append("deflection %r" % d["static_deflection_m"])
E = d["effectivity"]
for k in ("x", "y", "z", "roll", "pitch"):
    if E["1/rev"][k] < 0.85 * (1 - tol): fail.append("E_%s(1/rev) %r" % (k, E["1/rev"][k]))
if E["2N/rev"]["z"] < 1.4 * (1 - tol): fail.append("E_z(2N/rev) %r" % E["2N/rev"]["z"])
if E["2N/rev"]["pitch"] < 1.3 * (1 - tol): fail.append("E_pitch(2N/rev) %r" % E["2N/rev"]["pitch"])
f1 = d["harmonics_hz"]["1/rev"]
if min(d["natural_frequencies_hz"]) < 1.05 * f1 * (1 - tol): fail.append("modes %r" % d["natural_frequencies_hz"])
iris = [e for e in d["elements"] if e["name"] == "iris"]
want = [d["harmonics_hz"]["N/rev"], d["harmonics_hz"]["2N/rev"]]
if len(iris) != 1 or iris[0]["kind"] != "dual_bar" or len(iris[0]["notch_hz"]) != 2 or \
   any(abs(a - b) > 1e-12 * b for a, b in zip(iris[0]["notch_hz"], want)):
    fail.append("iris notches %r, want %r" % (iris and iris[0].get("notch_hz"), want))
if fail: print("; ".join(fail)); sys.exit(1)
EOF
)
    check "tuned dual-bar aircraft: every constraint met, notches on N/rev and 2N/rev" $? "\"$msg\"" "all held"
fi
# A bench unit's K variable is shown in the unit its spec writes (lbf/in;
# it was lbf/ft, the unit system's).
sed 's/^  variables:$/  variables:\n    - {name: K, field: K, elements: iris, range: [0.8, 1.25]}/' \
    "$SRC/problems/iris/bo105-dual-tune.yaml" >"$TMP/dualk.yaml"
run optimize "$TMP/dualk.yaml"
row=$(printf '%s\n' "$out" | grep '^  K ')
[[ $row == *" 59210 "*"lbf/in"* ]]
check "optimize a bench K variable: shown in lbf/in as the spec writes it" $? "'$row' ($rc $err)" "K 59210 ... lbf/in"

# The feasibility phase: the default SLSQP stalls infeasible on the UH-60-class
# problem; the layer's phase finds a feasible point and the restart the optimum
# (18.146 lb, as Ipopt and MMA find it; test_optimize holds the figures).
run optimize "$SRC/problems/uh60class/tune-uh60class.yaml" --json
check "optimize uh60class (default SLSQP): exit 0" "$rc" "$rc (stderr: $err)" 0
if [ $have_python = 1 ]; then
    msg=$(py '
fp = d.get("feasibility_phase", {})
if d.get("status") != "optimal": print("status", d.get("status")); sys.exit(1)
if not (fp.get("used") and fp.get("found_feasible") and fp.get("evaluations", 0) > 0): print("phase", fp); sys.exit(1)
if d.get("restarts") != 1 or d.get("stalled") is not False: print("restarts/stalled", d.get("restarts"), d.get("stalled")); sys.exit(1)
if abs(d["isolator_weight_n"] / 4.4482216152605 - 18.146) > 0.001: print("weight", d["isolator_weight_n"]); sys.exit(1)
' "$TMP/out")
    check "optimize uh60class --json: feasibility phase used, restart, 18.146 lb" $? "\"$msg\"" "optimal via the phase"
fi
# The spec can switch the phase off: then SLSQP's stall stands (exit 5).
{ cat "$SRC/problems/uh60class/tune-uh60class.yaml"; echo "optimizer: {feasibility_phase: 0}"; } \
    > "$TMP/uh60-nophase.yaml"
run optimize "$TMP/uh60-nophase.yaml"
[ "$rc" = 5 ] && [[ $out == *"nlopt:LD_SLSQP: infeasible"* ]]
check "optimize uh60class, optimizer.feasibility_phase: 0: infeasible (exit 5)" $? "$rc \"${out:0:120}\" ($err)" "5, infeasible"
# An unreachable static deflection (0.005 in; the stiffest K gives 0.0100 in)
# with feasibility_phase: 0: SLSQP stops roundoff-limited where MMA and Ipopt
# converge, and was "failed" (exit 6). The violation is stationary at its end
# (K on its bound), so every algorithm reports infeasible (exit 5), at the
# same least violation (1.0001, scaled). Ipopt only where it loads.
INFEAS="$SRC/tests/data/design/infeasible-deflection.yaml"
for alg in nlopt:LD_SLSQP nlopt:LD_MMA ipopt; do
    run optimize "$INFEAS" --algorithm "$alg" --json
    if [ "$alg" = ipopt ] && [ "$rc" != 5 ] && [[ $err == *"could not be loaded"* ]]; then
        printf '  skipped: %s on the infeasible deflection problem (%s)\n' "$alg" "${err:0:160}"
        continue
    fi
    [ "$rc" = 5 ]
    check "optimize infeasible-deflection --algorithm $alg (feasibility_phase 0): exit 5" $? \
        "$rc (stderr: ${err:0:200})" 5
    if [ $have_python = 1 ]; then
        msg=$(py '
if d.get("status") != "infeasible": print("status", d.get("status"), d.get("reason")); sys.exit(1)
if d["feasibility_phase"].get("used"): print("phase used", d["feasibility_phase"]); sys.exit(1)
if abs(d["max_violation"] - 1.0000980245) > 1e-8: print("max_violation", d["max_violation"]); sys.exit(1)
if "'"$alg"'" == "nlopt:LD_SLSQP" and not ("NLOPT_ROUNDOFF_LIMITED" in d["reason"] and "violation is stationary" in d["reason"]):
    print("reason", d["reason"]); sys.exit(1)
' "$TMP/out")
        check "optimize infeasible-deflection --algorithm $alg --json: status infeasible, max_violation 1.0001" $? \
            "\"$msg\"" "infeasible, phase not used, 1.0000980245"
    fi
done
# The other side of the rule: a weight limit of 0.1 lbf instead, where SLSQP
# also stops roundoff-limited but at a violation of 53.1 that is not
# stationary (MMA reaches 14.6): infeasibility is not established, "failed".
sed -e 's|{quantity: static_deflection, max: "0.005 in"}|{quantity: isolator_weight, max: "0.1 lbf"}|' \
    "$INFEAS" >"$TMP/infeas-weight.yaml"
run optimize "$TMP/infeas-weight.yaml"
[ "$rc" = 6 ] && [[ $out == *"nlopt:LD_SLSQP: failed (NLOPT_ROUNDOFF_LIMITED"* ]] &&
    [[ $out == *"violation is not stationary (residual "*" > kkt_tol 1e-06): infeasibility not established"* ]]
check "optimize a weight limit of 0.1 lbf, SLSQP without the phase: failed, violation not stationary (exit 6)" $? \
    "$rc \"${out:0:400}\" ($err)" "6, failed, not stationary"

# multistart (issue 9): -j 2 spreads the starts over worker processes and
# prints what -j 1 prints (but the seconds); no temporary file is left.
SEP="$SRC/problems/kaman1968/tune-case06-separation.yaml"
mkdir -p "$TMP/mstmp"
TMPDIR="$TMP/mstmp" "$BIN" optimize "$SEP" --json -j 1 >"$TMP/ms1" 2>"$TMP/err"
rc1=$?
TMPDIR="$TMP/mstmp" "$BIN" optimize "$SEP" --json -j 2 >"$TMP/ms2" 2>"$TMP/err"
rc2=$?
[ "$rc1" = 0 ] && [ "$rc2" = 0 ] && grep -q '"multistart"' "$TMP/ms1" &&
    diff <(grep -v '"seconds"' "$TMP/ms1") <(grep -v '"seconds"' "$TMP/ms2") >/dev/null
check "optimize multistart: -j 2 output equals -j 1" $? "exit $rc1 / $rc2, $(diff <(grep -v '"seconds"' "$TMP/ms1") <(grep -v '"seconds"' "$TMP/ms2") | head -c 300)" "0 / 0, identical"
left=$(ls -A "$TMP/mstmp")
[ -z "$left" ]
check "optimize multistart -j 2: no temporary file left" $? "\"$left\"" "nothing"
# The reason's count of the best and the text table's row 1 are one count:
# the optima at the best value (value_index 0), the starts that ended at
# them and the first of those starts, as the JSON's optima sum to; the
# reported design's own count is said apart. The reason read "the best
# found 1 times, first by start 15" (one optimum's) where row 1 read
# "optima 10, found 10, first 0" (the value's).
run optimize "$SEP" --algorithm multistart
if [ "$rc" = 0 ] && [ $have_python = 1 ]; then
    printf '%s\n' "$out" >"$TMP/ms1_text"
    msg=$(py '
import re
t = open(sys.argv[1] + "_text").read()
o = [q for q in d["multistart"]["optima"] if q["value_index"] == 0]
want = (sum(q["found"] for q in o), len(o), min(q["first_start"] for q in o))
m = re.search(r"the best value reached by (\d+) starts? at (\d+) distinct optim(?:um|a), first by start (\d+)", d["reason"])
row = re.search(r"^ +1 +\S+ +\S+ +\S+ +\S+ +(\d+) +(\d+) +(\d+) ", t, re.M)
e = []
if not m: e.append("reason lacks the best value count: %s" % d["reason"][:300])
elif (int(m.group(1)), int(m.group(2)), int(m.group(3))) != want: e.append("reason %s, JSON %s" % (m.groups(), want))
if not row: e.append("no row 1 in the text")
elif (int(row.group(2)), int(row.group(1)), int(row.group(3))) != want: e.append("row 1 optima/found/first %s, JSON %s" % (row.groups(), want))
if "the best found" in t or "times," in d["reason"]: e.append("old wording")
own = o[0]
if len(o) > 1 and ("the design reported was reached by %d start" % own["found"]) not in d["reason"]: e.append("the reported design count missing")
if e: print("; ".join(e)); sys.exit(1)
print("reason and row 1: found %d at %d optima, first %d" % want)
' "$TMP/ms1")
    check "optimize multistart: the reason and row 1 count the best alike (found, optima, first)" $? "$msg" "equal to the JSON optima at value 0"
else
    check "optimize multistart --algorithm multistart exits 0" "$rc" "$rc ($err)" 0
fi
usage_case "optimize -j 0" optimize "$SEP" -j 0

# Non-regular inputs: a FIFO with no writer is refused at once (it used to
# block forever), a directory too; "-" reads standard input.
rm -f "$TMP/fifo"; mkfifo "$TMP/fifo"
timeout 10 "$BIN" check "$TMP/fifo" >"$TMP/out" 2>"$TMP/err"; rc=$?; err=$(cat "$TMP/err")
[ "$rc" = 2 ] && [[ $err == *"not a regular file (a FIFO)"* ]]
check "check on a FIFO: refused at once (exit 2)" $? "$rc \"$err\"" "2, not a regular file (a FIFO)"
run check "$TMP"
[ "$rc" = 2 ] && [[ $err == *"not a regular file (a directory)"* ]]
check "check on a directory: exit 2" $? "$rc \"$err\"" "2, not a regular file (a directory)"
"$BIN" solve - --json < "$CASE01" > "$TMP/stdin.json" 2>"$TMP/err"; rc=$?
"$BIN" solve "$CASE01" --json > "$TMP/file.json" 2>/dev/null
[ "$rc" = 0 ] && cmp -s "$TMP/stdin.json" "$TMP/file.json"
check "solve - (standard input) = solve FILE" $? "$rc $(cat "$TMP/err")" "0, identical JSON"

# A notch too damped for a bucket (TR 0.32 at the notch): "no bucket", never
# "0.00 %, nan to nan Hz" (issue 10).
sed 's/^    K: "95996.375 lbf\/ft" /    eta: 0.3\n    K: "95996.375 lbf\/ft" /' "$CASE01" > "$TMP/damped.yaml"
run solve "$TMP/damped.yaml"
[ "$rc" = 0 ] && [[ $out == *"no bucket (TR stays above 0.1 at the notch)"* ]] && ! grep -qwi nan "$TMP/out"
check "solve: a damped notch without a bucket says so, no nan" $? "$rc \"$(grep -i notch "$TMP/out")\"" "0, no bucket"
run transmissibility "$TMP/damped.yaml" --from 5 --to 30 --points 200
# ("resonance" contains the letters "nan": look for the word.)
[ "$rc" = 0 ] && [[ $out == *"no bucket: TR stays above 0.1 at the notch"* ]] && ! grep -qwi nan "$TMP/out"
check "transmissibility: a damped notch without a bucket says so, no nan" $? "$rc" "0, no bucket"

# ------------------------------------------------------------------------
# One option parser: checked numbers, options vs spec arguments, --help

usage_case "sweep --points x" sweep "$CASE01" --from 1 --to 100 --points x
[[ $err == *"isotune sweep: --points expects an integer"*"got 'x'"* ]]
check "sweep --points x: message" $? "\"$err\"" "\"isotune sweep: --points expects an integer ..., got 'x'\""
usage_case "sweep --points 2.5" sweep "$CASE01" --from 1 --to 100 --points 2.5
usage_case "sweep --points 10abc" sweep "$CASE01" --from 1 --to 100 --points 10abc
usage_case "sweep --from 1x" sweep "$CASE01" --from 1x --to 100 --points 10
[[ $err == *"--from expects"*"got '1x'"* ]]
check "sweep --from 1x: message" $? "\"$err\"" "\"--from expects ..., got '1x'\""
usage_case "sweep --from nan" sweep "$CASE01" --from nan --to 100 --points 10
usage_case "sweep --points 1e9 (above 1e8)" sweep "$CASE01" --from 1 --to 100 --points 1e9
run sweep "$CASE01" --from 1 --to 100 --points 1e2 --csv
nlines=$(wc -l <"$TMP/out" | tr -d ' ')
[ "$rc" = 0 ] && [ "$nlines" = 101 ]
check "sweep --points 1e2 is the integer 100" $? "$rc, $nlines lines" "0, 101 lines"
usage_case "optimize --max-evaluations x" optimize "$SRC/problems/kaman1968/tune-case04.yaml" --max-evaluations x
usage_case "optimize --max-evaluations 0" optimize "$SRC/problems/kaman1968/tune-case04.yaml" --max-evaluations 0
usage_case "optimize --seed -1" optimize "$SRC/problems/kaman1968/tune-case04.yaml" --seed -1
usage_case "transmissibility --points x" transmissibility "$SRC/problems/iris/bo105-dual-bench.yaml" --from 5 --to 40 --points x
usage_case "solve: two SPECs" solve "$CASE01" "$CASE01"
[[ $err == *"unexpected argument"* ]]
check "solve: two SPECs: message" $? "\"$err\"" "\"unexpected argument\""
usage_case "check --json SPEC" check --json "$CASE01"
[[ $err != *"cannot open"* ]]
check "check --json SPEC does not open --json" $? "\"$err\"" "no \"cannot open\""
usage_case "check: two SPECs" check "$CASE01" "$CASE01"
usage_case "option given twice" solve "$CASE01" --json --json
usage_case "bench: four SPECs" bench a b c d
for c in solve modes sweep transmissibility tr optimize check bench; do
    run "$c" --help
    [ "$rc" = 0 ] && [[ $out == "usage: isotune "* ]] && [[ $out == *"exit codes"* ]]
    check "$c --help" $? "$rc \"${out:0:60}\"" "0 and a usage text with the exit codes"
done
run --help
[ "$rc" = 0 ] && [[ $out == *"5  optimize: infeasible"* ]] && [[ $out == *"6  optimize: failed"* ]]
check "isotune --help: the exit-code table" $? "$rc \"${out: -300}\"" "0 and codes 5 and 6"

# ------------------------------------------------------------------------
# Exit code 3: the same from every command (a model with mechanisms)

MECH="$SRC/tests/data/cli/mechanism_bar.yaml"
for c in "solve" "modes" "sweep --from 1 --to 10 --points 5" "transmissibility --from 1 --to 10 --points 5" \
    "check" "optimize"; do
    # shellcheck disable=SC2086
    run $c "$MECH"
    [ "$rc" = 3 ] && [[ $err == *"mechanism"* ]]
    check "mechanisms: $c exits 3" $? "$rc (stderr: $err)" "3 and \"mechanism\""
done

# ------------------------------------------------------------------------
# Exit code 4: output errors; atomic output files

if [ -w /dev/full ]; then
    "$BIN" solve "$CASE01" >/dev/full 2>"$TMP/err"
    rc=$?
    [ "$rc" = 4 ]
    check "solve > /dev/full: exit 4" $? "$rc ($(cat "$TMP/err"))" 4
    run sweep "$CASE01" --from 1 --to 100 --points 2000 -o /dev/full
    [ "$rc" = 4 ]
    check "sweep -o /dev/full: exit 4" $? "$rc (stderr: $err)" 4
fi
run sweep "$CASE01" --from 1 --to 100 --points 10 -o "$TMP/no-such-dir/e.csv"
[ "$rc" = 4 ] && [ -n "$err" ]
check "sweep -o into a missing directory: exit 4" $? "$rc (stderr: $err)" "4 and a message"
mkdir -p "$TMP/atomic"
run sweep "$CASE01" --from 1 --to 100 --points 50 -o "$TMP/atomic/e.csv"
nlines=$(wc -l <"$TMP/atomic/e.csv" 2>/dev/null | tr -d ' ')
left=$(find "$TMP/atomic" -name '.*' -type f | wc -l | tr -d ' ')
[ "$rc" = 0 ] && [ "$nlines" = 51 ] && [ "$left" = 0 ] && [ -z "$out" ]
check "sweep -o FILE: the file, nothing on stdout, no temporary file" $? "$rc, $nlines lines, $left left" "0, 51, 0"
run transmissibility "$SRC/problems/iris/bo105-dual-bench.yaml" --from 10 --to 80 --points 20 --json -o "$TMP/atomic/tr.json"
left=$(find "$TMP/atomic" -name '.*' -type f | wc -l | tr -d ' ')
[ "$rc" = 0 ] && [ -s "$TMP/atomic/tr.json" ] && [ "$left" = 0 ]
check "transmissibility -o FILE: written, no temporary file" $? "$rc, $left left" "0, 0"
# A write that fails half-way (file size limit): exit 4, the old file stays
# whole, no temporary file is left.
printf 'old\n' >"$TMP/atomic/big.csv"
(
    trap '' XFSZ
    ulimit -f 8
    "$BIN" sweep "$CASE01" --from 1 --to 100 --points 200000 -o "$TMP/atomic/big.csv" >/dev/null 2>"$TMP/err"
)
rc=$?
left=$(find "$TMP/atomic" -name '.*' -type f | wc -l | tr -d ' ')
kept=$(cat "$TMP/atomic/big.csv")
[ "$rc" = 4 ] && [ "$left" = 0 ] && [ "$kept" = old ]
check "a failed write: exit 4, old file kept, no temporary file" $? "$rc, $left left, file \"${kept:0:20}\" ($(cat "$TMP/err"))" "4, 0 left, \"old\""

# ------------------------------------------------------------------------
# Optimize outcomes: 5 infeasible, 6 failed, 0 with a warning when stopped

INFEAS="$SRC/tests/data/cli/infeasible.yaml"
rm -f "$TMP/atomic/inf.yaml"
run optimize "$INFEAS" --out "$TMP/atomic/inf.yaml"
[ "$rc" = 5 ] && [[ $out == *"infeasible"* ]]
check "optimize infeasible: exit 5" $? "$rc \"${out:0:160}\"" "5, \"infeasible\""
[ ! -e "$TMP/atomic/inf.yaml" ] && [[ $err == *"not written"* ]]
check "optimize infeasible: --out not written" $? "$(ls "$TMP/atomic") ($err)" "no inf.yaml, \"not written\""
run optimize "$INFEAS" --json
[ "$rc" = 5 ]
check "optimize infeasible --json: exit 5" $? "$rc" 5
if [ $have_python = 1 ]; then
    msg=$(py 'sys.exit(0 if d["status"] == "infeasible" and d["max_violation"] > 0 else print(d["status"], d["max_violation"]) or 1)' "$TMP/out")
    check "optimize infeasible --json: status and violation" $? "\"$msg\"" "infeasible, max_violation > 0"
fi
run optimize "$INFEAS" --out "$TMP/atomic/inf.yaml" --out-always
head1=$(head -n 1 "$TMP/atomic/inf.yaml" 2>/dev/null)
[ "$rc" = 5 ] && [[ $head1 == "# isotune "*" optimize: status infeasible, algorithm nlopt:LD_SLSQP" ]]
check "optimize infeasible --out-always: written, status in the header" $? "$rc \"$head1\"" "5, \"# isotune ... status infeasible ...\""
usage_case "optimize --out-always without --out" optimize "$INFEAS" --out-always

FAILED="$SRC/tests/data/cli/failed.yaml"
rm -f "$TMP/atomic/failed.yaml"
# fault_nlopt (tests/fault_nlopt.c) makes every NLopt run return
# NLOPT_INVALID_ARGS; ASan must not insist on coming first in the preload list.
export ASAN_OPTIONS="${ASAN_OPTIONS:-}:verify_asan_link_order=0"
LD_PRELOAD="$FAULT_NLOPT${LD_PRELOAD:+:$LD_PRELOAD}" run optimize "$FAILED" --out "$TMP/atomic/failed.yaml"
[ "$rc" = 6 ] && [[ $out == *"nlopt:LD_SLSQP: failed (NLOPT_INVALID_ARGS"* ]]
check "optimize failed: exit 6" $? "$rc \"${out:0:160}\" ($err)" "6, \"nlopt:LD_SLSQP: failed (NLOPT_INVALID_ARGS ...\""
[ ! -e "$TMP/atomic/failed.yaml" ]
check "optimize failed: --out not written" $? "$(ls "$TMP/atomic")" "no failed.yaml"

run optimize "$SRC/problems/kaman1968/tune-case04.yaml" --max-evaluations 3
[ "$rc" = 8 ] && [[ $out == *": feasible ("* ]] && [[ $err == *"feasible, but not proven optimal"* ]] &&
    [[ $err == *"max_evaluations"* ]]
check "optimize stopped on a limit: exit 8, feasible, why on stderr" $? "$rc \"${out:0:120}\" ($err)" "8, feasible, the reason on stderr"
# A limit written in mm in an imperial spec: the constraint's name, its
# limit column and the table's header all say mm (the name said "0.1 in").
sed 's|{quantity: static_deflection, max: "0.10 in"}|{quantity: static_deflection, max: "2.54 mm"}|' "$TUNE" >"$TMP/mm.yaml"
run optimize "$TMP/mm.yaml"
row=$(printf '%s\n' "$out" | grep '^  static_deflection')
[ "$rc" = 0 ] && [[ $row == *"static_deflection <= 2.54 mm"*" 2.54 "* ]] && [[ $out == *"(deflections in mm,"* ]]
check "optimize: a limit in mm is named, shown and headed in mm" $? "$rc '$row'" "static_deflection <= 2.54 mm ... 2.54"
# A published figure that is not reproduced: the report with DIFFERS on its
# row, a line on stderr, exit 10; the bundled spec itself reproduces both (0).
sed 's|^    min: 10$|    min: 1000|' "$SRC/problems/iris/bo105.yaml" >"$TMP/pub.yaml"
run solve "$TMP/pub.yaml"
[ "$rc" = 10 ] && [[ $out == *"effectivity z at 4/rev"*"DIFFERS"* ]] && [[ $err == *"1 of 2 published figures not reproduced (first: effectivity z at 4/rev"* ]]
check "solve: a published figure not reproduced: exit 10" $? "$rc ($err)" "10, DIFFERS, stderr"
# A value just outside its statement is shown with every digit: with 4 it
# read "computed 0.117 DIFFERS" beside ">= 0.117" (bucket width 0.1169977).
sed 's|^    value: 0.117$|    min: 0.117|; /^    tolerance: 0.003$/d' "$SRC/problems/iris/bo105-bench.yaml" >"$TMP/pubmin.yaml"
run solve "$TMP/pubmin.yaml"
row=$(printf '%s\n' "$out" | grep '^  bucket_width_fraction')
[ "$rc" = 10 ] && [[ $row == *">= 0.117"*"computed 0.11699"*"DIFFERS"* ]]
check "solve: a published figure just outside its bound shows its digits" $? "$rc '$row'" \
    "10, '>= 0.117 computed 0.11699... DIFFERS'"
# A published effectivity of a direction the excitation does not drive has
# nothing to compare: "could not evaluate", not "computed 0 DIFFERS".
sed 's|^published:$|published:\n  - {figure: effectivity, at: 4/rev, direction: yaw, min: 10}|' \
    "$SRC/problems/iris/bo105.yaml" >"$TMP/pubyaw.yaml"
run solve "$TMP/pubyaw.yaml"
row=$(printf '%s\n' "$out" | grep '^  effectivity yaw')
[ "$rc" = 10 ] && [[ $row == *"could not evaluate: direction yaw is not excited"* ]]
check "solve: a published effectivity of an unexcited direction" $? "$rc '$row'" "10, 'not excited'"
run solve "$SRC/problems/iris/bo105.yaml"
[ "$rc" = 0 ] && [[ $out != *"DIFFERS"* ]]
check "solve: the bundled published figures reproduce: exit 0" $? "$rc ($err)" 0
# A transient in z/pitch of a model with an in-plane (x) mechanism runs: the
# plane model has no in-plane members. Its figures equal case 33's. In all
# DOF the mechanism is refused at the isolators (3).
run transient "$SRC/tests/data/cli/case33_no_longitudinal.yaml" --input sin2 --duration 0.6 --load-g 3
a=$(printf '%s\n' "$out" | grep '^Steady deflection' | awk '{print $3}')
run transient "$SRC/problems/kaman1968/case33.yaml" --input sin2 --duration 0.6 --load-g 3
b=$(printf '%s\n' "$out" | grep '^Steady deflection' | awk '{print $3}')
[ -n "$a" ] && [ "$a" = "$b" ]
check "transient z,pitch without longitudinal springs: runs, case 33's figures" $? "'$a' vs '$b'" "equal"
run transient "$SRC/tests/data/cli/case33_no_longitudinal.yaml" --input sin2 --duration 0.6 --load-g 3 --dofs all
[ "$rc" = 3 ] && [[ $err == *"case33_no_longitudinal.yaml:"*": isolators: the model has 1 mechanism"* ]]
check "transient all DOF without longitudinal springs: exit 3 at the isolators" $? "$rc ($err)" "3, mechanism"
# The plane model on an aircraft that rolls under the vertical load: a
# warning names the isolator and both models' held 1 g deflections, which
# are each model's own (V-4: the lever rule's roll share is left out, -4.6 %);
# case 33 (symmetric) and --dofs all say nothing.
OFFS="$SRC/tests/data/cli/offset-springs.yaml"
run transient "$OFFS" --input sin2 --duration 0.6 --load-g 3
w1=$err
run transient "$OFFS" --input ramp --duration 0.6 --load-g 1 --dofs all --json
printf '%s\n' "$out" >"$TMP/offa.json"
da=$(py 'print("%+.6g" % [e for e in d["isolators"] if e["name"] == "V-4"][0]["steady_deflection_m"])' "$TMP/offa.json")
run transient "$OFFS" --input ramp --duration 0.6 --load-g 1 --json
printf '%s\n' "$out" >"$TMP/offp.json"
dp=$(py 'print("%+.6g" % [e for e in d["isolators"] if e["name"] == "V-4"][0]["steady_deflection_m"])' "$TMP/offp.json")
run transient "$OFFS" --input sin2 --duration 0.6 --load-g 3 --dofs all
w2=$err
run transient "$SRC/problems/kaman1968/case33.yaml" --input sin2 --duration 0.6 --load-g 3
w3=$err
[[ $w1 == *"warning: the z,pitch (1968 plane) model is 4.6 % of the largest deflection off the full model at V-4 (held 1 g: $da m on all DOF, $dp m on z,pitch)"* ]] &&
    [ -n "$da" ] && [ -z "$w2" ] && [ -z "$w3" ]
check "transient z,pitch on a lateral cg offset: warns at V-4 with both models' held deflections; all DOF and case 33 quiet" $? \
    "'$w1' (all DOF $da, z,pitch $dp) / '$w2' / '$w3'" "the warning, then nothing"
# Mounts inclined all the same way on a symmetric aircraft: the plane model's
# mounts agree with the full model's, but the lateral and longitudinal springs
# it leaves out (figures 0) deflect more than the mounts under the vertical
# load (lon-1 -0.001524 m, 150.5 % of the mounts' 0.0010125 m); the warning
# compared the kept isolators only and said nothing. The same layout with
# vertical mounts stays quiet.
INCL="$SRC/tests/data/cli/inclined-uniform.yaml"
run transient "$INCL" --input sin2 --duration 0.4 --load-g 1
w1=$err
sed 's/\[0.3, 0.2, 1\]/z/' "$INCL" >"$TMP/incl-vert.yaml"
run transient "$TMP/incl-vert.yaml" --input sin2 --duration 0.4 --load-g 1
w2=$err
[[ $w1 == *"warning: lon-1, which the z,pitch (1968 plane) model leaves out (its figures are 0), deflects -0.001524 m under the held 1 g on all DOF, 150.5 % of the largest"* ]] &&
    [ -z "$w2" ]
check "transient z,pitch on uniformly inclined mounts: warns at the dropped lon-1; vertical mounts quiet" $? \
    "'$w1' / '$w2'" "the warning, then nothing"
# A travel pulse shorter than the lowest elastic period: check refuses it
# at the constraint, saying why and the period.
run check "$SRC/tests/data/cli/travel_short_pulse.yaml"
[ "$rc" = 2 ] && [[ $err == *"travel_short_pulse.yaml:72:5: constraints[5]: travel DAVI-1 vert"*"the pulse (duration 0.05 s) must be longer than the lowest elastic mode's period, 1/f = 0.08372 s (f = 11.95 Hz"* ]]
check "check: a travel pulse shorter than the lowest elastic period is refused at the constraint" $? "$rc ($err)" \
    "2, the period"
# transmissibility's frequency column is the grid asked for, --to exactly
# (it was 2 pi f / 2 pi: 21.999999999999996, 29.999999999999996).
run tr "$CASE01" --from 2 --to 30 --points 15 --csv
col=$(printf '%s\n' "$out" | tail -n +2 | cut -d, -f1 | tr '\n' ' ')
[ "$rc" = 0 ] && [ "$col" = "2 4 6 8 10 12 14 16 18 20 22 24 26 28 30 " ]
check "tr --csv: the frequency column is the grid, ending on --to" $? "$rc '$col'" "2 4 ... 30"
# A figure whose files (FILE.svg, FILE.gp, FILE.dat) include the input is
# refused (exit 1) and the input is kept: solve foo.dat --plot foo.svg wrote
# gnuplot data over the spec, and plot r.dat its own data over the result.
cp "$CASE01" "$TMP/foo.dat"
sum0=$(cksum <"$TMP/foo.dat")
run solve "$TMP/foo.dat" --plot "$TMP/foo.svg"
[ "$rc" = 1 ] && [[ $err == *"is the input"* ]] && [ "$(cksum <"$TMP/foo.dat")" = "$sum0" ]
check "solve --plot over its own input: refused, the spec kept" $? "$rc ($err)" "1, spec unchanged"
"$BIN" solve "$CASE01" --json >"$TMP/r.dat" 2>/dev/null
sum0=$(cksum <"$TMP/r.dat")
run plot "$TMP/r.dat"
[ "$rc" = 1 ] && [ "$(cksum <"$TMP/r.dat")" = "$sum0" ]
check "plot RESULT.dat: refused (its FILE.dat is the result), the result kept" $? "$rc ($err)" "1, result unchanged"
# An objective term on one notch (notch: 1, docs/spec.md) is accepted.
run check "$SRC/tests/data/cli/objective_notch_key.yaml"
check "objective notch: 1 accepted by check" "$rc" "$rc ($err)" 0
# The mechanism message is in the spec's length unit (ft here, was m).
run solve "$SRC/tests/data/cli/mechanism_imperial.yaml"
[ "$rc" = 3 ] && [[ $err == *"yaw (about the axis through (0, 0, 0) ft)"*"a pair at x = +-2.06 ft from it"* ]]
check "mechanism message in ft for an imperial spec" $? "$rc ($err)" "3, ... ft"
# The mechanism message's advice works: the single-bar model with the springs
# it names has no mechanism.
run solve "$SRC/tests/data/cli/mechanism_advice_followed.yaml"
[ "$rc" = 0 ] && [[ $out == *"6 elastic modes"* ]]
check "mechanism advice, followed: the model solves" $? "$rc ($err)" "0, 6 elastic modes"
# A method that does not apply to the model: 9, not 3 (the model solves).
run sweep "$SRC/problems/iris/yuh61a.yaml" --method modal --points 3
[ "$rc" = 9 ] && [[ $err == *"the modal method needs an undamped or proportionally damped model"* ]]
check "sweep --method modal on a damped model: exit 9" $? "$rc ($err)" "9, the modal method needs ..."
run sweep "$SRC/problems/iris/yuh61a.yaml" --method direct --points 3
check "sweep --method direct on the same model: exit 0" "$rc" "$rc ($err)" 0
# A convergence claim that fails the KKT check (MMA's xtol stop on the
# compound problem, at a point worse than the start) is not "optimal"
# either: 8, with the residual in the reason.
run optimize "$SRC/problems/kaman1968/tune-case27-compound.yaml" --algorithm nlopt:LD_MMA
[ "$rc" = 8 ] && [[ $out == *": feasible ("*"not a KKT point at the end (residual "* ]] &&
    [[ $err == *"not proven optimal"* ]]
check "optimize MMA on the compound problem: exit 8, not a KKT point" $? "$rc \"${out:0:300}\"" "8, feasible, not a KKT point"

# The tuned spec of an optimal result: a header comment with the figures.
run optimize "$SRC/problems/kaman1968/tune-case04.yaml" --out "$TMP/atomic/tuned.yaml"
h=$(sed -n 1,3p "$TMP/atomic/tuned.yaml")
left=$(find "$TMP/atomic" -name '.*' -type f | wc -l | tr -d ' ')
[ "$rc" = 0 ] && [[ $h == "# isotune "*" optimize: status optimal, algorithm nlopt:LD_SLSQP"* ]] &&
    [[ $h == *"objective "*"max violation "*" evaluations, "*" s"* ]] && [[ $h == *"reason: "* ]] && [ "$left" = 0 ]
check "tuned spec: status, algorithm and figures in its header; no temporary file" $? "$rc \"$h\", $left left" \
    "0, \"# isotune VERSION optimize: status optimal, algorithm ...\" + figures"
[[ $h == *"isotune $("$BIN" version | sed 's/^isotune //') optimize"* ]]
check "tuned spec header: the isotune version" $? "\"$(head -n 1 "$TMP/atomic/tuned.yaml")\"" "the version"
run check "$TMP/atomic/tuned.yaml"
check "tuned spec with its header passes check" "$rc" "$rc (stderr: $err)" 0

# ------------------------------------------------------------------------
# check refuses what optimize refuses, with the same exit code

NOBARS="$SRC/tests/data/cli/no_bars_stroke.yaml"
run check "$NOBARS"
crc=$rc
cerr=$err
run optimize "$NOBARS"
[ "$crc" = 2 ] && [ "$rc" = "$crc" ] && [[ $cerr == *"bars"* ]]
check "check and optimize refuse a stroke constraint without bars alike" $? "check $crc ($cerr), optimize $rc ($err)" "2 from both, a message on bars"
run check "$SRC/problems/kaman1968/tune-case04.yaml"
[ "$rc" = 0 ] && [[ $out == *"design problem: 4 variables"* ]]
check "check on a design spec: sets the problem up" $? "$rc \"$out\"" "0 and \"design problem: 4 variables\""

# ------------------------------------------------------------------------
# isotune pareto (issue 8): the Table IX front, -j 1 vs -j 2, the points'
# specs re-solve, CSV, an infeasible point, bad command lines

T9="$SRC/problems/kaman1968/pareto-case06-table9.yaml"
FREE="$SRC/problems/kaman1968/pareto-case06-free.yaml"
run pareto "$T9"
[ "$rc" = 0 ] && [[ $out == *"replaces the spec's constraint \"static_deflection <= 0.1 in\""* ]] &&
    [[ $out == *"hypervolume"* ]] && [[ $out == *"knee: point"* ]] && [ -z "$err" ]
check "pareto text: exit 0, the replaced constraint named, hypervolume and knee; stderr quiet off a terminal" $? \
    "$rc \"$out\" (stderr \"$err\")" "0, the replaced constraint, hypervolume, knee, empty stderr"
"$BIN" pareto "$T9" --json --out "$TMP/pareto-t9" >"$TMP/t9.json" 2>"$TMP/err"
rc=$?
check "pareto --json --out: exit 0" "$rc" "$rc ($(cat "$TMP/err"))" 0
left=$(find "$TMP/pareto-t9" -name '.*' ! -name .pareto-done ! -path '*/.pareto-done/chain-*.txt' | wc -l | tr -d ' ')
check "pareto --out: no work directory or temporary file left (only .pareto-done's chains)" "$left" "$left left" 0
if [ $have_python = 1 ]; then
    msg=$(py '
lb = 4.4482216152605
want = [(0.050, 91.602), (0.075, 61.077), (0.100, 45.800), (0.125, 36.640)]
for k in ("objectives", "reference_point", "hypervolume", "knee", "replaced_constraint", "points"):
    if k not in d: print("no key %s" % k)
rc = d["replaced_constraint"]
if not rc or "static_deflection" not in rc["name"] or abs(rc["limit_m"] - 0.00254) > 1e-15:
    print("replaced_constraint %r" % (rc,))
pts = d["points"]
if len(pts) != 4: print("%d points" % len(pts))
c = pts[0]["isolator_weight_n"] * pts[0]["static_deflection_m"]
for p, (din, wlb) in zip(pts, want):
    for k in ("status", "limit_m", "on_front", "duplicate", "isolator_weight_n", "static_deflection_m", "design", "spec"):
        if k not in p: print("point %d: no key %s" % (p["index"], k))
    if p["status"] != "optimal" or not p["on_front"] or p["duplicate"]: print("point %r" % p)
    if abs(p["limit_m"] - din * 0.0254) > 1e-15: print("limit %r" % p["limit_m"])
    w = p["isolator_weight_n"] / lb
    if abs(w - wlb) > 0.001 * wlb: print("Table IX at %.3f in: %.4f lb vs %.3f lb" % (din, w, wlb))
    if abs(p["isolator_weight_n"] * p["static_deflection_m"] / c - 1) > 1e-6: print("W delta not constant at %r" % din)
    if set(p["design"]) != {"K_n_per_m", "Kx_n_per_m", "z_m"}: print("design keys %r" % sorted(p["design"]))
' "$TMP/t9.json")
    [ -z "$msg" ]
    check "pareto --json: keys, Table IX weights within 0.1 %, W delta constant, design keys with units" $? "$msg" "no complaint"
    # Every point's tuned spec re-solves to the point's values (1e-9).
    nres=0
    for i in 0 1 2 3; do
        spec=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["points"][int(sys.argv[2])]["spec"])' "$TMP/t9.json" $i)
        "$BIN" solve "$spec" --json >"$TMP/solve$i.json" 2>"$TMP/err" || bad "pareto point $i: solve $spec failed: $(cat "$TMP/err")"
        msg=$(python3 - "$TMP/t9.json" "$TMP/solve$i.json" $i <<'EOF2'
import json, sys
p = json.load(open(sys.argv[1]))["points"][int(sys.argv[3])]
s = json.load(open(sys.argv[2]))
for k in ("isolator_weight_n", "static_deflection_m"):
    if abs(s[k] / p[k] - 1) > 1e-9: print("%s: solve %.17g vs pareto %.17g" % (k, s[k], p[k]))
EOF2
)
        [ -z "$msg" ] && nres=$((nres + 1)) || bad "pareto point $i re-solves: $msg"
    done
    check "pareto: every point's spec re-solves to its weight and deflection (1e-9)" $((4 - nres)) "$nres of 4" "4 of 4"
else
    echo "SKIP: python3 not found; pareto JSON not checked"
fi
# Resume (--out DIR): a rerun reads the finished chains from DIR/.pareto-done
# and prints the same bytes; a missing or damaged chain runs again; other
# settings (--points) or another spec resume nothing.
PR="$TMP/pareto-resume"
"$BIN" pareto "$FREE" --points 7 --chain 2 --out "$PR" >"$TMP/pr1.txt" 2>"$TMP/err1"
r1=$?
nk=$(ls "$PR/.pareto-done" 2>/dev/null | grep -c '^chain-[0-9]*\.txt$')
"$BIN" pareto "$FREE" --points 7 --chain 2 --out "$PR" >"$TMP/pr2.txt" 2>"$TMP/err2"
r2=$?
[ "$r1" = 0 ] && [ "$r2" = 0 ] && [ "$nk" = 4 ] && cmp -s "$TMP/pr1.txt" "$TMP/pr2.txt" &&
    grep -q "resumed 4 of 4 chains" "$TMP/err2" && ! grep -q resumed "$TMP/err1"
check "pareto --out: 4 chains kept; a rerun resumes 4 of 4, same bytes" $? \
    "exit $r1/$r2, $nk kept, $(cat "$TMP/err2")" "0/0, 4, resumed 4 of 4"
rm "$PR/.pareto-done/chain-0002.txt"
printf 'isotune-pareto-done 1 0123456789abcdef\n' >"$PR/.pareto-done/chain-0001.txt" # another run's key
"$BIN" pareto "$FREE" --points 7 --chain 2 --out "$PR" >"$TMP/pr3.txt" 2>"$TMP/err3"
r3=$?
head -c 300 "$PR/.pareto-done/chain-0000.txt" | sed 's/0x1/0x2/' >"$TMP/trunc" && mv "$TMP/trunc" "$PR/.pareto-done/chain-0000.txt"
"$BIN" pareto "$FREE" --points 7 --chain 2 --out "$PR" >"$TMP/pr4.txt" 2>"$TMP/err4"
r4=$?
[ "$r3" = 0 ] && [ "$r4" = 0 ] && cmp -s "$TMP/pr1.txt" "$TMP/pr3.txt" && cmp -s "$TMP/pr1.txt" "$TMP/pr4.txt" &&
    grep -q "resumed 2 of 4 chains" "$TMP/err3" && grep -q "resumed 3 of 4 chains" "$TMP/err4"
check "pareto resume: a missing chain and one of another run run again (2 of 4), a damaged one too (3 of 4); same bytes" $? \
    "exit $r3/$r4, $(cat "$TMP/err3") / $(cat "$TMP/err4")" "0/0, resumed 2 of 4 / 3 of 4"
# A kept chain with today's key but an interrupted point (outcome 4) or one
# that did not run: keep_chain writes neither, so it runs again, and the rerun
# is complete (it read the interrupted point first and exited 130, status
# interrupted, with every chain run).
"$BIN" pareto "$FREE" --points 7 --chain 2 --out "$PR" >/dev/null 2>&1
sed 's/^3 1 0 /3 1 4 /' "$PR/.pareto-done/chain-0001.txt" >"$TMP/c1" && mv "$TMP/c1" "$PR/.pareto-done/chain-0001.txt"
sed 's/^5 1 0 /5 0 0 /' "$PR/.pareto-done/chain-0002.txt" >"$TMP/c2" && mv "$TMP/c2" "$PR/.pareto-done/chain-0002.txt"
"$BIN" pareto "$FREE" --points 7 --chain 2 --out "$PR" >"$TMP/pr6.txt" 2>"$TMP/err6"
r6=$?
[ "$r6" = 0 ] && cmp -s "$TMP/pr1.txt" "$TMP/pr6.txt" && grep -q "resumed 2 of 4 chains" "$TMP/err6"
check "pareto resume: a kept chain with an interrupted or unrun point runs again; complete, same bytes" $? \
    "exit $r6, $(cat "$TMP/err6")" "0, resumed 2 of 4"
# The spec edited while the run computes (here: during the anchors, under
# gdb): the key was hashed from the file after the anchors, i.e. from the
# edited bytes, so a rerun of the edited spec resumed the chains computed
# from the old one. Now the run keeps nothing and the rerun resumes nothing.
if command -v gdb >/dev/null 2>&1; then
    cp "$FREE" "$TMP/edit.yaml"
    rm -rf "$TMP/pr-edit"
    gdb -q -batch -ex 'break iso_pareto_anchors' \
        -ex "run pareto $TMP/edit.yaml --points 7 --chain 2 --out $TMP/pr-edit >/dev/null 2>&1" \
        -ex "shell sed -i 's/directions: \\[pitch, x\\], min: 1.0/directions: [pitch, x], min: 0.5/' $TMP/edit.yaml" \
        -ex continue "$BIN" >/dev/null 2>&1
    "$BIN" pareto "$TMP/edit.yaml" --points 7 --chain 2 --out "$TMP/pr-edit" >/dev/null 2>"$TMP/err7"
    r7=$?
    [ "$r7" = 0 ] && grep -q 'min: 0.5' "$TMP/edit.yaml" && ! grep -q resumed "$TMP/err7"
    check "pareto resume: a spec edited during the run resumes nothing" $? "exit $r7, $(cat "$TMP/err7")" "0, no resume"
else
    echo "SKIP: gdb not found; pareto resume after an edit during the run not checked"
fi
"$BIN" pareto "$FREE" --points 9 --chain 2 --out "$PR" >/dev/null 2>"$TMP/err5"
r5=$?
[ "$r5" = 0 ] && ! grep -q resumed "$TMP/err5"
check "pareto resume: other settings (--points 9) resume nothing" $? "exit $r5, $(cat "$TMP/err5")" "0, no resume"
# A rerun into the same DIR with fewer points: the 9-point run's
# point-007.yaml and point-008.yaml stayed beside the 7-point run's specs and
# read as its tuned specs ("point 8 of 9" in a 7-point sweep's DIR).
ls "$PR"/point-008.yaml >/dev/null 2>&1 && n9=ok || n9=missing
"$BIN" pareto "$FREE" --points 7 --chain 2 --out "$PR" >/dev/null 2>"$TMP/err8"
r8=$?
left=$(ls "$PR" | grep -c '^point-[0-9]*\.yaml$')
[ "$r8" = 0 ] && [ "$n9" = ok ] && [ "$left" = 7 ] && [ ! -e "$PR/point-007.yaml" ] &&
    grep -q 'point 6 of 7' "$PR/point-006.yaml"
check "pareto --out: a rerun with fewer points (9, then 7) leaves only its own 7 point specs" $? \
    "exit $r8, 9-point spec $n9, $left point specs left" "0, ok, 7"
# -j 1 and -j 2: byte-identical JSON (11 points in chains of 3).
"$BIN" pareto "$FREE" --points 11 --chain 3 --json -j 1 >"$TMP/j1.json" 2>"$TMP/err1"
r1=$?
"$BIN" pareto "$FREE" --points 11 --chain 3 --json -j 2 >"$TMP/j2.json" 2>"$TMP/err2"
r2=$?
[ "$r1" = 0 ] && [ "$r2" = 0 ] && cmp -s "$TMP/j1.json" "$TMP/j2.json" && [ -s "$TMP/j1.json" ]
check "pareto -j 1 and -j 2: byte-identical JSON" $? "exit $r1/$r2, $(cmp "$TMP/j1.json" "$TMP/j2.json" 2>&1)" "0/0, identical"
# The free-R/r front dominates Table IX (lighter at each deflection).
if [ $have_python = 1 ]; then
    run pareto "$FREE" --json
    printf '%s\n' "$out" >"$TMP/free.json"
    msg=$(py '
lb = 4.4482216152605
for p, (din, wlb) in zip(d["points"], [(0.050, 91.602), (0.075, 61.077), (0.100, 45.800), (0.125, 36.640)]):
    if not (p["static_deflection_m"] <= din * 0.0254 * (1 + 1e-6) and p["isolator_weight_n"] / lb < wlb):
        print("free R/r at %.3f in: %.4f lb, %.6f in" % (din, p["isolator_weight_n"] / lb, p["static_deflection_m"] / 0.0254))
' "$TMP/free.json")
    [ "$rc" = 0 ] && [ -z "$msg" ]
    check "pareto: the free-R/r front dominates the Table IX points" $? "$rc $msg" "0, no complaint"
fi
# CSV: one row per point, units in the column names.
run pareto "$T9" --csv
hdr=$(printf '%s\n' "$out" | head -n 1)
rows=$(printf '%s\n' "$out" | wc -l | tr -d ' ')
[ "$rc" = 0 ] && [ "$rows" = 5 ] &&
    [[ $hdr == "index,status,limit_m,on_front,duplicate,isolator_weight_n,static_deflection_m,slope_n_per_m,K_n_per_m,Kx_n_per_m,z_m,spec" ]]
check "pareto --csv: a header with units and one row per point" $? "$rc, $rows lines, \"$hdr\"" "0, 5 lines"
# A limit no design reaches: that point is infeasible, the sweep goes on, exit 0.
run pareto "$T9" --range "0.004 in:0.104 in" --points 6 --csv
st=$(printf '%s\n' "$out" | sed 1d | cut -d, -f2 | tr '\n' ' ')
[ "$rc" = 0 ] && [ "$st" = "infeasible optimal optimal optimal optimal optimal " ]
check "pareto: an infeasible point is reported and the sweep goes on (exit 0)" $? "$rc \"$st\"" "0 \"infeasible optimal x5\""
# Bare --range numbers are in the spec's units (ft for an imperial length).
run pareto "$T9" --range "0.0041666666666666666:0.0083333333333333333" --points 2 --csv
lim=$(printf '%s\n' "$out" | sed 1d | cut -d, -f3 | tr '\n' ' ')
[ "$rc" = 0 ] && [ "$lim" = "0.00127 0.00254 " ]
check "pareto --range: bare numbers in the spec's units (ft)" $? "$rc \"$lim\"" "0 \"0.00127 0.00254 \""
# The deflection front with weight swept (A not a spec term).
run pareto "$T9" --objectives static_deflection,isolator_weight --points 3 --csv
[ "$rc" = 0 ] && [[ $(printf '%s\n' "$out" | head -n 1) == "index,status,limit_n,"* ]]
check "pareto --objectives static_deflection,isolator_weight: limits in N" $? "$rc \"$(printf '%s\n' "$out" | head -n 1)\"" "0, limit_n"
# A second constraint on B is not the sweep's: it stays in force, the front
# ends at it (the anchors' range tops at 0.05 in), and the report says so.
sed 's|  - {quantity: static_deflection, max: "0.10 in"}|&\n  - {quantity: static_deflection, max: "0.05 in"}|' \
    "$SRC/problems/kaman1968/tune-case01.yaml" >"$TMP/two-deflection.yaml"
run pareto "$TMP/two-deflection.yaml" --points 2 --json
if [ $have_python -eq 1 ]; then
    printf '%s\n' "$out" >"$TMP/two.json"
    msg=$(py '
if d.get("kept_constraints") != ["static_deflection <= 0.05 in"]: print("kept", d.get("kept_constraints")); sys.exit(1)
if d["replaced_constraint"]["name"] != "static_deflection <= 0.1 in": print("replaced", d["replaced_constraint"]); sys.exit(1)
top = max(p["limit_m"] for p in d["points"])
if abs(top - 0.05 * 0.0254) > 1e-9: print("top limit", top); sys.exit(1)
' "$TMP/two.json")
    check "pareto: a second constraint on B is kept, named, and ends the front at 0.05 in" $? "$rc \"$msg\"" "0 \"\""
fi
run pareto "$TMP/two-deflection.yaml" --points 2
[ "$rc" = 0 ] && [[ $out == *'another constraint on static_deflection stays in force, and the front stops where it binds: "static_deflection <= 0.05 in"'* ]]
check "pareto text: the kept constraint is named" $? "$rc \"${out:0:400}\"" "0, another constraint ... stays in force"
# Over operating conditions each other item on B is named once, by its worst
# (it was one name per condition, and only the first 4 of them).
sed -e 's|  - {quantity: static_deflection, max: "0.10 in", over: all}|&\n  - {quantity: static_deflection, max: "0.15 in", over: all}|' \
    -e 's|  - {quantity: static_deflection, max: "0.15 in", over: all}|&\n  - {quantity: static_deflection, max: "0.16 in", over: [fuel]}|' \
    "$SRC/problems/kaman1968/tune-case01-robust.yaml" >"$TMP/robust-kept.yaml"
run pareto "$TMP/robust-kept.yaml" --points 2 --json
if [ $have_python -eq 1 ]; then
    printf '%s\n' "$out" >"$TMP/robust-kept.json"
    msg=$(py '
want = ["static_deflection <= 0.15 in [worst of 4 conditions]", "static_deflection <= 0.16 in [fuel]"]
if d.get("kept_constraints") != want: print("kept", d.get("kept_constraints")); sys.exit(1)
if d["replaced_constraint"]["name"] != "static_deflection <= 0.1 in [worst of 4 conditions]": print("replaced", d["replaced_constraint"]); sys.exit(1)
' "$TMP/robust-kept.json")
    check "pareto over conditions: each kept item named once, by its worst" $? "$rc \"$msg\"" "0 \"\""
fi
# A bench rig has no static deflection: the message says so and names what
# the problem can limit (it said "not a constraint of this problem's form").
run pareto "$SRC/problems/iris/bo105-dual-tune.yaml"
[ "$rc" = 2 ] && [[ $err == *"a bench rig (bench:) has no such quantity; this problem can limit isolator_weight, bucket_width, tr_at_notch"* ]]
check "pareto on a bench rig: no static deflection, the limitable quantities named (exit 2)" $? "$rc ($err)" \
    "2, a bench rig has no such quantity"
# Bad command lines (1) and bad input (2).
for args in "--objectives isolator_weight" "--objectives isolator_weight,effectivity" "--range 0.1in" \
    "--range 0.2_in:0.1_in" "--points 1" "--json --csv" "-j 0"; do
    # shellcheck disable=SC2086
    run pareto "$T9" ${args//_/ }
    check "pareto $args: exit 1" $([ "$rc" = 1 ] && [ -n "$err" ]; echo $?) "$rc ($err)" 1
done
run pareto "$CASE01"
check "pareto on a spec without a design: exit 2" $([ "$rc" = 2 ]; echo $?) "$rc ($err)" 2
sed 's/    points: 4/    points: 1/' "$T9" >"$TMP/bad-study.yaml"
run pareto "$TMP/bad-study.yaml"
[ "$rc" = 2 ] && [[ $err == *"study.pareto.points"* ]]
check "pareto: a bad study.pareto section is an input error at its key" $? "$rc ($err)" "2, study.pareto.points"
run check "$T9"
check "check accepts a spec with a study section" "$rc" "$rc ($err)" 0
# With a terminal on stderr (script(1) gives one), a progress line.
if command -v script >/dev/null 2>&1; then
    prog=$(script -qc "\"$BIN\" pareto \"$T9\" --points 9 --chain 3 --csv >/dev/null" /dev/null 2>&1 | tr '\r' '\n')
    [[ $prog == *"isotune pareto: 3 of 3 chains done"* ]]
    check "pareto: a progress line on a terminal" $? "\"$prog\"" "\"isotune pareto: 3 of 3 chains done\""
else
    echo "SKIP: script(1) not found; the progress line on a terminal not checked"
fi
# isotune transient, isotune damping, solve's mechanical instability (issue 9)

CASE33="$SRC/problems/kaman1968/case33.yaml"
run transient "$CASE33" --input sin2 --duration 0.6 --load-g 3 --json
echo "$out" >"$TMP/t33.json"
if [ "$rc" = 0 ] && [ $have_python = 1 ]; then
    # Published (USAAVLABS TR 68-46, case 33, +3.0 g): steady 0.137760 in,
    # vibratory 0.002380 in; test_transient.c's tolerances: 0.2 % and 3 %.
    # The library's own figures (test_transient.c prints them): 0.137859 in,
    # 0.0024348 in, held here to 1e-6.
    msg=$(py '
IN = 0.0254
e = []
s = d["settings"]
if (s["input"], s["duration_s"], s["load_g"], s["dofs"], s["method"]) != ("sin2", 0.6, 3, "z,pitch", "modal"):
    e.append("settings %s" % s)
if not (s["dt_s"] > 0 and s["steps"] > 100): e.append("dt/steps %s" % s)
st, vb = d["steady_deflection_m"] / IN, d["vibratory_deflection_m"] / IN
if abs(st / 0.137760 - 1) > 2e-3: e.append("steady %.6f in vs published 0.137760" % st)
if abs(vb / 0.002380 - 1) > 3e-2: e.append("vibratory %.6f in vs published 0.002380" % vb)
if abs(st / 0.137859 - 1) > 1e-5: e.append("steady %.7f in vs the library 0.137859" % st)
if abs(vb / 0.0024348 - 1) > 1e-4: e.append("vibratory %.7f in vs the library 0.0024348" % vb)
if abs(d["pitch_deg"]) > 1e-9: e.append("pitch %g deg on the symmetric case" % d["pitch_deg"])
iso = d["isolators"]
if len(iso) != 12: e.append("%d isolator entries, expected 12" % len(iso))
vert = [i for i in iso if i["in_model"]]
if [i["name"] for i in vert] != ["DAVI-1 vert", "DAVI-2 vert", "DAVI-3 vert", "DAVI-4 vert"]:
    e.append("in-model isolators %s" % [i["name"] for i in vert])
for i in vert:
    if abs(i["steady_deflection_m"] - d["steady_deflection_m"]) > 1e-12 * IN: e.append("tied bars differ")
    t = i["travel_check"]
    if abs(t["gust_plus_3g_m"] - d["steady_deflection_m"]) > 1e-15: e.append("gust +3 g != the run at 3 g")
    if abs(t["gust_minus_0_5g_m"] + d["steady_deflection_m"] / 6) > 1e-15: e.append("gust -0.5 g != -1/6 of +3 g")
    if abs(t["envelope_2g_m"] - 2 * t["static_1g_m"]) > 1e-18: e.append("envelope != 2 x static")
    if t["status"] is not None or t["allowed_m"] is not None: e.append("a travel status without an allowed travel")
for i in iso:
    if abs(abs(i["excursion_m"]) - i["travel_m"]) > 0: e.append("|excursion_m| != travel_m at %s" % i["name"])
h = d["history"]
if len(h["time_s"]) != s["steps"] or len(h["isolators"]) != 4 or any(len(x["deflection_m"]) != s["steps"] for x in h["isolators"]):
    e.append("history sizes")
if abs(max(h["isolators"][0]["deflection_m"]) / IN - st) > 1e-3 * st: e.append("history peak vs steady")
if e: print("; ".join(e)); sys.exit(1)
' "$TMP/t33.json")
    check "transient case 33 +3 g JSON: published rows, library figures, travel, history" $? "$msg" "within tolerances"
else
    check "transient case 33 +3 g --json exits 0" "$rc" "$rc ($err)" 0
fi
# The plane model of bars that dwarf the bodies cannot be solved: said at the
# isolators (23:3), naming the bar; it said "rigid_mode_tol is too small" and
# "lowest elastic mode, 0 Hz", with no location.
run transient "$SRC/tests/data/bad/mass_not_pd_heavy_bar.yaml" --input sin2 --duration 0.6 --load-g 3
[ "$rc" = 3 ] && [[ $err == *"mass_not_pd_heavy_bar.yaml:23:3: isolators: transient (z/pitch DOF): 1 zero-frequency modes, expected the 2 rigid-body modes: bar \"DAVI-1 vert\" adds M (rho^2 + j) = 1.89e+18 kg"* ]]
check "transient z/pitch, j = 1e18: exit 3 at the isolators, the bar named" $? "$rc ($err)" "3, bar DAVI-1 vert named"
run transient "$SRC/tests/data/bad/spread_heavy_bar.yaml" --input sin2 --duration 0.6 --load-g 3
[ "$rc" = 3 ] && [[ $err == *"spread_heavy_bar.yaml:23:3: isolators: transient (z/pitch DOF): the model's masses and stiffnesses span too wide a range to be solved: an eigenvalue came out negative"* ]]
check "transient z/pitch, j = 1e12: exit 3 at the isolators, a negative eigenvalue said" $? "$rc ($err)" "3, came out negative"
# After a short pulse the largest swing of case 17's DAVI-1 long is the
# ringing on the other side of zero (steady +1.17e-6 m, history down to
# -1.42e-6 m): excursion_m keeps that sign, and the +3 g gust takes it.
run transient "$SRC/problems/kaman1968/case17.yaml" --input sin2 --duration 0.02 --load-g 3 --dofs all --json
if [ "$rc" = 0 ] && [ $have_python = 1 ]; then
    printf '%s\n' "$out" >"$TMP/t17.json"
    msg=$(py '
x = [i for i in d["isolators"] if i["name"] == "DAVI-1 long"][0]
lo = min([h for h in d["history"]["isolators"] if h["name"] == "DAVI-1 long"][0]["deflection_m"])
e = []
if not (x["steady_deflection_m"] > 0 and x["excursion_m"] < 0): e.append("signs %g %g" % (x["steady_deflection_m"], x["excursion_m"]))
if abs(x["excursion_m"] - lo) > 1e-3 * abs(lo): e.append("excursion %g vs history min %g" % (x["excursion_m"], lo))
if x["travel_check"]["gust_plus_3g_m"] != x["excursion_m"]: e.append("gust %g" % x["travel_check"]["gust_plus_3g_m"])
if e: print("; ".join(e)); sys.exit(1)
' "$TMP/t17.json")
    check "transient --json: excursion_m is signed (the ringing past zero), the +3 g gust takes it" $? "$msg" ""
fi
run transient "$CASE33" --input sin2 --duration 0.6 --load-g -0.5 --json
echo "$out" >"$TMP/t33m.json"
if [ "$rc" = 0 ] && [ $have_python = 1 ]; then
    msg=$(py '
IN = 0.0254
st, vb = d["steady_deflection_m"] / IN, d["vibratory_deflection_m"] / IN
e = []
if abs(st / -0.022968 - 1) > 2e-3: e.append("steady %.6f in vs published -0.022968" % st)
if abs(vb / 0.000399 - 1) > 3e-2: e.append("vibratory %.6f in vs published 0.000399" % vb)
p = json.load(open(sys.argv[1].replace("t33m", "t33")))
if abs(d["steady_deflection_m"] + p["steady_deflection_m"] / 6) > 1e-12 * abs(p["steady_deflection_m"]): e.append("not -1/6 of +3 g")
if e: print("; ".join(e)); sys.exit(1)
' "$TMP/t33m.json")
    check "transient case 33 -0.5 g JSON: published rows, linear in n" $? "$msg" "within tolerances"
else
    check "transient case 33 -0.5 g --json exits 0" "$rc" "$rc ($err)" 0
fi
# The DOF set cannot be told apart on the symmetric case 33 (docs/transient.md).
run transient "$CASE33" --input sin2 --duration 0.6 --load-g 3 --dofs all --json
echo "$out" >"$TMP/t33a.json"
if [ "$rc" = 0 ] && [ $have_python = 1 ]; then
    msg=$(py '
p = json.load(open(sys.argv[1].replace("t33a", "t33")))
e = []
if d["settings"]["dofs"] != "all" or d["ndof"] != 12: e.append("dofs %s ndof %s" % (d["settings"]["dofs"], d["ndof"]))
if abs(d["steady_deflection_m"] / p["steady_deflection_m"] - 1) > 1e-9: e.append("all vs z,pitch steady")
if e: print("; ".join(e)); sys.exit(1)
' "$TMP/t33a.json")
    check "transient --dofs all: 12 DOF, the same steady deflection as z,pitch to 1e-9" $? "$msg" "equal"
else
    check "transient --dofs all exits 0" "$rc" "$rc ($err)" 0
fi
# Newmark on the z/pitch model lags its lowest mode's phase over the run: the
# vibratory figures were 12-28 % off at the default step with nothing said.
PHYS="$SRC/tests/data/phys/inclined6.yaml"
run transient "$PHYS" --input sin2 --duration 0.3 --load-g 2
[ "$rc" = 0 ] && [[ $err == *"warning: Newmark at dt = 0.003797 s lengthens the lowest elastic mode's period (12.7 Hz) by 0.77 %, a phase lag of 28 deg"* ]] &&
    [[ $err == *"--steps-per-period 177 brings the lag under 0.36 deg"* ]]
check "transient: Newmark's phase lag on the z/pitch model is warned, with the steps that remove it" $? "$rc ($err)" \
    "0, the warning"
run transient "$PHYS" --input sin2 --duration 0.3 --load-g 2 --steps-per-period 177
# (the plane-model warning stays: inclined isolators, 103 % off at lat-1)
[ "$rc" = 0 ] && [[ $err != *"Newmark"* ]] && [[ $err == *"z,pitch (1968 plane) model is 103.2 % "*"at lat-1"* ]]
check "transient: no Newmark warning at the suggested steps per period (the plane-model one stays)" $? "$rc ($err)" \
    "0, no Newmark warning"
run transient "$PHYS" --input sin2 --duration 0.3 --load-g 2 --dofs all
[ "$rc" = 0 ] && [ -z "$err" ]
check "transient --dofs all: a step fine enough for the lowest mode, no Newmark warning" $? "$rc ($err)" "0, no warning"
run transient "$CASE33" --input ramp --duration 0.6 --load-g 1 --method newmark --steps-per-period 40 --csv
hdr=$(printf '%s\n' "$out" | head -n 1)
nrow=$(printf '%s\n' "$out" | tail -n +2 | wc -l | tr -d ' ')
ncol=$(printf '%s\n' "$out" | sed -n 2p | awk -F, '{print NF}')
[ "$rc" = 0 ] && [ "$hdr" = "time_s,pitch_deg,DAVI-1 vert_m,DAVI-2 vert_m,DAVI-3 vert_m,DAVI-4 vert_m" ] &&
    [ "$nrow" -gt 100 ] && [ "$ncol" = 6 ]
check "transient --csv: header with units, one row per step" $? "$rc \"$hdr\" $nrow rows, $ncol columns" \
    "0, time_s,pitch_deg,<name>_m x4, > 100 rows of 6"
run transient "$CASE33" --input sin2 --duration 0.6 --load-g 3
[ "$rc" = 0 ] && [[ $out == *"Steady deflection     +0.137859 in (DAVI-1 vert)"* ]] && [[ $out == *"z,pitch (the 1968 plane model)"* ]] &&
    [[ $out == *"Allowed travel        not given"* ]]
check "transient text: steady in inches, the 1968 plane model by default" $? "$rc \"${out:0:300}\"" "0, +0.137859 in, z,pitch"
[[ $out == *"Transient: 1/2 sin^2 pulse of 0.6 s at +3 g (hub load "* ]]
check "transient text: the sin^2 pulse header" $? "$(printf '%s\n' "$out" | grep '^Transient')" "Transient: 1/2 sin^2 pulse of 0.6 s at +3 g"
# The ramp's header reads as a ramp that is then held (it read "ramp (held)
# pulse of 0.6 s at +3 g").
run transient "$CASE33" --input ramp --duration 0.6 --load-g 3
hl=$(printf '%s\n' "$out" | grep '^Transient')
[ "$rc" = 0 ] && [[ $hl == "Transient: ramp of 0.6 s to +3 g, then held (hub load "* ]] && [[ $out != *"(held) pulse"* ]]
check "transient text: the ramp header reads 'ramp of 0.6 s to +3 g, then held'" $? "$rc \"$hl\"" "ramp of 0.6 s to +3 g, then held"
# Allowed travel from the spec: bottoms at 0.1 in, clear at 0.2 in.
for tv in "0.1 in:bottoms" "0.2 in:clear"; do
    sed -e '/^isotune: 1/a transient: {input: sin2, duration: "0.6 s", load_factor: 3, allowed_travel: "'"${tv%%:*}"'"}' "$CASE33" >"$TMP/t33_travel.yaml"
    run transient "$TMP/t33_travel.yaml" --json
    echo "$out" >"$TMP/t33t.json"
    want=${tv##*:}
    if [ "$rc" = 0 ] && [ $have_python = 1 ]; then
        msg=$(py '
want = "'"$want"'"
e = []
if d["travel_status"] != want: e.append("travel_status %s" % d["travel_status"])
for i in d["isolators"]:
    if not i["in_model"]: continue
    t = i["travel_check"]
    if t["status"] != want: e.append("%s: %s" % (i["name"], t["status"]))
    if abs(t["margin_m"] - (t["allowed_m"] - t["required_m"])) > 1e-15: e.append("margin")
    if (t["margin_m"] < 0) != (want == "bottoms"): e.append("margin sign %g" % t["margin_m"])
if e: print("; ".join(e)); sys.exit(1)
' "$TMP/t33t.json")
        check "transient: spec transient section, allowed travel ${tv%%:*}: $want" $? "$msg" "$want"
    else
        check "transient with a transient: section exits 0" "$rc" "$rc ($err)" 0
    fi
done
run transient "$TMP/t33_travel.yaml"
[ "$rc" = 0 ] && [[ $out == *"clear (margin +"* ]]
check "transient text: clear with its margin" $? "$rc \"${out:0:200}\"" "clear (margin +..."
sed -e '/^isotune: 1/a transient: {duration: "0.6 s", allowed_travel: -1}' "$CASE33" >"$TMP/t33_bad.yaml"
run transient "$TMP/t33_bad.yaml" --load-g 3
[ "$rc" = 2 ] && [[ $err == *"transient.allowed_travel"* ]]
check "transient: a negative allowed travel is refused at its key (exit 2)" $? "$rc ($err)" "2, transient.allowed_travel"
# Bad command lines: exit 1.
for args in "--input square --duration 0.6 --load-g 3" "--input sin2 --duration 0 --load-g 3" \
    "--input sin2 --duration 0.6 --load-g 0" "--input sin2 --duration 0.6" \
    "--input sin2 --duration 0.6 --load-g 3 --dofs xy" "--input sin2 --duration 0.6 --load-g 3 --json --csv" \
    "--input sin2 --duration 0.6 --load-g 3 --steps-per-period 1" "--input sin2 --duration 0.6 --load-g 3 --bogus"; do
    # shellcheck disable=SC2086
    run transient "$CASE33" $args
    [ "$rc" = 1 ] && [ -n "$err" ]
    check "transient $args: exit 1 with a message" $? "$rc ($err)" 1
done
run transient "$SRC/problems/iris/bo105-bench.yaml" --input sin2 --duration 0.6 --load-g 3
[ "$rc" = 2 ] && [[ $err == *"bench rig"*"aircraft spec"* ]]
check "transient on a bench spec: exit 2 (input: the spec is not an aircraft), says it needs an aircraft" $? "$rc ($err)" "2, bench rig ... aircraft spec"
run transient "$SRC/tests/data/cli/mechanism_bar.yaml" --input sin2 --duration 0.6 --load-g 3 --dofs all
[ "$rc" = 3 ]
check "transient on a model with a mechanism: exit 3" $? "$rc ($err)" 3
# Two vertical springs on one line beside the lower cg: nothing holds the
# lower body's weight in static equilibrium (it would roll), so the 0-2 g
# envelope has no value. The check goes on with the gusts alone: 0.30 in at
# +3 g against 0.2 in allowed bottoms (the check used to vanish, exit 0 and
# no word of it).
awk '/^isolators:/{exit} {print}' "$SRC/problems/kaman1968/case01.yaml" >"$TMP/line.yaml"
cat >>"$TMP/line.yaml" <<'EOF2'
isolators:
  - {type: spring, name: S, dir: z, relative_to: upper_cg, at: [[-1, 1, -1], [1, 1, -1]], K: "95996.375 lbf/ft"}
transient: {allowed_travel: "0.2 in"}
EOF2
run transient "$TMP/line.yaml" --input sin2 --duration 0.6 --load-g 3
[ "$rc" = 0 ] && [[ $out == *"NO STATIC SHARE for 2 isolators"* ]] && [[ $out == *"0.300688+  BOTTOMS"* ]]
check "transient: no static equilibrium: the gusts alone, bottoms, said" $? "$rc \"${out: -600}\"" "0, NO STATIC SHARE, BOTTOMS"
if [ $have_python -eq 1 ]; then
    run transient "$TMP/line.yaml" --input sin2 --duration 0.6 --load-g 3 --json
    printf '%s\n' "$out" >"$TMP/line.json"
    msg=$(py '
t = d["isolators"][0]["travel_check"]
if d["travel_static_unknown"] != 2 or d["travel_status"] != "bottoms": print("top", d["travel_static_unknown"], d["travel_status"]); sys.exit(1)
if t["static_1g_m"] is not None or t["envelope_2g_m"] is not None or t["static_known"] or t["status"] != "bottoms": print("check", t); sys.exit(1)
if abs(t["required_m"] - t["gust_plus_3g_m"]) > 1e-15: print("required", t); sys.exit(1)
' "$TMP/line.json")
    check "transient --json: no static share: nulls, the gusts alone, bottoms" $? "$rc \"$msg\"" "0 \"\""
fi
# dir: -z reads as [0, 0, -1] (it was refused): the two specs solve alike.
sed 's/^    dir: z$/    dir: -z/' "$SRC/problems/iris/yuh61a.yaml" >"$TMP/yuh-mz.yaml"
sed 's/^    dir: z$/    dir: [0, 0, -1]/' "$SRC/problems/iris/yuh61a.yaml" >"$TMP/yuh-v.yaml"
run solve "$TMP/yuh-mz.yaml" --json
o1=$out r1=$rc
run solve "$TMP/yuh-v.yaml" --json
[ "$r1" = 0 ] && [ "$rc" = 0 ] && [ "$o1" = "$out" ] && grep -q "dir: -z$" "$TMP/yuh-mz.yaml"
check "dir: -z is [0, 0, -1]" $? "$r1 $rc" "0 0, the same report"
run transient --help
[ "$rc" = 0 ] && [[ $out == *"usage: isotune transient SPEC --input sin2|ramp"* ]] && [[ $out == *"--dofs z,pitch (the 1968 plane model)"* ]]
check "transient --help" $? "$rc \"${out:0:200}\"" "0, usage"

# Mechanical instability in solve (Table XXIII, case 1: in-plane 1.745, center 1.945).
run solve --json "$CASE01"
echo "$out" >"$TMP/mi.json"
if [ "$rc" = 0 ] && [ $have_python = 1 ]; then
    msg=$(py '
m = d["mechanical_instability"]
e = []
if abs(m["inplane_hub_frequency_per_rev"] / 1.745 - 1) > 0.03: e.append("in-plane %s" % m["inplane_hub_frequency_per_rev"])
if abs(m["center_per_rev"] - 1.945) > 0.03 * 1.745: e.append("center %s" % m["center_per_rev"])
if m["lag_frequency_per_rev"] != 0.2 or not m["lag_frequency_source"].startswith("default"): e.append("lag %s" % m)
if abs(m["margin"] - (m["center_per_rev"] - 1)) > 1e-15: e.append("margin %s" % m["margin"])
if e: print("; ".join(e)); sys.exit(1)
' "$TMP/mi.json")
    check "solve --json: mechanical_instability (case 1, Table XXIII within 3 %)" $? "$msg" "in-plane 1.745, center 1.945"
fi
run solve "$CASE01"
[ "$rc" = 0 ] && [[ $out == *"Mechanical instability  center at 1.9359 x operating rpm"* ]]
check "solve text: the mechanical instability line" $? "$rc \"$(printf '%s\n' "$out" | grep -A1 Mechanical)\"" "center at 1.9359"
# A center under the bottom of the range is not one inside it: case 1 at
# 1000 rpm has its center at 0.917/rev, under 950-1050 rpm (below) and
# inside 900-1050 rpm.
sed 's/^rotor:.*/rotor: {blades: 2, speed: "1000 rpm", speed_range: ["950 rpm", "1050 rpm"]}/' "$CASE01" >"$TMP/mi_below.yaml"
sed 's/^rotor:.*/rotor: {blades: 2, speed: "1000 rpm", speed_range: ["900 rpm", "1050 rpm"]}/' "$CASE01" >"$TMP/mi_inside.yaml"
run solve "$TMP/mi_below.yaml"
[ "$rc" = 0 ] && [[ $out == *"BELOW THE RANGE (crossed on run-up and shut-down)"* ]] && [[ $out != *"INSIDE THE RANGE"* ]]
check "solve text: a center under the range reads BELOW THE RANGE" $? "$rc \"$(printf '%s\n' "$out" | grep -A1 Mechanical)\"" "BELOW THE RANGE"
run solve --json "$TMP/mi_below.yaml"
[ "$rc" = 0 ] && [[ $out == *'"center_position": "below"'* ]] && [[ $out == *'"operating_bottom_per_rev": 0.95'* ]]
check "solve --json: center_position below, operating_bottom_per_rev" $? "$rc $(printf '%s\n' "$out" | grep -E 'center_position|operating_bottom')" "below, 0.95"
run solve "$TMP/mi_inside.yaml"
[ "$rc" = 0 ] && [[ $out == *"INSIDE THE RANGE"* ]] && [[ $out != *"BELOW THE RANGE"* ]]
check "solve text: a center inside the range reads INSIDE THE RANGE" $? "$rc \"$(printf '%s\n' "$out" | grep -A1 Mechanical)\"" "INSIDE THE RANGE"

# isotune damping: the Figure 29 family on the exactly tuned case 11.
CASE11="$SRC/problems/kaman1968/case11.yaml"
run damping "$CASE11" --eta 0,0.001,0.01,0.05,0.1 --json
echo "$out" >"$TMP/damp.json"
if [ "$rc" = 0 ] && [ $have_python = 1 ]; then
    msg=$(py '
p = d["points"]
e = []
if [x["loss_factor"] for x in p] != [0, 0.001, 0.01, 0.05, 0.1]: e.append("values")
if p[0]["effectivity_at_frequency"] != 1e12 or p[0]["notch"] is not True or p[1]["notch"] is not False: e.append("undamped tuned bar: E at N/rev %s, notch %s, expected the cap 1e12, notch true (null is only: not excited)" % (p[0]["effectivity_at_frequency"], p[0]["notch"]))
if abs(d["settings"]["effectivity_frequency_hz"] - 7 * 177 / 60) > 1e-9: e.append("effectivity_frequency_hz %s, expected N/rev 20.65" % d["settings"]["effectivity_frequency_hz"])
E = [x["effectivity_at_frequency"] for x in p[1:]]
if any(b >= a for a, b in zip(E, E[1:])): e.append("E at N/rev not falling with damping: %s" % E)
if abs(E[0] * 0.001 / (E[1] * 0.01) - 1) > 0.01: e.append("E not ~ 1/eta: %s" % E)
m = [x["min_effectivity"] for x in p]
if any(b <= a for a, b in zip(m, m[1:])): e.append("resonance minimum not rising with damping: %s" % m)
if not all(x["resonance_peaks"] and x["resonance_peaks"][0]["effectivity"] < 1 for x in p): e.append("peaks")
if d["settings"]["direction"] != "z" or d["settings"]["damping"] != "loss_factor": e.append("settings")
if e: print("; ".join(e)); sys.exit(1)
' "$TMP/damp.json")
    check "damping --json: notch depth falls with eta (~1/eta), infinite undamped, peaks flatten" $? "$msg" "monotone"
else
    check "damping --json exits 0" "$rc" "$rc ($err)" 0
fi
run damping "$CASE01" --c 0,10,100 --csv --points 200
hdr=$(printf '%s\n' "$out" | head -n 1)
nrow=$(printf '%s\n' "$out" | tail -n +2 | wc -l | tr -d ' ')
[ "$rc" = 0 ] && [[ $hdr == "c_n_s_per_m,effectivity_at_frequency,min_effectivity,min_hz,peak1_hz,peak1_effectivity"* ]] && [ "$nrow" = 3 ]
check "damping --csv: header with units, one row per value" $? "$rc \"$hdr\" $nrow rows" "0, c_n_s_per_m,..., 3 rows"
# --c is read in the unit the table shows: a spec whose own C is in
# lbf*s/in takes --c 10 as 10 lbf*s/in (1751.268 N s/m: 4.4482216152605 N
# / 0.0254 m/s), shows 10 in its table, and 1751.268 in the CSV's SI column.
# (It was read in lb s/ft and shown in lbf*s/in: 0.8333 in the table.)
sed 's|^    rho: -8$|    rho: -8\n    C: "30 lbf*s/in"|' "$CASE01" >"$TMP/damp_c.yaml"
run damping "$TMP/damp_c.yaml" --c 10 --csv --points 50
c_si=$(printf '%s\n' "$out" | sed -n 2p | cut -d, -f1)
run damping "$TMP/damp_c.yaml" --c 10 --points 50
row=$(printf '%s\n' "$out" | grep -E '^ +10 ')
awk -v c="$c_si" 'BEGIN { exit !(c > 1751.2683 && c < 1751.2684) }' && [ -n "$row" ] && [[ $out == *"viscous C (lbf*s/in)"* ]]
check "damping --c: in the spec's own C unit (lbf*s/in), shown as typed" $? "C = $c_si N s/m, row '$row'" "1751.268 N s/m, a row for 10"
run damping "$CASE01" --eta 0,0.05
[ "$rc" = 0 ] && [[ $out == *"Damping trade, direction z"* ]] && [[ $out == *"resonance peaks"* ]]
check "damping text" $? "$rc \"${out:0:200}\"" "0, a table"
for args in "" "--eta 0,-1" "--eta a" "--eta 0 --c 1" "--eta 0 --from 5" "--eta 0 --from 5 --to 1" "--eta 0 --points 1" "--eta 0 --direction up"; do
    # shellcheck disable=SC2086
    run damping "$CASE01" $args
    [ "$rc" = 1 ] && [ -n "$err" ]
    check "damping $args: exit 1 with a message" $? "$rc ($err)" 1
done
# A bench rig given to a command that needs an aircraft is an input error
# (2, final in a batch), not a bad command line (1, which a batch retries).
run damping "$SRC/problems/iris/bo105-bench.yaml" --eta 0
[ "$rc" = 2 ] && [[ $err == *"bench rig"* ]]
check "damping on a bench spec: exit 2" $? "$rc ($err)" 2
for cmd in modes sweep resonance; do
    run $cmd "$SRC/problems/iris/bo105-bench.yaml"
    [ "$rc" = 2 ] && [[ $err == *"is a bench rig"* ]]
    check "$cmd on a bench spec: exit 2, says it is a bench rig" $? "$rc ($err)" 2
done
# The figure is E at N/rev (or --at F), named so: case 11 with its bars
# tuned to 15 Hz (N/rev 20.65 Hz) has its notch at 15 Hz, not at N/rev. The
# column read "E at notch" and gave E at N/rev (2.2063 at eta 0.01); now it
# reads "E at N/rev", and --at 15 gives the notch depth (56.41, infinite at
# eta 0). Both must be sweep's E_z at that frequency for the spec with the
# same eta on its bars.
sed 's|tune: N/rev .*|tune: "15 Hz"|' "$CASE11" >"$TMP/damp_off.yaml"
sed 's|^    j: 8.333$|    j: 8.333\n    eta: 0.01|' "$TMP/damp_off.yaml" >"$TMP/damp_off_eta.yaml"
run sweep "$TMP/damp_off_eta.yaml" --from 15 --to N/rev --points 2 --linear
sw15=$(printf '%s\n' "$out" | sed -n 2p | cut -d, -f4)
swn=$(printf '%s\n' "$out" | sed -n 3p | cut -d, -f4)
run damping "$TMP/damp_off.yaml" --eta 0,0.01 --points 50
txt=$out
run damping "$TMP/damp_off.yaml" --eta 0.01 --points 50 --csv
dn=$(printf '%s\n' "$out" | sed -n 2p | cut -d, -f2)
run damping "$TMP/damp_off.yaml" --eta 0,0.01 --points 50 --csv --at "15 Hz"
d0=$(printf '%s\n' "$out" | sed -n 2p | cut -d, -f2)
d15=$(printf '%s\n' "$out" | sed -n 3p | cut -d, -f2)
run damping "$TMP/damp_off.yaml" --eta 0,0.01 --points 50 --at "15 Hz"
[ -n "$sw15" ] && [ "$dn" = "$swn" ] && [ "$d15" = "$sw15" ] && [ "$d0" = inf ] &&
    [[ $txt == *"E at N/rev"* ]] && [[ $txt == *"E at 20.65 Hz (N/rev)"* ]] && [[ $txt != *"E at notch"* ]] &&
    [[ $out == *"E at 15 Hz"* ]] && printf '%s\n' "$out" | grep -qE '^ +0 +notch '
check "damping: E at N/rev (or --at F) is sweep's E_z there, and the column says which" $? \
    "N/rev: damping $dn sweep $swn; 15 Hz: damping $d15 sweep $sw15, eta 0 $d0; text '${txt:0:300}'" \
    "equal, inf at eta 0, 'E at N/rev' / 'E at 15 Hz'"
run damping "$CASE01" --eta 0 --at 5x
[ "$rc" = 1 ] && [[ $err == *"--at expects"* ]]
check "damping --at 5x: exit 1 with a message" $? "$rc ($err)" 1
run damping --help
[ "$rc" = 0 ] && [[ $out == *"usage: isotune damping SPEC --eta LIST | --c LIST"* ]]
check "damping --help" $? "$rc" 0

# Option values attached, as getopt allows: "--points=500", "-j2", "-oFILE"
# give what the separated forms give; a flag takes no value, and an unknown
# name with one is still unknown.
"$BIN" sweep "$CASE01" --from 1 --to 100 --points 5000 -j 2 -o "$TMP/sep.csv" 2>/dev/null
"$BIN" sweep "$CASE01" --from=1 --to=100 --points=5000 -j2 -o"$TMP/att.csv" 2>/dev/null
cmp -s "$TMP/sep.csv" "$TMP/att.csv"
check "sweep --from=1 --to=100 --points=5000 -j2 -oFILE = the separated options" $? \
    "$(cmp "$TMP/sep.csv" "$TMP/att.csv" 2>&1 | head -c 120)" identical
for args in "--csv=1" "--pointsx=3" "-x3" "--points=" "-j0"; do
    # shellcheck disable=SC2086
    run sweep "$CASE01" $args
    [ "$rc" = 1 ] && [ -n "$err" ]
    check "sweep $args: exit 1 with a message" $? "$rc ($err)" "1"
done
run sweep "$CASE01" --points=10 --points 20
[ "$rc" = 1 ] && [[ $err == *"given twice"* ]]
check "sweep --points=10 --points 20: given twice" $? "$rc ($err)" "1, given twice"

# ------------------------------------------------------------------------
# resonance (docs/resonance.md): the ground-resonance example on its gear:
# stable over the default sweep (exit 0), with the JSON keys; --to 2.5 finds
# the band of the undamped isolator modes (from 1.73 x operating, bisected);
# a weak lag damper (20 lbf ft s/rad) is unstable at the operating speed:
# exit 11 with the report written; a spec without rotor.blade exits 2.
GR="$SRC/examples/ground-resonance.yaml"
run resonance "$GR"
[ "$rc" = 0 ] && [[ $out == *"Ground resonance"* ]] && [[ $out == *"none in the sweep"* ]]
check "resonance example: exit 0, stable, no range in the default sweep" $? "$rc ($err)" "0"
run resonance "$GR" --to 2.5 --points 121 --json
if [ "$rc" = 0 ] && [ $have_python = 1 ]; then
    printf '%s\n' "$out" >"$TMP/gr.json"
    msg=$(py '
need = ["isotune_version", "name", "analysis", "settings", "rotor", "landing_gear_points",
        "unstable_ranges", "ranges_truncated", "operating", "points"]
e = [k for k in need if k not in d]
if d.get("analysis") != "ground_resonance": e.append("analysis %s" % d.get("analysis"))
if d["landing_gear_points"] != 4: e.append("gear points %s" % d["landing_gear_points"])
r = d["unstable_ranges"]
if len(r) != 1: e.append("ranges %s" % r)
else:
    r = r[0]
    if not (1.70 < r["from_fraction"] < 1.76) or r["from_is_sweep_end"]: e.append("lower edge %s" % r)
    if not r["to_is_sweep_end"]: e.append("upper edge not the sweep end %s" % r)
    if r["peak_growth_rate_per_s"] <= 0: e.append("peak %s" % r)
op = d["operating"]
if op["unstable"] or not (0.70 < op["margin_fraction"] < 0.76): e.append("operating %s" % op)
if not (0.005 < op["least_lag_damping_ratio"] < 0.05): e.append("least damping %s" % op)
rot = d["rotor"]
if abs(rot["lag_damper_n_m_s_per_rad"] - 60 * 4.4482216152605 * 0.3048) > 1e-9: e.append("damper %s" % rot)
# 121 sweep points and the operating speed (1.0 x, between two of them)
if len(d["points"]) != 122: e.append("points %d" % len(d["points"]))
w = [p["rotor_speed_rad_per_s"] for p in d["points"]]
if any(b <= a for a, b in zip(w, w[1:])) or rot["operating_speed_rad_per_s"] not in w: e.append("points not ascending or no operating speed")
if op["margin_is_upper_bound"]: e.append("margin flagged as a bound %s" % op)
for k in ["rotor_speed_rad_per_s", "max_real_per_s", "max_real_mode_hz", "unstable", "lag_damping_ratio", "lag_mode_hz", "lag_share", "modes"]:
    if k not in d["points"][0]: e.append("point key %s" % k)
# every point: 15 modes (13 pairs, 2 real roots), frequencies >= 0 ascending, ratios -Re/|lambda|
for p in d["points"]:
    m = p.get("modes", [])
    f = [x["frequency_hz"] for x in m]
    if len(m) != 15 or min(f) < 0 or f != sorted(f): e.append("modes at %s: %d" % (p["rotor_speed_rad_per_s"], len(m))); break
    z = [abs(x["damping_ratio"] + x["real_per_s"] / math.hypot(x["real_per_s"], 2 * math.pi * x["frequency_hz"])) for x in m]
    if max(z) > 1e-12: e.append("damping ratio not -Re/|lambda| at %s" % p["rotor_speed_rad_per_s"]); break
if e: print("; ".join(e)); sys.exit(1)
' "$TMP/gr.json")
    [ -z "$msg" ]
    check "resonance --to 2.5 --json: keys, one bisected range from 1.73 x operating, the margin" $? "$msg" "no complaint"
else
    [ "$rc" = 0 ]
    check "resonance --to 2.5 --json exits 0" $? "$rc ($err)" 0
fi
sed 's|lag_damper: "60 lbf ft s/rad"|lag_damper: "20 lbf ft s/rad"|' "$GR" >"$TMP/gr-weak.yaml"
run resonance "$TMP/gr-weak.yaml"
[ "$rc" = 11 ] && [[ $out == *"UNSTABLE"* ]] && [[ $err == *"unstable in the operating range"* ]]
check "resonance, weak lag damper: exit 11, UNSTABLE in the report, said on stderr" $? "$rc ($err)" "11"
sed '/^landing_gear:/,$d' "$GR" >"$TMP/gr-free.yaml"
run resonance "$TMP/gr-free.yaml" --json
[ "$rc" = 0 ] && [[ $out == *'"analysis": "air_resonance_without_aerodynamics"'* ]] && [[ $out == *'"landing_gear_points": 0'* ]]
check "resonance without landing_gear: free-free, an air resonance without aerodynamics" $? "$rc ($err)" "0"
run resonance "$CASE01"
[ "$rc" = 2 ] && [[ $err == *"needs rotor.blade"* ]]
check "resonance on a spec without rotor.blade: exit 2" $? "$rc ($err)" "2, needs rotor.blade"
sed 's/^rotor: {blades: 2, speed: "413 rpm"}/rotor: {blades: 2, speed: "413 rpm", blade: {mass: 0.9, hinge_offset: 0.5, cg_from_hinge: 6, inertia: 48}}/' "$CASE01" >"$TMP/two-blades.yaml"
run resonance "$TMP/two-blades.yaml" --points 5 --json
[ "$rc" = 0 ] && [[ $out == *'"method": "floquet"'* ]] && [[ $out == *'"floquet_steps_per_revolution": 256'* ]] \
    && [[ $out == *'"least_lag_damping_ratio": null'* ]] && [[ $out != *'"max_real_mode_hz"'* ]]
check "resonance on a two-bladed rotor with a blade: Floquet, no regressing-lag damping ratio" $? "$rc ($err)" "0, floquet"
sed 's/^rotor: {blades: 2, speed: "413 rpm"}/rotor: {blades: 1, speed: "413 rpm", blade: {mass: 0.9, hinge_offset: 0.5, cg_from_hinge: 6, inertia: 48}}/' "$CASE01" >"$TMP/one-blade.yaml"
run resonance "$TMP/one-blade.yaml"
[ "$rc" = 2 ] && [[ $err == *"rotor.blades: the ground-resonance check needs at least 2 blades (got 1)"* ]]
check "resonance on a one-bladed rotor with a blade: exit 2, at least 2 blades" $? "$rc ($err)" "2"
GR2="$SRC/examples/ground-resonance-two-blades.yaml"
run resonance "$GR2" --points 9
[ "$rc" = 0 ] && [[ $out == *"Floquet: individual blades"* ]] && [[ $out == *"least decay rate 0.01077 1/s"* ]] \
    && [[ $out == *"none in the sweep"* ]] && [[ $out != *"regressing-lag damping ratio 0"* ]]
check "resonance on the two-bladed example: Floquet, stable, least decay rate 0.01077 1/s" $? "$rc ($out$err)" "0"
run resonance "$GR2" --from 1.5 --to 1.7 --points 3 --floquet-steps 64
[ "$rc" = 0 ] && [[ $out == *"(64 steps per revolution)"* ]] && [[ $out == *"1.5325"* ]]
check "resonance --floquet-steps 64 on the two-bladed example: the band from 1.5325 x operating" $? "$rc ($out$err)" "0"
# a weak damper (5 lbf ft s/rad: unstable from 552.8 rpm) run at 600 rpm
sed 's|lag_damper: "60 lbf ft s/rad"|lag_damper: "5 lbf ft s/rad"|; s|speed: "413 rpm"|speed: "600 rpm"|' "$GR2" >"$TMP/gr2-weak.yaml"
run resonance "$TMP/gr2-weak.yaml" --points 5
[ "$rc" = 11 ] && [[ $out == *"UNSTABLE"* ]] && [[ $err == *"unstable in the operating range"* ]]
check "resonance, two blades, weak lag damper: exit 11" $? "$rc ($out$err)" "11"
run resonance "$GR" --from 0.9 --to "300 rpm"
[ "$rc" = 1 ]
check "resonance --to below --from: exit 1" $? "$rc ($err)" "1"
# the review's: the operating speed below a sweep that starts inside the band
# (from 2 x): the margin is only an upper bound, and says so (413 rpm, where
# the band starts 300.7 rpm away); blades heavier than the upper body exit 2
run resonance "$GR" --from 2 --to 2.5 --points 11
[ "$rc" = 0 ] && [[ $out == *"margin to the nearest unstable range: at most 413 rpm"* ]]
check "resonance --from 2: the margin to a range open at the sweep's start is 'at most'" $? "$rc ($out)" "0, at most 413 rpm"
run resonance "$GR" --from 2 --to 2.5 --points 11 --json
[ "$rc" = 0 ] && [[ $out == *'"margin_is_upper_bound": true'* ]]
check "resonance --from 2 --json: margin_is_upper_bound" $? "$rc" "0, true"
# The operating speed below a sweep whose range has a found edge (from 1.3 x:
# 536.9 rpm; the band from 713.7 rpm): 413 to 536.9 rpm was not swept, so
# the 300.7 rpm margin is an upper bound too (it read as exact before).
run resonance "$GR" --from 1.3 --to 2
[ "$rc" = 0 ] && [[ $out == *"margin to the nearest unstable range: at most 300.7"*"the speeds between were not swept"* ]]
check "resonance --from 1.3: a found edge past an unswept gap is 'at most'" $? "$rc ($out)" "0, at most 300.7 rpm"
sed 's|mass: "0.9 slug"|mass: "4.5 slug"|; s|inertia: "48 slug ft^2"|inertia: "200 slug ft^2"|' "$GR" >"$TMP/gr-heavy.yaml"
run resonance "$TMP/gr-heavy.yaml"
[ "$rc" = 2 ] && [[ $err == *"rotor.blade.mass: the blades (3 x mass = 13.5 slug) are heavier than the upper body (12.42 slug)"* ]]
check "resonance, blades heavier than the upper body: exit 2 at rotor.blade.mass" $? "$rc ($err)" "2"

# check on ground-resonance inputs refuses what resonance refuses, with its
# exit code and message: blades heavier than the upper body given without a
# lag damper or gear (the spec reader lets that through, as solve does; the
# analyser's setup refuses it). The example checks with its coupled system;
# a two-bladed rotor whose blade only gives the lag frequency stays ok
# (solve takes it; only resonance refuses it).
sed -e '/lag_damper:/d' -e '/^landing_gear:/,$d' -e 's|mass: "0.9 slug"|mass: "4.5 slug"|; s|inertia: "48 slug ft^2"|inertia: "200 slug ft^2"|' \
    "$GR" >"$TMP/gr-heavy-blade-only.yaml"
run resonance "$TMP/gr-heavy-blade-only.yaml"
rrc=$rc rerr=$err
run check "$TMP/gr-heavy-blade-only.yaml"
[ "$rrc" = 2 ] && [ "$rc" = 2 ] && [ "$err" = "$rerr" ] && [ -z "$out" ] \
    && [[ $err == *"resonance: the blades' mass N m_b = 197.018 kg is more than the upper body's, 181.256 kg"* ]]
check "check, blades heavier than the upper body (no damper, no gear): exit 2 with resonance's message" $? \
    "check $rc ($err), resonance $rrc ($rerr)" "2 and 2, the same message"
"$BIN" solve "$TMP/gr-heavy-blade-only.yaml" >/dev/null 2>&1
check "solve still takes that spec (the blade gives its lag frequency)" $? "exit $?" 0
run check "$GR"
[ "$rc" = 0 ] && [[ $out == *"ok (12 elements, 12 DOF; ground resonance: 14 coupled DOF)"* ]]
check "check on the ground-resonance example: ok, with its 14 coupled DOF" $? "$rc ($out$err)" "0, 14 coupled DOF"
run check "$TMP/gr-weak.yaml"
[ "$rc" = 0 ]
check "check on the weak damper: ok (unstable is resonance's verdict, exit 11, not an input error)" $? "$rc ($err)" 0
run check "$TMP/two-blades.yaml"
[ "$rc" = 0 ] && [[ $out == *"ground resonance: 14 coupled DOF"* ]]
check "check on a two-bladed rotor with a blade: ok, resonance set up (Floquet, 12 + 2 DOF)" $? "$rc ($out$err)" 0
run check "$TMP/one-blade.yaml"
[ "$rc" = 0 ] && [[ $out != *"ground resonance"* ]]
check "check on a one-bladed rotor with a blade only for its lag frequency: ok, no resonance set up" $? "$rc ($out$err)" 0
run check "$GR2"
[ "$rc" = 0 ] && [[ $out == *"ground resonance: 14 coupled DOF"* ]]
check "check on the two-bladed example: ok, 14 coupled DOF" $? "$rc ($out$err)" 0

# batch --task resonance (docs/batch.md): the example (stable), the lag
# damper cut to a third (unstable: a finished case, its result written, no
# error file) and case01 (no rotor.blade: an error file with the command's
# message). Each result is what `isotune resonance SPEC --json` prints, the
# summary's figures are that JSON's, a failure makes the batch exit 7 and
# unstable cases alone 11; a rerun skips every case and rewrites no file.
"$BIN" resonance "$GR" --json >"$TMP/grb-ok.json" 2>/dev/null
"$BIN" resonance "$TMP/gr-weak.yaml" --json >"$TMP/grb-weak.json" 2>"$TMP/grb-weak.err"
"$BIN" resonance "$CASE01" --json >/dev/null 2>"$TMP/grb-c1.err"
run batch "$GR" "$TMP/gr-weak.yaml" "$CASE01" --task resonance --out "$TMP/grb"
B="$TMP/grb"
[ "$rc" = 7 ] && cmp -s "$B/ground-resonance.json" "$TMP/grb-ok.json" && cmp -s "$B/gr-weak.json" "$TMP/grb-weak.json" \
    && [ ! -e "$B/ground-resonance.error.json" ] && [ ! -e "$B/gr-weak.error.json" ] && [ ! -e "$B/case01.json" ] \
    && [ -s "$B/case01.error.json" ] && [ -s "$B/gr-weak.done" ]
check "batch --task resonance: exit 7 (case01 failed), the two results as the command prints them, case01's error file" \
    $? "$rc ($err; $(ls "$B" | tr '\n' ' '))" "7, identical results"
if [ $have_python = 1 ]; then
    msg=$(python3 - "$B" "$TMP/grb-ok.json" "$TMP/grb-weak.json" "$TMP/grb-c1.err" "$TMP/grb-weak.err" <<'EOF2'
import csv, json, math, sys
B = sys.argv[1]
rows = {r["case"]: r for r in csv.DictReader(open(B + "/summary.csv"))}
e = []
if sorted(rows) != ["case01", "gr-weak", "ground-resonance"]: e.append("cases %s" % sorted(rows))
rpm = 60 / (2 * math.pi)
for stem, path, status, code in (("ground-resonance", sys.argv[2], "ok", "0"), ("gr-weak", sys.argv[3], "unstable", "11")):
    r, d = rows.get(stem, {}), json.load(open(path))
    op, ur = d["operating"], d["unstable_ranges"]
    if r.get("status") != status or r.get("exit_code") != code or r.get("result") != stem + ".json": e.append("%s: %s %s %s" % (stem, r.get("status"), r.get("exit_code"), r.get("result")))
    if r.get("unstable_in_operating") != ("true" if op["unstable"] else "false"): e.append("%s unstable %s" % (stem, r.get("unstable_in_operating")))
    if float(r["least_lag_damping_ratio"]) != op["least_lag_damping_ratio"]: e.append("%s zeta %s" % (stem, r["least_lag_damping_ratio"]))
    if abs(float(r["least_lag_damping_at_rpm"]) - op["least_lag_damping_at_rad_per_s"] * rpm) > 1e-12 * 413: e.append("%s at" % stem)
    mf = op["margin_fraction"]
    if (r["margin_fraction"] == "") != (mf is None) or (mf is not None and float(r["margin_fraction"]) != mf): e.append("%s margin %s vs %s" % (stem, r["margin_fraction"], mf))
    if r["unstable_ranges"] != str(len(ur)): e.append("%s ranges %s" % (stem, r["unstable_ranges"]))
    for k, key in (("first_unstable_from_rpm", "from_rad_per_s"), ("first_unstable_to_rpm", "to_rad_per_s")):
        if not ur:
            if r[k] != "": e.append("%s %s %s" % (stem, k, r[k]))
        elif abs(float(r[k]) - ur[0][key] * rpm) > 1e-13 * ur[0][key] * rpm: e.append("%s %s %s vs %r" % (stem, k, r[k], ur[0][key] * rpm))
    # the first range's edges that are the sweep's ends (the range may reach
    # past them): the weak damper's 123.9 rpm is the sweep's start
    for k, key in (("first_unstable_from_is_sweep_end", "from_is_sweep_end"), ("first_unstable_to_is_sweep_end", "to_is_sweep_end")):
        want = "" if not ur else ("true" if ur[0][key] else "false")
        if r.get(k) != want: e.append("%s %s %r vs %r" % (stem, k, r.get(k), want))
g = json.load(open(sys.argv[2]))
if g["operating"]["unstable"] or g["unstable_ranges"]: e.append("the example is not stable")
w = json.load(open(sys.argv[3]))
if not w["operating"]["unstable"] or w["operating"]["margin_fraction"] != 0: e.append("the weak damper is not unstable")
if rows["gr-weak"].get("first_unstable_from_is_sweep_end") != "true" or rows["gr-weak"].get("first_unstable_to_is_sweep_end") != "false": e.append("gr-weak's first range: %r %r, the sweep's start and a found edge" % (rows["gr-weak"].get("first_unstable_from_is_sweep_end"), rows["gr-weak"].get("first_unstable_to_is_sweep_end")))
if rows["gr-weak"]["message"] != open(sys.argv[5]).read().strip(): e.append("gr-weak message %r" % rows["gr-weak"]["message"])
c1 = rows.get("case01", {})
err = json.load(open(B + "/case01.error.json"))
want = open(sys.argv[4]).read().strip()
if c1.get("status") != "invalid_input" or c1.get("exit_code") != "2" or err["exit_code"] != 2 or err["task"] != "resonance": e.append("case01 %s" % c1)
if err["message"] != want or c1.get("message") != want or "needs rotor.blade" not in want: e.append("case01 message %r vs %r" % (err["message"], want))
if any(c1.get(k) for k in ("unstable_in_operating", "least_lag_damping_ratio", "margin_fraction")): e.append("case01 has figures")
if e: print("; ".join(e)); sys.exit(1)
EOF2
)
    [ -z "$msg" ]
    check "batch --task resonance: summary rows = the command's JSON (unstable, damping, margin, first range in rpm), case01's message the command's" $? "$msg" "no complaint"
fi
ino() { stat -c '%i %Y' "$B"/*.json "$B"/*.done 2>/dev/null | tr '\n' ' '; }
before=$(ino)
sleep 1
run batch "$GR" "$TMP/gr-weak.yaml" "$CASE01" --task resonance --out "$B"
[ "$rc" = 7 ] && [ "$(ino)" = "$before" ] && [ "$(grep -c ',resonance,' "$B/summary.csv")" = 3 ]
check "batch --task resonance rerun: every case skipped (no result, record or error file rewritten), exit 7 again" $? \
    "$rc ($err)" "7, files unchanged"
run batch "$GR" "$TMP/gr-weak.yaml" --task resonance --out "$TMP/grb2"
[ "$rc" = 11 ] && grep -q '^gr-weak,.*,resonance,unstable,11,gr-weak.json,' "$TMP/grb2/summary.csv" \
    && grep -q '^ground-resonance,.*,resonance,ok,0,' "$TMP/grb2/summary.csv"
check "batch --task resonance without a failure: exit 11 when a case is unstable" $? "$rc ($err)" 11
run batch "$GR" --task resonance --out "$TMP/grb3"
[ "$rc" = 0 ]
check "batch --task resonance, the stable example alone: exit 0" $? "$rc ($err)" 0

# ------------------------------------------------------------------------
# travel, checked by time integration at the optimum and calibrated.
# pareto-travel-exceeds.yaml's weight optimum meets VF-2's envelope and
# exceeds its 0.023 in by time integration: optimize calibrates VF-2 to
# its integration (x1.0257) and re-runs until it is within: optimal, exit 0,
# 3 re-runs. The transient command on the tuned spec (refined peaks, all
# DOF) confirms every row to 1e-4 and VF-2 within the limit.
PTE="$SRC/tests/data/cli/pareto-travel-exceeds.yaml"
run optimize "$PTE" --json --out "$TMP/pte-tuned.yaml"
cp "$TMP/out" "$TMP/pte-opt.json"
[ "$rc" = 0 ] && [ -s "$TMP/pte-tuned.yaml" ]
check "optimize, a travel figure over its limit by time integration: calibrated and re-run, optimal, exit 0" $? "$rc ($err)" 0
run transient "$TMP/pte-tuned.yaml" --input sin2 --duration 0.2 --load-g 1 --dofs all --json
if [ $have_python = 1 ] && [ "$rc" = 0 ]; then
    msg=$(python3 - "$TMP/pte-opt.json" "$TMP/out" <<'EOF2'
import json, sys
o = json.load(open(sys.argv[1]))
t = json.load(open(sys.argv[2]))
fail = []
tv = o["travel_verification"]
if o["status"] != "optimal": fail.append("status %r" % o["status"])
if tv["exceeds"] != 0 or tv["calibration_reruns"] != 3: fail.append("exceeds %r, re-runs %r" % (tv["exceeds"], tv["calibration_reruns"]))
peak = {i["name"]: abs(i["travel_m"]) for i in t["isolators"]}
lim = 0.023 * 0.0254
for r in tv["constraints"]:
    el = r["name"].split()[1]
    if r["name"].split()[2] in ("vert", "lat", "long"): el += " " + r["name"].split()[2]
    if abs(r["integrated_m"] - peak[el]) > 1e-4 * peak[el]: fail.append("%s integrated %r, transient %r" % (el, r["integrated_m"], peak[el]))
    if peak[el] > lim * (1 + 1e-4): fail.append("%s transient %r over the limit" % (el, peak[el]))
vf2 = [r for r in tv["constraints"] if r["name"].split()[1] == "VF-2"][0]
if not (1.02 < vf2["calibration"] < 1.03 and vf2["integrated_m"] <= lim and vf2["envelope_m"] * vf2["calibration"] <= lim * (1 + 1e-6)):
    fail.append("VF-2 %r" % vf2)
print("; ".join(fail))
EOF2
)
    [ -z "$msg" ]
    check "optimize travel calibration: rows = the transient command's peaks on the tuned spec (1e-4), VF-2 x1.02-1.03 and within" $? "\"$msg\"" "no complaint"
fi
# The spec's transient.eta_frequency is the check's too, as the transient
# command takes it: with a loss factor 0.2 on VF and eta_frequency 3 Hz the
# check read VF-1 +3.9 % over the transient command on the tuned spec (the
# default equivalent frequency); now within 5e-4.
sed -e 's/K: "200000 lbf\/in"}/K: "200000 lbf\/in", eta: 0.2}/' -e 's/^design:/transient: {eta_frequency: "3 Hz"}\ndesign:/' \
    "$PTE" >"$TMP/pte-eta.yaml"
run optimize "$TMP/pte-eta.yaml" --json --out "$TMP/pte-eta-tuned.yaml"
cp "$TMP/out" "$TMP/pte-eta.json"
orc=$rc
run transient "$TMP/pte-eta-tuned.yaml" --input sin2 --duration 0.2 --load-g 1 --dofs all --json
if [ $have_python = 1 ] && [ "$orc" = 0 ] && [ "$rc" = 0 ]; then
    msg=$(python3 - "$TMP/pte-eta.json" "$TMP/out" <<'EOF2'
import json, sys
o = json.load(open(sys.argv[1]))
t = json.load(open(sys.argv[2]))
peak = {i["name"]: abs(i["travel_m"]) for i in t["isolators"]}
f = []
for r in o["travel_verification"]["constraints"]:
    el = r["name"].split()[1]
    if el in ("VF-1", "VF-2") and abs(r["integrated_m"] / peak[el] - 1) > 5e-4:
        f.append("%s integrated %r, transient %r" % (el, r["integrated_m"], peak[el]))
print("; ".join(f))
EOF2
)
    [ -z "$msg" ]
    check "optimize travel check with transient.eta_frequency: the transient command's damping (VF within 5e-4)" $? \
        "\"$msg\"" "no complaint"
else
    check "optimize travel check with transient.eta_frequency: both runs" 1 "optimize $orc, transient $rc" "0, 0"
fi
# The budget is the whole run's: with --max-evaluations 6 the re-runs had
# 6 each afresh (18 evaluations, optimal after 3 re-runs); now what is left,
# and the travel figure still over its limit says so (exit 12).
run optimize "$PTE" --json --max-evaluations 6
ev=$(printf '%s\n' "$out" | sed -n 's/^  "evaluations": \([0-9]*\),$/\1/p')
[ "$rc" = 12 ] && [[ $out == *"no evaluations are left for a calibration re-run"* ]] && [ -n "$ev" ] && [ "$ev" -le 12 ]
check "optimize --max-evaluations 6, travel calibration: the re-runs within the budget (<= 12 evaluations), exit 12" $? \
    "$rc, ${ev:-?} evaluations ($err)" "12, <= 12"
# A global method's re-runs are the local method's from the design: with
# max 0.021 in, DIRECT-L ends at SLSQP's optimum after 2 calibration
# re-runs. Each re-run was a whole DIRECT-L search again (4247 evaluations
# against SLSQP's 34, the same optimum), not the local restart documented.
sed 's/max: "0.023 in"/max: "0.021 in"/' "$PTE" >"$TMP/pte-021.yaml"
run optimize "$TMP/pte-021.yaml" --json
cp "$TMP/out" "$TMP/pte-021-local.json"
run optimize "$TMP/pte-021.yaml" --json --algorithm nlopt:GN_DIRECT_L
if [ $have_python = 1 ] && [ "$rc" = 0 ]; then
    msg=$(python3 - "$TMP/pte-021-local.json" "$TMP/out" <<'EOF2'
import json, sys
a = json.load(open(sys.argv[1]))
g = json.load(open(sys.argv[2]))
f = []
for d in (a, g):
    tv = d["travel_verification"]
    if d["status"] != "optimal" or tv["exceeds"] != 0 or tv["calibration_reruns"] != 2:
        f.append("%s: %r %r %r" % (d["algorithm"], d["status"], tv["exceeds"], tv["calibration_reruns"]))
if abs(g["objective_value"] / a["objective_value"] - 1) > 1e-9: f.append("objective %r against %r" % (g["objective_value"], a["objective_value"]))
if not g["reason"].endswith("2 re-runs by the local method nlopt:LD_SLSQP"): f.append("reason %r" % g["reason"][-120:])
if g["algorithm"] != "nlopt:GN_DIRECT_L": f.append("algorithm %r" % g["algorithm"])
if g["evaluations"] > 2500: f.append("%d evaluations" % g["evaluations"])
print("; ".join(f))
EOF2
)
    [ -z "$msg" ]
    check "optimize DIRECT-L, travel calibrated: the re-runs are the local method's (SLSQP's optimum, < 2500 evaluations)" $? \
        "\"$msg\"" "no complaint"
fi
# A travel check that cannot run (a 3000 s pulse: 14.4 million steps over
# max_steps) leaves the design unchecked: exit 0, travel_verification
# {checked: false, reason} (it was null, as for a spec without travel
# constraints), and the warning says why once ("transient: transient:
# 14380334 steps" before).
sed -e 's/duration: "0.2 s"/duration: "3000 s"/' -e 's/max: "0.0228 in"/max: "1 in"/' \
    "$SRC/tests/data/cli/travel-exceeds.yaml" >"$TMP/te-long.yaml"
run optimize "$TMP/te-long.yaml" --json
[ "$rc" = 0 ] && [[ $out == *'"travel_verification": {'*'"checked": false'*'"reason": "travel by time integration (travel VF-1'* ]] &&
    [[ $err == *"warning: the travel constraints are not checked by time integration: travel by time integration (travel VF-1 at 0 g + 1 g pulse (3000 s) <= 1 in): transient: 14380334 steps"*"exceed max_steps = 10000000"* ]] &&
    [[ $err != *"transient: transient:"* ]]
check "optimize, a travel check that cannot run: exit 0, checked false with the reason, the warning says why once" $? "$rc ($err)" 0
run optimize "$TMP/te-long.yaml"
[[ $out == *"travel: not checked by time integration at this design (travel by time integration (travel VF-1"* ]]
check "optimize text report: a travel check that cannot run says so" $? "${out:0:300}" "travel: not checked"
# travel-exceeds.yaml: VF-2's envelope is 0.5 % under its 0.0228 in, its
# integration 0.92 % over, and no value of the one variable (the lateral
# springs) changes that: calibrated, the problem is infeasible (exit 5),
# and the report shows the check of the point it ended at.
TE="$SRC/tests/data/cli/travel-exceeds.yaml"
run optimize "$TE" --json
[ "$rc" = 5 ] && [[ $out == *'"status": "infeasible"'* ]] && [[ $out == *'"calibration_reruns": 1'* ]] &&
    [[ $out == *'"calibration": 1.0146'* ]]
check "optimize, travel over its limit that no design fixes: calibrated, infeasible (5), the check reported" $? \
    "$rc ($err)" 5
# multistart is checked, not calibrated: optimal, then exit 12, with the
# report and --out written and the first figure named.
sed 's/^objective: {minimize: static_deflection}/objective: {minimize: static_deflection}\noptimizer: {algorithm: multistart, multistart_max_starts: 4}/' \
    "$TE" >"$TMP/te-ms.yaml"
run optimize "$TMP/te-ms.yaml" --out "$TMP/te-tuned.yaml"
[ "$rc" = 12 ] && [[ $err == *"1 of 10 travel figures exceed their limit by time integration (first: travel VF-2"* ]] &&
    [ -s "$TMP/te-tuned.yaml" ] && grep -q "^#   travel: 1 of 10 travel figures exceed" "$TMP/te-tuned.yaml" &&
    [[ $out == *"EXCEEDS"* ]]
check "optimize multistart, travel beyond its limit by time integration: exit 12, the first named, --out written" $? \
    "$rc ($err)" "12 and VF-2"
# The bundled robust problem: every travel figure clear, exit 0.
run optimize "$SRC/problems/kaman1968/tune-case01-robust.yaml"
[ "$rc" = 0 ] && [[ $out == *"travel by time integration at this design"* ]] && [[ $out != *EXCEEDS* ]]
check "optimize tune-case01-robust: travel checked by time integration, none exceeds, exit 0" $? "$rc ($err)" 0
# In a batch: done (a result, no error file), status travel_exceeds, exit 12.
mkdir -p "$TMP/te-specs"
cp "$TMP/te-ms.yaml" "$TMP/te-specs/travel-exceeds.yaml"
cp "$SRC/problems/kaman1968/tune-case01.yaml" "$TMP/te-specs/"
run batch --task optimize --out "$TMP/te-batch" "$TMP/te-specs/travel-exceeds.yaml" "$TMP/te-specs/tune-case01.yaml"
[ "$rc" = 12 ] && grep -q "^travel-exceeds,.*,optimize,travel_exceeds,12,travel-exceeds.json," "$TMP/te-batch/summary.csv" &&
    grep -q "^tune-case01,.*,optimize,ok,0," "$TMP/te-batch/summary.csv" && [ ! -e "$TMP/te-batch/travel-exceeds.error.json" ]
check "batch --task optimize: a case whose travel exceeds is done (travel_exceeds), batch exit 12" $? "$rc ($err)" 12
if [ $have_python = 1 ]; then
    msg=$(python3 - "$TMP/te-batch/summary.csv" <<'EOF2'
import csv, sys
r = {x["case"]: x for x in csv.DictReader(open(sys.argv[1]))}
got = (r["travel-exceeds"]["travel_exceeds"], r["tune-case01"]["travel_exceeds"])
print("" if got == ("1", "") else "travel_exceeds column %r" % (got,))
EOF2
)
    [ -z "$msg" ]
    check "batch summary.csv: travel_exceeds 1 for the exceeding case, empty without travel constraints" $? "$msg" "1, empty"
fi

# pareto: each front point's design checked the same way. The softest
# point's envelope is within the limit (0.023 in) and its time integration
# is not: exit 12, the point named; the transient command on that point's
# tuned spec (refined peaks, all DOF) confirms it, and clears the point
# before it.
PTE="$SRC/tests/data/cli/pareto-travel-exceeds.yaml"
run pareto "$PTE" --points 5 --out "$TMP/pte"
[ "$rc" = 12 ] && [[ $err == *"1 front point exceeds a travel limit by time integration (exit 12)"* ]] &&
    [[ $out == *"travel: 1 front point exceeds a travel limit by time integration"*"point 4 (1)"* ]]
check "pareto: a front point whose travel exceeds by time integration: exit 12, point 4 named" $? "$rc ($err)" 12
if [ $have_python = 1 ]; then
    msg=""
    for i in 3 4; do
        run transient "$TMP/pte/point-00$i.yaml" --input sin2 --duration 0.2 --load-g 1 --dofs all --json
        msg+=$(python3 - "$TMP/out" "$i" <<'EOF2'
import json, sys
d = json.load(open(sys.argv[1]))
peak = max(abs(x["travel_m"]) for x in d["isolators"])
lim = 0.023 * 0.0254
over = peak > lim * (1 + 1e-4)
if over != (sys.argv[2] == "4"): print("point %s: transient peak %r m against the limit %r m" % (sys.argv[2], peak, lim))
EOF2
)
    done
    [ -z "$msg" ]
    check "pareto travel check: the transient command agrees (point 4 over 0.023 in, point 3 within)" $? "\"$msg\"" "no complaint"
    run pareto "$PTE" --points 5 --json
    msg=$(py '
pts = d["points"]
f = []
if d["n_front_travel_exceeds"] != 1: f.append("n_front_travel_exceeds %r" % d["n_front_travel_exceeds"])
if [p["travel_exceeds"] for p in pts] != [0, 0, 0, 0, 1]: f.append("travel_exceeds %r" % [p["travel_exceeds"] for p in pts])
print("; ".join(f))' "$TMP/out")
    [ -z "$msg" ] && [ "$rc" = 12 ]
    check "pareto --json: travel_exceeds per point, n_front_travel_exceeds" $? "\"$msg\" rc $rc" "no complaint, 12"
    # a front whose travel check cannot run (a 3000 s pulse, over
    # max_steps): counted as unchecked and warned, not silent as if the
    # spec had no travel constraint
    sed -e 's/duration: "0.2 s"/duration: "3000 s"/' -e 's/max: "0.023 in"/max: "1 in"/' "$PTE" >"$TMP/pte-long.yaml"
    run pareto "$TMP/pte-long.yaml" --points 5 --json
    msg=$(py '
f = []
if d["n_front_travel_unchecked"] != d["n_front"] or d["n_front"] < 1: f.append("unchecked %r of %r" % (d["n_front_travel_unchecked"], d["n_front"]))
if d["n_front_travel_exceeds"] != 0 or any(p["travel_exceeds"] is not None for p in d["points"]): f.append("travel_exceeds %r" % [p["travel_exceeds"] for p in d["points"]])
print("; ".join(f))' "$TMP/out")
    [ -z "$msg" ] && [ "$rc" = 0 ] && [[ $err == *"warning: the travel constraints of "*" front point"*" are not checked by time integration: travel by time integration (travel VF-1 at 0 g + 1 g pulse (3000 s) <= 1 in): transient: "*"exceed max_steps"* ]]
    check "pareto: a front whose travel check cannot run: n_front_travel_unchecked, the warning says why, exit 0" $? "\"$msg\" rc $rc ($err)" "no complaint, 0"
fi

# The resume keys' source hash (scripts/build_id.py) takes every header:
# meson.build's lib_headers lists each src/*.h and src/cli/*.h.
missing=""
for h in "$SRC"/src/*.h "$SRC"/src/cli/*.h; do
    rel=${h#"$SRC"/}
    grep -q "'$rel'" "$SRC/meson.build" || missing+=" $rel"
done
[ -z "$missing" ]
check "meson.build: the build id hashes every header" $? "missing:$missing" "none missing"

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
