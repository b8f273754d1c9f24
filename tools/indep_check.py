#!/usr/bin/env python3
"""Compare isotune's solve/modes/sweep against tools/indep_model.py.

usage: indep_check.py ISOTUNE SPEC... [--tol T] [--quiet]
Prints the largest relative difference per quantity; exits 1 if any exceeds
the tolerance (default 1e-9).
"""
import json
import math
import subprocess
import sys

import numpy as np

sys.path.insert(0, __import__('os').path.dirname(__file__))
from indep_model import Model  # noqa: E402

DIRS = ['x', 'y', 'z', 'roll', 'pitch', 'yaw']


def run(exe, *args):
    p = subprocess.run([exe] + list(args), capture_output=True, text=True)
    if p.returncode not in (0, 10):
        raise RuntimeError('%s %s: exit %d\n%s' % (exe, ' '.join(args), p.returncode, p.stderr))
    return p.stdout


def rel(a, b):
    if a is None or b is None:
        return 0.0 if a is None and b is None else float('inf')
    if a == b:
        return 0.0
    return abs(a - b) / max(abs(a), abs(b))


class Report:
    def __init__(self):
        self.worst = {}

    def add(self, key, err, where=''):
        if key not in self.worst or err > self.worst[key][0]:
            self.worst[key] = (err, where)


def check(exe, spec, rep, sweep=True):
    m = Model(spec)
    sol = json.loads(run(exe, 'solve', spec, '--json'))
    w, V = m.modes()
    nz = sum(1 for x in w if abs(x) <= 1e-9 * abs(w[-1]))
    el = w[nz:]
    rep.add('ndof', 0.0 if sol['ndof'] == m.n else float('inf'))
    rep.add('rigid modes', 0.0 if sol['rigid_body_modes'] == nz else float('inf'),
            '%d vs %d' % (sol['rigid_body_modes'], nz))
    fz = np.sqrt(el) / (2 * math.pi)
    fi = sol['natural_frequencies_hz']
    if len(fz) != len(fi):
        rep.add('frequencies', float('inf'), 'count %d vs %d' % (len(fi), len(fz)))
    else:
        for k, (a, b) in enumerate(zip(fi, fz)):
            rep.add('frequencies', rel(a, b), 'mode %d: %r vs %r' % (k, a, b))
    # energy fractions (absolute; degenerate modes excepted)
    for k, mo in enumerate(sol['modes']):
        lam = el[k]
        close = [i for i in range(len(el)) if abs(el[i] - lam) <= 1e-7 * lam]
        if len(close) > 1:
            continue
        ef, ea = m.energy_fractions(V[:, nz + k])
        for d in range(6):
            a = mo['energy_fraction'][DIRS[d]]
            rep.add('energy fractions (abs)', abs(a - ef[d]), 'mode %d %s: %r vs %r' % (k, DIRS[d], a, ef[d]))
        dom = DIRS[int(np.argmax(ef))] if ea <= 0.9 else 'absorber'
        rep.add('dominant', 0.0 if dom == mo['dominant'] else float('inf'),
                'mode %d: %s vs %s' % (k, mo['dominant'], dom))
    # modes --json: shapes as eigenvectors of our matrices
    mj = json.loads(run(exe, 'modes', spec, '--json'))
    kn = np.linalg.norm(m.K, 2)
    mn = np.linalg.norm(m.M, 2)
    for k, mo in enumerate(mj['modes']):
        phi = np.array(mo['shape_mass_normalized'])
        lam = (2 * math.pi * mo['frequency_hz']) ** 2
        res = np.linalg.norm(m.K @ phi - lam * m.M @ phi) / (kn * np.linalg.norm(phi))
        rep.add('mode shape residual |K phi - w^2 M phi|/(|K||phi|)', res, 'mode %d' % k)
        rep.add('mode shape normalisation |phi^T M phi - 1|', abs(phi @ m.M @ phi - 1), 'mode %d' % k)
    # effectivity at each harmonic
    ex = m.excitation()
    labels = list(sol['harmonics_hz'].keys())
    if len(labels) != len(m.harmonics()):
        rep.add('harmonic count', float('inf'), '%r' % labels)
    for label, (mine, wh) in zip(labels, m.harmonics()):
        E = m.effectivity(wh, ex)
        Ei = sol['effectivity'][label]
        for d in range(6):
            a = Ei[DIRS[d]]
            b = E[d]
            if b is not None and b > 1e12:
                b = 1e12
            rep.add('effectivity', rel(a, b), '%s %s: %r vs %r' % (label, DIRS[d], a, b))
        rep.add('harmonic Hz', rel(sol['harmonics_hz'][label], wh / (2 * math.pi)), label)
    rep.add('static deflection', rel(sol['static_deflection_m'], m.static_deflection()),
            '%r vs %r' % (sol['static_deflection_m'], m.static_deflection()))
    rep.add('vertical rate', rel(sol['vertical_rate_n_per_m'], m.vertical_rate()))
    rep.add('isolator mass', rel(sol['isolator_mass_kg'], m.isolator_mass()),
            '%r vs %r' % (sol['isolator_mass_kg'], m.isolator_mass()))
    rep.add('isolator weight', rel(sol['isolator_weight_n'], m.isolator_mass() * m.spec.g))
    rep.add('gross weight', rel(sol['gross_weight_n'], m.mS * m.spec.g))
    rep.add('weight fraction', rel(sol['isolator_weight_fraction'], m.isolator_mass() / m.mS))
    byname = {e['name']: e for e in sol['elements']}
    if len(byname) != len(m.elements):
        rep.add('element list', float('inf'), '%d vs %d' % (len(byname), len(m.elements)))
    for e in m.elements:
        ei = byname.get(e['name'])
        if ei is None:
            rep.add('element names', float('inf'), e['name'])
            continue
        if e['kind'] in ('bar', 'dual'):
            rep.add('bar mass', rel(ei['bar_mass_kg'], e['M']), e['name'])
            for a, b in zip(ei['notch_hz'], m.notches(e)):
                rep.add('notch', rel(a, b), e['name'])
    if sweep:
        csv = run(exe, 'sweep', spec, '--csv', '--points', '37')
        lines = csv.strip().split('\n')[1:]
        for ln in lines:
            f = ln.split(',')
            hz = float(f[0])
            E = m.effectivity(2 * math.pi * hz, ex)
            for d in range(6):
                a = None if f[1 + d] == '' else float(f[1 + d])
                b = E[d]
                if a == float('inf'):
                    a = 1e12
                if b is not None and b > 1e12:
                    b = 1e12
                rep.add('sweep effectivity', rel(a, b), '%g Hz %s: %r vs %r' % (hz, DIRS[d], a, b))
    return m, sol


def main():
    args = sys.argv[1:]
    tol = 1e-9
    if '--tol' in args:
        i = args.index('--tol')
        tol = float(args[i + 1])
        del args[i:i + 2]
    exe = args[0]
    bad = False
    for spec in args[1:]:
        rep = Report()
        check(exe, spec, rep)
        print('==', spec)
        for k, (err, where) in rep.worst.items():
            flag = '' if err <= tol else '   <-- EXCEEDS %g' % tol
            print('  %-55s %.3e  %s%s' % (k, err, where, flag))
            bad |= err > tol
    sys.exit(1 if bad else 0)


if __name__ == '__main__':
    main()
