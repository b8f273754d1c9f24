#!/usr/bin/env python3
"""Compare `isotune transient --json` (sin2 pulse) with an exact state-space
solution of tools/indep_model.py.  usage: ISOTUNE SPEC T LOAD_G DOFS [method]"""
import json
import math
import subprocess
import sys

sys.path.insert(0, __import__('os').path.dirname(__file__))
from indep_model import Model, transient  # noqa: E402

exe, spec, T, g, dofs = sys.argv[1:6]
method = sys.argv[6] if len(sys.argv) > 6 else 'auto'
spp = sys.argv[7] if len(sys.argv) > 7 else '20'
p = subprocess.run([exe, 'transient', spec, '--input', 'sin2', '--duration', T, '--load-g', g,
                    '--dofs', dofs, '--method', method, '--steps-per-period', spp, '--json'], capture_output=True, text=True)
if p.returncode != 0:
    print(p.stderr)
    sys.exit(2)
d = json.loads(p.stdout)
m = Model(spec)
st = d['settings']
res, weq, fr = transient(m, dofs, 'sin2', float(T), float(g), st['sim_time_s'],
                         eta_hz=None)
print('method', st['method'], 'eta_frequency_hz', st['eta_frequency_hz'],
      'mine', None if weq is None else weq / (2 * math.pi))
print('lowest/highest hz', d['lowest_hz'], d['highest_hz'], 'mine', fr[0], fr[-1])
worst = {'steady': 0, 'vibratory': 0}
for iso in d['isolators']:
    if not iso['in_model']:
        continue
    s, v = res[iso['name']]
    es = abs(iso['steady_deflection_m'] - s) / max(abs(s), 1e-300)
    ev = abs(iso['vibratory_deflection_m'] - v) / max(abs(v), 1e-300)
    print('%-12s steady %.15g vs %.15g (%.2e)   vibratory %.15g vs %.15g (%.2e)' % (
        iso['name'], iso['steady_deflection_m'], s, es, iso['vibratory_deflection_m'], v, ev))
ps, pv = res['@pitch']
print('pitch deg %.15g vs %.15g ; vibratory %.15g vs %.15g' % (
    d['pitch_deg'], math.degrees(ps), d['vibratory_pitch_deg'], math.degrees(pv)))
