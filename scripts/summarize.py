#!/usr/bin/env python3
"""Sum the "N passed, N failed" lines of every test program in meson test logs
and print one closing line with the totals (and the failing tests, if any)."""
import json
import re
import sys

passed = failed = 0
bad = []
for path in sys.argv[1:]:
    try:
        lines = open(path, encoding="utf-8").read().splitlines()
    except OSError:
        bad.append(f"{path}: missing")
        continue
    for line in lines:
        t = json.loads(line)
        m = None
        for out in reversed((t.get("stdout") or "").splitlines()):
            m = re.fullmatch(r"(\d+) passed, (\d+) failed", out.strip())
            if m:
                break
        if t.get("result") != "OK":
            bad.append(f"{path}: {t.get('name')} {t.get('result')}")
        if m:
            passed += int(m.group(1))
            failed += int(m.group(2))
        elif t.get("result") != "OK":
            failed += 1
for b in bad:
    print("failed:", b)
print(f"{passed} passed, {failed + (0 if failed or not bad else len(bad))} failed")
