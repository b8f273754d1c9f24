#!/usr/bin/env bash
# Mutation test (issue 10): numbers of the bundled problems (problems/**/*.yaml)
# replaced in turn by +-1e308, 1e-308, a denormal (4.9e-324), +-0, 1e+30 and
# 1e-30. Every run of `isotune solve` (text and --json) and `isotune check`
# must end with
#   - exit 0 and finite output (no "nan"/"inf" word in text or JSON), or
#   - exit 2 with a located error (file:line:col on stderr), or
#   - another documented "could not run" exit (1, 3, 4) with a message;
# never a signal (exit >= 128).
#
# Sampling rule (to stay < 60 s in the release build): the numbers of all
# problems, in file order, then a seeded (random.Random(10)) sample of
# MUTATION_SAMPLE numbers (default 160), stratified so every file gives at
# least one number; every sampled number gets all 8 values, each run with
# `solve` and `solve --json`, and `check` on the first value of each number.
# MUTATION_SAMPLE=all runs every number of every problem (about 50,000 runs).
#
#   tests/test_mutation.sh ISOTUNE SRCROOT      ends with "N passed, N failed"
set -uo pipefail
exe=${1:?usage: test_mutation.sh ISOTUNE SRCROOT}
root=${2:?usage: test_mutation.sh ISOTUNE SRCROOT}
exec python3 - "$exe" "$root" <<'PY'
import glob, os, random, re, subprocess, sys, tempfile

exe, root = sys.argv[1], sys.argv[2]
VALUES = ["1e308", "-1e308", "1e-308", "4.9e-324", "0", "-0", "1e+30", "1e-30"]
# A number in YAML code (not in a comment, not part of a name or a version).
NUM = re.compile(r'(?<![\w.\-+])[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?(?![\w.])')
WORD = re.compile(r'(?<![A-Za-z])(-?nan|-?inf(inity)?)(?![A-Za-z])', re.I)
LOCATED = re.compile(r':\d+:\d+:')

# Known failures: (problem file, line, value) -> reason. A violation listed
# here is counted as a known failure, not a failure; a listed case that now
# holds is reported so the entry can be removed. Empty since the fixes of
# issue 10 (model-level errors located at their key, derived quantities and
# bounds held to the magnitude range, no nan/inf in published figures or TR):
# every class the runs of 2026-12-15 found is gone (every third number of
# every problem with all 8 values through solve, solve --json and check,
# about 25,000 runs: 0 violations once the design conditions were checked).
KNOWN = {}

files = sorted(glob.glob(os.path.join(root, "problems", "**", "*.yaml"), recursive=True))
sites = []  # (file, line index, start, end)
per_file = {}
for f in files:
    lines = open(f).read().split("\n")
    for i, line in enumerate(lines):
        code = line.split("#", 1)[0]
        for m in NUM.finditer(code):
            per_file.setdefault(f, []).append((f, i, m.start(), m.end()))
for f in files:
    sites += per_file.get(f, [])

sample = os.environ.get("MUTATION_SAMPLE", "160")
if sample == "all":
    chosen = sites
else:
    rng = random.Random(10)
    k = int(sample)
    chosen = [rng.choice(per_file[f]) for f in files if f in per_file]
    rest = [s for s in sites if s not in chosen]
    chosen += rng.sample(rest, max(0, min(len(rest), k - len(chosen))))
    chosen.sort()

passed = failed = known = 0
seen_known = set()   # KNOWN keys that were run
failed_known = set() # ... and did fail
tmp = tempfile.mkdtemp(prefix="isotune-mutation-")

def run(args):
    try:
        p = subprocess.run([exe] + args, capture_output=True, text=True, errors="replace",
                           timeout=60)
        return p.returncode if p.returncode >= 0 else 128 - p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired:
        return 999, "", "timeout"

def judge(rc, out, err):
    if rc >= 128:
        return "signal or timeout (exit %d)" % rc
    if rc == 10 and "published figures not reproduced" not in err:
        return "exit 10 without its message: %s" % err.strip()[:160]
    if rc in (0, 10):  # 10: the report is written, a published figure differs
        m = WORD.search(out)
        if m:
            a = max(0, m.start() - 40)
            return "non-finite output: ...%s..." % out[a:m.end() + 20].replace("\n", " | ")
        return None
    if rc == 2:
        if not LOCATED.search(err):
            return "exit 2 without file:line:col: %s" % err.strip()[:160]
        return None
    if rc in (1, 3, 4, 9):
        if not err.strip():
            return "exit %d with no message" % rc
        m = WORD.search(err)
        if m:
            return "non-finite number in the message: %s" % err.strip()[:160]
        return None
    return "undocumented exit %d: %s" % (rc, err.strip()[:160])

for (f, i, a, b) in chosen:
    lines = open(f).read().split("\n")
    rel = os.path.relpath(f, root)
    for vi, v in enumerate(VALUES):
        mutated = list(lines)
        mutated[i] = lines[i][:a] + v + lines[i][b:]
        path = os.path.join(tmp, os.path.basename(f))
        with open(path, "w") as o:
            o.write("\n".join(mutated))
        cmds = [["solve", path], ["solve", "--json", path]]
        if vi == 0:
            cmds.append(["check", path])
        for c in cmds:
            rc, out, err = run(c)
            why = judge(rc, out, err)
            key = (rel, i + 1, v)
            what = "%s:%d: %s -> %s: isotune %s" % (rel, i + 1, lines[i][a:b], v, " ".join(c[:-1]))
            if key in KNOWN:
                seen_known.add(key)
            if why is None:
                passed += 1
            elif key in KNOWN:
                known += 1
                failed_known.add(key)
            else:
                failed += 1
                print("FAIL %s: %s" % (what, why))

for f in os.listdir(tmp):
    os.unlink(os.path.join(tmp, f))
os.rmdir(tmp)
print("mutation: %d numbers of %d (%d problems), %d values each; %d known failures "
      "(allow-list)" % (len(chosen), len(sites), len(per_file), len(VALUES), known))
for key in sorted(seen_known - failed_known):
    print("known failure now holds (remove it from KNOWN): %s:%d -> %s" % key)
print("%d passed, %d failed" % (passed, failed))
sys.exit(1 if failed else 0)
PY
