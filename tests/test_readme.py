#!/usr/bin/env python3
"""Run every ```console block of README.md and docs/*.md and compare its output.

A block holds commands ("$ isotune ...") each followed by the output it must
print on stdout. A line "..." stands for any number of lines. `isotune` is the
built program; commands run in the source root. Timings ("0.001 s") are masked.
Usage: test_readme.py ISOTUNE SRCROOT. Prints observed vs expected on failure
and ends with "N passed, N failed".
"""
import glob, os, re, shlex, subprocess, sys

TIME = re.compile(r"\b\d+(\.\d+)? s\b")


def norm(line):
    return TIME.sub("<t> s", line.rstrip())


def match(exp, obs):
    """exp may hold '...' lines (any run of lines); DP over both lists."""
    n, m = len(exp), len(obs)
    ok = [[False] * (m + 1) for _ in range(n + 1)]
    ok[n][m] = True
    for i in range(n - 1, -1, -1):
        for j in range(m, -1, -1):
            if exp[i] == "...":
                ok[i][j] = ok[i + 1][j] or (j < m and ok[i][j + 1])
            else:
                ok[i][j] = j < m and norm(exp[i]) == norm(obs[j]) and ok[i + 1][j + 1]
    return ok[0][0]


def blocks(path):
    text = open(path, encoding="utf-8").read().split("\n")
    i = 0
    while i < len(text):
        if text[i].strip() == "```console":
            start = i + 1
            i += 1
            body = []
            while i < len(text) and text[i].strip() != "```":
                body.append(text[i])
                i += 1
            yield start, body
        i += 1


def commands(body):
    cmd, out = None, []
    for line in body:
        if line.startswith("$ "):
            if cmd is not None:
                yield cmd, out
            cmd, out = line[2:], []
        elif cmd is not None:
            out.append(line)
    if cmd is not None:
        yield cmd, out


def main():
    exe, root = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    files = [os.path.join(root, "README.md")] + sorted(glob.glob(os.path.join(root, "docs", "*.md")))
    files += sorted(glob.glob(os.path.join(root, "examples", "*.md")))
    passed = failed = 0
    for f in files:
        for line, body in blocks(f):
            for cmd, exp in commands(body):
                argv = shlex.split(cmd)
                if not argv or argv[0] != "isotune":
                    continue
                argv[0] = exe
                p = subprocess.run(argv, cwd=root, capture_output=True, text=True)
                obs = p.stdout.rstrip("\n").split("\n")
                where = "%s:%d: %s" % (os.path.relpath(f, root), line, cmd)
                if p.returncode != 0:
                    failed += 1
                    print("FAIL %s: exit %d (expected 0)\n%s" % (where, p.returncode, p.stderr))
                elif not match(exp, obs):
                    failed += 1
                    print("FAIL %s: output differs\n--- expected\n%s\n--- observed\n%s" %
                          (where, "\n".join(exp), "\n".join(obs)))
                else:
                    passed += 1
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed or passed == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
