#!/usr/bin/env python3
"""An independent ground-resonance check (docs/physics.md §14), not from
src/resonance.c: the structure's M, K, C from tools/indep_model.py (itself
written from docs/physics.md), the landing gear and the blade read here, and
two methods at each rotor speed:

  mbc:     the fixed-frame multiblade (cyclic) equations, written from a
           Lagrangian of one blade on a moving hub, solved as a quadratic
           eigenproblem by scipy;
  floquet: N individual blades in the rotating frame (no cyclic
           coordinates, time-periodic coefficients), the monodromy matrix
           over one revolution integrated by scipy's DOP853; the Floquet
           exponents' real parts are ln|mu| / T. The only method for a
           two-bladed rotor (--check then compares isotune's Floquet path,
           src/resonance.c, with it).

usage: indep_resonance.py SPEC [--rpm R ...] [--dir -1] [--eta-hz F]
prints, per speed, max Re lambda of each method (1/s).
"""
import argparse
import math
import re
import sys

import numpy as np
import scipy.integrate
import scipy.linalg
import yaml

sys.path.insert(0, __file__.rsplit('/', 1)[0])
from indep_model import FT, LBF, SLUG, Model  # noqa: E402

UNITS = {
    'kg': SLUG / SLUG, 'slug': SLUG, 'm': 1.0, 'ft': FT, 'kg m^2': 1.0, 'slug ft^2': SLUG * FT * FT,
    'N m/rad': 1.0, 'lbf ft/rad': LBF * FT, 'N m s/rad': 1.0, 'lbf ft s/rad': LBF * FT,
    'N/m': 1.0, 'lbf/ft': LBF / FT, 'lbf/in': LBF / 0.0254, 'N s/m': 1.0, 'lbf s/ft': LBF / FT,
    'lbf s/in': LBF / 0.0254,
}
DEFAULT = {'imperial': {'mass': SLUG, 'length': FT, 'inertia': SLUG * FT * FT, 'lagk': LBF * FT,
                        'lagc': LBF * FT, 'k': LBF / FT, 'c': LBF / FT},
           'si': {k: 1.0 for k in ('mass', 'length', 'inertia', 'lagk', 'lagc', 'k', 'c')}}


def q(v, kind, system):
    if isinstance(v, (int, float)):
        return float(v) * DEFAULT[system][kind]
    m = re.fullmatch(r'\s*([-+0-9.eE]+)\s*(.*?)\s*', str(v))
    x, u = float(m.group(1)), m.group(2)
    return x * (UNITS[u] if u else DEFAULT[system][kind])


class Rotor:
    def __init__(self, path, eta_hz=None):
        self.m = mdl = Model(path)
        y = yaml.safe_load(open(path))
        system = str(y.get('units', 'imperial')).lower()
        bl = y['rotor']['blade']
        self.N = int(y['rotor']['blades'])
        self.mb = q(bl['mass'], 'mass', system)
        self.e = q(bl['hinge_offset'], 'length', system)
        self.b = q(bl['cg_from_hinge'], 'length', system)
        self.I = q(bl['inertia'], 'inertia', system)
        self.Kz = q(bl.get('lag_stiffness', 0), 'lagk', system)
        self.Cz = q(bl.get('lag_damper', 0), 'lagc', system)
        self.S = self.mb * self.b
        n = mdl.n
        K, C = mdl.K.copy(), mdl.C.copy()
        if eta_hz:
            C += mdl.KI / (2 * math.pi * eta_hz)
        for g in y.get('landing_gear', []) or []:
            p = mdl.spec.point(g, mdl.frames) - mdl.cF
            for d, (kk, ck) in enumerate((('Kx', 'Cx'), ('Ky', 'Cy'), ('Kz', 'Cz'))):
                e = np.zeros(3)
                e[d] = 1
                row = np.zeros(n)
                row[6:12] = np.concatenate([e, np.cross(p, e)])
                K += q(g.get(kk, 0), 'k', system) * np.outer(row, row)
                C += q(g.get(ck, 0), 'c', system) * np.outer(row, row)
        self.M, self.K, self.C = mdl.M, K, C
        ph = mdl.hub - mdl.cR
        # hub in-plane displacement: u + w x p (x and y components), by hand
        Gh = np.zeros((2, n))
        Gh[0, 0] = Gh[1, 1] = 1
        # (w x p)_x = w_y p_z - w_z p_y ; (w x p)_y = w_z p_x - w_x p_z
        Gh[0, 4], Gh[0, 5] = ph[2], -ph[1]
        Gh[1, 5], Gh[1, 3] = ph[0], -ph[2]
        self.Gh = Gh
        self.n = n

    def mbc(self, W, direction=1):
        """Eigenvalues of the fixed-frame cyclic system. direction -1: the rotor
        turns from +x toward -y (psi = -W t)."""
        n, N, S, I = self.n, self.N, self.S, self.I
        # cyclic coordinates for psi = s W t: the one-blade equation in the
        # rotating sense; mirror: reflect y (Gh y-row sign) and keep the rotor
        # turning x->y in the mirrored frame
        Gh = self.Gh.copy()
        if direction < 0:
            Gh[1] *= -1
        Jm = np.array([[0., -1.], [1., 0.]])
        h = N / 2
        Mf = np.zeros((n + 2, n + 2))
        Mf[:n, :n] = self.M
        Mf[:n, n:] = h * S * Gh.T @ Jm
        Mf[n:, :n] = -h * S * Jm @ Gh
        Mf[n:, n:] = h * I * np.eye(2)
        Cf = np.zeros_like(Mf)
        Kf = np.zeros_like(Mf)
        Cf[:n, :n], Kf[:n, :n] = self.C, self.K
        Cf[n:, n:] = h * (self.Cz * np.eye(2) - 2 * I * W * Jm)
        Kf[n:, n:] = h * ((self.Kz + self.e * S * W * W - I * W * W) * np.eye(2) - self.Cz * W * Jm)
        m = n + 2
        A = np.zeros((2 * m, 2 * m))
        A[:m, m:] = np.eye(m)
        A[m:, :m] = -np.linalg.solve(Mf, Kf)
        A[m:, m:] = -np.linalg.solve(Mf, Cf)
        return np.linalg.eigvals(A)

    def floquet(self, W, direction=1, rtol=1e-11):
        """Floquet exponents' real parts (1/s) of N individual blades."""
        n, N, S, I = self.n, self.N, self.S, self.I
        Gh = self.Gh
        Kb = self.Kz + self.e * S * W * W
        T = 2 * math.pi / W
        dim = n + N

        def rhs(t, Y):
            Y = Y.reshape(2 * dim, 2 * dim)
            x, v = Y[:dim], Y[dim:]
            psi = direction * W * t + direction * 2 * math.pi * np.arange(N) / N
            # u'(psi) for the blade's direction of motion: d u / d psi, times direction
            up = direction * np.vstack([-np.sin(psi), np.cos(psi)])      # 2 x N (tangent, along motion)
            uu = np.vstack([np.cos(psi), np.sin(psi)])
            Mt = np.zeros((dim, dim))
            Mt[:n, :n] = self.M
            Mt[:n, n:] = S * Gh.T @ up
            Mt[n:, :n] = S * up.T @ Gh
            Mt[n:, n:] = I * np.eye(N)
            # structure: + S Gh^T sum_k (zdd_k u'_k - 2 W zd_k u_k - W^2 z_k u'_k)
            # (u' here already carries the direction; d u'/dt = -W u)
            z, zd = x[n:], v[n:]
            f = np.zeros((dim, 2 * dim))
            f[:n] = -(self.K @ x[:n] + self.C @ v[:n])
            f[:n] -= S * Gh.T @ (-2 * W * uu @ zd - W * W * up @ z)
            f[n:] = -(self.Cz * zd + Kb * z)
            acc = np.linalg.solve(Mt, f)
            return np.vstack([v, acc]).ravel()

        Y0 = np.eye(2 * dim).ravel()
        sol = scipy.integrate.solve_ivp(rhs, (0, T), Y0, method='DOP853', rtol=rtol, atol=rtol * 1e-3)
        Phi = sol.y[:, -1].reshape(2 * dim, 2 * dim)
        mu = np.linalg.eigvals(Phi)
        return np.log(np.abs(mu)) / T


def check(binary, spec, rpm_lo, rpm_hi, points, floquet_every, tol, eta_hz=None):
    """isotune resonance --json against both methods; 0 when every point agrees."""
    import json
    import subprocess
    cmd = [binary, 'resonance', spec, '--json', '--from', '%r rpm' % rpm_lo, '--to', '%r rpm' % rpm_hi,
           '--points', str(points)]
    if eta_hz:
        cmd += ['--eta-frequency', repr(eta_hz)]
    if int(yaml.safe_load(open(spec))['rotor']['blades']) < 3:
        # Floquet: 512 steps per revolution (the default 128 is 1e-4 at 100 rpm
        # against stiff isolators, 4th order in the steps)
        cmd += ['--floquet-steps', '512']
    p = subprocess.run(cmd, capture_output=True, text=True)
    if not p.stdout:
        print('FAIL %s: isotune gave no output (exit %d): %s' % (spec, p.returncode, p.stderr.strip()))
        return 1
    d = json.loads(p.stdout)
    r = Rotor(spec, eta_hz)
    if r.N < 3:
        return check_floquet(spec, d, r, floquet_every, tol)
    bad = 0
    worst_m = worst_f = 0.0
    for i, pt in enumerate(d['points']):
        W = pt['rotor_speed_rad_per_s']
        lam = r.mbc(W)
        big = np.max(np.abs(lam))
        keep = lam[np.abs(lam) > 1e-7 * big]
        mb = np.max(keep.real)
        e = abs(pt['max_real_per_s'] - mb) / big
        worst_m = max(worst_m, e)
        unstable = bool(np.any(keep.real > 1e-9 * np.abs(keep)))
        if e > tol or unstable != pt['unstable']:
            bad += 1
            print('FAIL %s at %.6g rad/s: max Re %.12g, mbc %.12g (%.2g of max|lambda|), unstable %s/%s'
                  % (spec, W, pt['max_real_per_s'], mb, e, pt['unstable'], unstable))
        if floquet_every and i % floquet_every == 0:
            fl = np.max(r.floquet(W))
            # the Floquet set also holds the collective (and differential)
            # lag modes, at -C/2I: compare max(isotune, that)
            want = max(pt['max_real_per_s'], -r.Cz / (2 * r.I))
            if r.Cz == 0 or 'landing_gear' not in r.m.spec.y:
                want = max(want, 0.0)
            ef = abs(fl - want) / big
            worst_f = max(worst_f, ef)
            if ef > 100 * tol:
                bad += 1
                print('FAIL %s at %.6g rad/s: Floquet max Re %.12g, isotune %.12g (%.2g of max|lambda|)'
                      % (spec, W, fl, want, ef))
    print('%s %s: %d points, isotune - mbc <= %.2g, - Floquet <= %.2g (of max|lambda|), %d ranges'
          % ('ok' if not bad else 'FAIL', spec, len(d['points']), worst_m, worst_f, len(d['unstable_ranges'])))
    return 1 if bad else 0


def check_floquet(spec, d, r, every, tol):
    """A two-bladed rotor: isotune's Floquet (d['method'] 'floquet') against
    this file's at every every-th point: max Re lambda to 1e4 tol of the
    largest |Re| (isotune at its default steps per revolution, DOP853 here),
    and the unstable flags where |max Re| is clear of that."""
    bad = 0
    worst = 0.0
    if d.get('method') != 'floquet':
        print('FAIL %s: %d blades, method %r (expected floquet)' % (spec, r.N, d.get('method')))
        return 1
    for i, pt in enumerate(d['points']):
        if every and i % every:
            continue
        W = pt['rotor_speed_rad_per_s']
        fl = r.floquet(W, rtol=1e-12)
        mf = np.max(fl)
        scale = max(np.max(np.abs(fl[np.abs(fl) < 1e3])), 1e-300)
        e = abs(pt['max_real_per_s'] - mf) / max(abs(mf), 1e-3 * scale)
        worst = max(worst, e)
        clear = abs(mf) > 1e4 * tol * scale
        if e > 1e4 * tol or (clear and pt['unstable'] != bool(mf > 0)):
            bad += 1
            print('FAIL %s at %.6g rad/s: Floquet max Re %.12g, isotune %.12g (%.2g relative), unstable %s'
                  % (spec, W, mf, pt['max_real_per_s'], e, pt['unstable']))
    print('%s %s: %d points, %d blades (Floquet), isotune - Floquet <= %.2g (relative), %d ranges'
          % ('ok' if not bad else 'FAIL', spec, len(d['points']), r.N, worst, len(d['unstable_ranges'])))
    return 1 if bad else 0


def main():
    if len(sys.argv) > 1 and sys.argv[1] == '--check':
        ap = argparse.ArgumentParser()
        ap.add_argument('--check', required=True, help='the isotune binary')
        ap.add_argument('spec')
        ap.add_argument('--range', type=float, nargs=2, default=(100, 1400), help='rpm')
        ap.add_argument('--points', type=int, default=27)
        ap.add_argument('--floquet-every', type=int, default=4)
        ap.add_argument('--tol', type=float, default=1e-10)
        ap.add_argument('--eta-hz', type=float)
        a = ap.parse_args()
        sys.exit(check(a.check, a.spec, a.range[0], a.range[1], a.points, a.floquet_every, a.tol, a.eta_hz))
    ap = argparse.ArgumentParser()
    ap.add_argument('spec')
    ap.add_argument('--rpm', type=float, nargs='+', required=True)
    ap.add_argument('--dir', type=int, default=1)
    ap.add_argument('--eta-hz', type=float)
    ap.add_argument('--no-floquet', action='store_true')
    a = ap.parse_args()
    r = Rotor(a.spec, a.eta_hz)
    for rpm in a.rpm:
        W = rpm * 2 * math.pi / 60
        lam = r.mbc(W, a.dir)
        big = np.max(np.abs(lam))
        keep = lam[np.abs(lam) > 1e-7 * big]
        line = '%10.4f rpm  mbc max Re %.10g' % (rpm, np.max(keep.real))
        if not a.no_floquet:
            fl = r.floquet(W, a.dir)
            line += '  floquet max Re %.10g' % np.max(fl)
        print(line)


if __name__ == '__main__':
    main()
