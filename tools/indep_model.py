#!/usr/bin/env python3
"""An independent implementation of isotune's two-body model, from
docs/physics.md and docs/spec.md only (not from src/), to cross-check the
CLI's numbers on hand-written specs.

It reads the subset of the spec that its checks use (aircraft + upper or
upper + lower, points with relative_to, spring/bar/davi2d/dual_bar items with
dir, K, C, eta, rho, j or I0 + r, mass/weight/tune, lambda, M3/weight3, K3,
C3, eta3, harmonics, response_point, excitation), builds M, K, C and K_I
itself, and computes the modes, the effectivities, the static deflection, the
isolator weight, an effectivity sweep and the transient figures (the last by
an exact state-space exponential, not by the modal closed form isotune uses).

Needs numpy, scipy and PyYAML (Debian: python3-numpy python3-scipy
python3-yaml). Used by tools/indep_check.py.
"""
import math
import re

import numpy as np
import yaml

FT = 0.3048
IN = 0.0254
LBM = 0.45359237
G0 = 9.80665
LBF = LBM * G0
SLUG = LBF / FT

# unit name -> (SI factor, dimension vector (M, L, T, rev/rad))
BASE = {
    'kg': (1.0, (1, 0, 0)), 'slug': (SLUG, (1, 0, 0)), 'slugs': (SLUG, (1, 0, 0)),
    'lbm': (LBM, (1, 0, 0)),
    'm': (1.0, (0, 1, 0)), 'cm': (0.01, (0, 1, 0)), 'mm': (0.001, (0, 1, 0)),
    'ft': (FT, (0, 1, 0)), 'in': (IN, (0, 1, 0)),
    's': (1.0, (0, 0, 1)), 'sec': (1.0, (0, 0, 1)), 'ms': (0.001, (0, 0, 1)),
    'min': (60.0, (0, 0, 1)),
    'N': (1.0, (1, 1, -2)), 'kN': (1e3, (1, 1, -2)), 'MN': (1e6, (1, 1, -2)),
    'lbf': (LBF, (1, 1, -2)), 'lb': (LBF, (1, 1, -2)), 'lbs': (LBF, (1, 1, -2)),
    'kip': (1e3 * LBF, (1, 1, -2)), 'kips': (1e3 * LBF, (1, 1, -2)),
}
DIMS = {
    'mass': (1, 0, 0), 'length': (0, 1, 0), 'time': (0, 0, 1), 'force': (1, 1, -2),
    'stiffness': (1, 0, -2), 'damping': (1, 0, -1), 'inertia': (1, 2, 0),
    'accel': (0, 1, -2),
}
SYSTEM_UNIT = {
    'imperial': {'mass': SLUG, 'length': FT, 'time': 1.0, 'force': LBF,
                 'stiffness': LBF / FT, 'damping': LBF / FT, 'inertia': SLUG * FT * FT,
                 'accel': FT},
    'si': {k: 1.0 for k in DIMS},
}


def parse_unit(text):
    """'lbf/in' -> (factor, dims)."""
    text = text.strip()
    num, den = (text.split('/', 1) + [''])[:2]
    fac = 1.0
    dims = np.zeros(3)
    for part, sgn in ((num, 1), (den, -1)):
        for tok in re.split(r'[*\s\-]+', part.strip()):
            if not tok:
                continue
            m = re.fullmatch(r'([A-Za-z]+)\^?(-?\d+)?', tok)
            if not m:
                raise ValueError('unit ' + text)
            name, p = m.group(1), int(m.group(2) or 1)
            f, d = BASE[name]
            fac *= f ** (p * sgn)
            dims += np.array(d) * p * sgn
    return fac, tuple(int(x) for x in dims)



def add_element(el, ga, gb, iz, M, K, C, KI):
    """One element's terms, with a = ga.q and b = gb.q: K += k t t^T (t = ga -
    gb), C and K_I likewise; a bar's M ((1 - rho) a + rho b)^2 + M j (a - b)^2;
    a dual bar's absorber M3 ((1 - lam) a + lam b + z3)^2 with K3 on z3 (DOF
    iz). Returns True when the element used the absorber DOF iz."""
    t = ga - gb
    T = np.outer(t, t)
    K += el['K'] * T
    C += el['C'] * T
    KI += el['eta'] * el['K'] * T
    if el['kind'] in ('bar', 'dual'):
        u = (1 - el['rho']) * ga + el['rho'] * gb
        M += el['M'] * np.outer(u, u) + el['M'] * el['j'] * T
    if el['kind'] != 'dual':
        return False
    v = (1 - el['lam']) * ga + el['lam'] * gb
    v[iz] += 1
    M += el['M3'] * np.outer(v, v)
    K[iz, iz] += el['K3']
    C[iz, iz] += el['C3']
    KI[iz, iz] += el['eta3'] * el['K3']
    return True

class Spec:
    def __init__(self, path):
        with open(path) as fh:
            self.y = yaml.safe_load(fh)
        self.system = str(self.y.get('units', 'imperial')).lower()
        self.g = self.q(self.y.get('gravity', '9.80665 m/s^2'), 'accel')

    def q(self, v, kind):
        """A dimensional value in SI."""
        if isinstance(v, (int, float)):
            return float(v) * SYSTEM_UNIT[self.system][kind]
        v = str(v).strip()
        m = re.fullmatch(r'([-+0-9.eE]+)\s*(.*)', v)
        x, u = float(m.group(1)), m.group(2)
        if not u:
            return x * SYSTEM_UNIT[self.system][kind]
        f, d = parse_unit(u)
        if d != DIMS[kind]:
            raise ValueError('%s: dimension %s is not %s' % (v, d, kind))
        return x * f

    def point(self, v, frames, rel=None):
        if isinstance(v, dict):
            rel = v.get('relative_to', rel)
            v = v['at']
        p = np.array([self.q(c, 'length') for c in v])
        return p + frames[rel or 'datum']

    def freq(self, v, speed, blades):
        """A frequency (rad/s): harmonic text or Hz (bare)."""
        if isinstance(v, (int, float)):
            return 2 * math.pi * float(v)
        s = str(v).replace(' ', '').replace('*', '')
        m = re.fullmatch(r'([0-9.]*)(N?)/rev', s)
        if m:
            k = float(m.group(1) or 1)
            return k * (blades if m.group(2) else 1) * speed
        m = re.fullmatch(r'([-+0-9.eE]+)(Hz|hz|cps|rpm|rad/s)', s)
        x, u = float(m.group(1)), m.group(2)
        return {'Hz': 2 * math.pi * x, 'hz': 2 * math.pi * x, 'cps': 2 * math.pi * x,
                'rpm': 2 * math.pi * x / 60, 'rad/s': x}[u]

    def body(self, b):
        m = self.q(b['mass'], 'mass') if 'mass' in b else self.q(b['weight'], 'force') / self.g
        i = b.get('inertia', {})
        I = np.zeros((3, 3))
        for k, (r, c) in {'xx': (0, 0), 'yy': (1, 1), 'zz': (2, 2), 'xy': (0, 1),
                          'xz': (0, 2), 'yz': (1, 2)}.items():
            v = self.q(i.get(k, 0), 'inertia')
            I[r, c] = I[c, r] = v
        c = self.point(b.get('cg', [0, 0, 0]), {'datum': np.zeros(3)})
        return m, I, c


def pa(m, d, diagonal=False):
    P = m * (np.dot(d, d) * np.eye(3) - np.outer(d, d))
    return np.diag(np.diag(P)) if diagonal else P


def G(p, e):
    return np.concatenate([e, np.cross(p, e)])


class Model:
    """The two-body model of docs/physics.md §2-4."""

    def __init__(self, path):
        s = self.spec = Spec(path)
        y = s.y
        rot = y['rotor']
        self.blades = int(rot['blades'])
        sp = rot['speed']
        self.speed = (2 * math.pi * float(sp) / 60 if isinstance(sp, (int, float))
                      else s.freq(sp, 0, 0))
        diagonal = False
        if 'aircraft' in y:
            a = y['aircraft']
            mS, IS, cS = s.body(a)
            mR, IR, cR = s.body(y['upper'])
            diagonal = a.get('parallel_axis', 'full') == 'diagonal'
            mF = mS - mR
            cF = (mS * cS - mR * cR) / mF
            IF = IS - (IR + pa(mR, cR - cS, diagonal)) - pa(mF, cF - cS, diagonal)
        else:
            mR, IR, cR = s.body(y['upper'])
            mF, IF, cF = s.body(y['lower'])
            mS = mR + mF
            cS = (mR * cR + mF * cF) / mS
            IS = IR + pa(mR, cR - cS) + IF + pa(mF, cF - cS)
        self.mR, self.IR, self.cR = mR, IR, cR
        self.mF, self.IF, self.cF = mF, IF, cF
        self.mS, self.IS, self.cS = mS, IS, cS
        frames = {'datum': np.zeros(3), 'upper_cg': cR, 'lower_cg': cF, 'aircraft_cg': cS}
        self.frames = frames
        self.hub = s.point(y['hub'], frames)
        self.resp = s.point(y['response_point'], frames) if 'response_point' in y else cS.copy()
        self.elements = []
        for k, it in enumerate(y['isolators']):
            self._item(it, k)
        self.ndual = sum(1 for e in self.elements if e['kind'] == 'dual')
        self.n = 12 + self.ndual
        self.assemble()

    def harmonics(self):
        hs = self.spec.y.get('harmonics', ['1/rev', 'N/rev', '2N/rev', '3N/rev', '4N/rev'])
        return [(str(h), self.spec.freq(h, self.speed, self.blades)) for h in hs]

    def _bar_fields(self, it, K):
        s = self.spec
        rho = float(it['rho'])
        if 'I0' in it:
            r = s.q(it['r'], 'length')
            I0 = s.q(it['I0'], 'inertia')
            j = None
        else:
            if 'r' in it:  # as isotune: r is read only with I0
                raise ValueError("%s: r (the pivot spacing) is used only with I0" % it.get('name', 'bar'))
            j = float(it.get('j', 0))
        if 'mass' in it:
            M = s.q(it['mass'], 'mass')
        elif 'weight' in it:
            M = s.q(it['weight'], 'force') / s.g
        else:
            M = None
        if j is None:
            j = I0 / (M * r * r)
        f = rho * (rho - 1) + j
        if M is None:
            wt = s.freq(it['tune'], self.speed, self.blades)
            M = K / (wt * wt * f)
        return dict(rho=rho, j=j, M=M)

    def _item(self, it, k):
        s = self.spec
        typ = it['type']
        name = it.get('name', '%s%d' % (typ, k + 1))
        at = it['at']
        rel = it.get('relative_to')
        pts = at if (isinstance(at, list) and isinstance(at[0], (list, dict))) else [at]
        for i, p in enumerate(pts):
            P = s.point(p, self.frames, rel)
            nm = name if len(pts) == 1 else '%s-%d' % (name, i + 1)
            K = s.q(it['K'], 'stiffness')
            C = s.q(it.get('C', 0), 'damping')
            eta = float(it.get('eta', 0))
            if typ == 'davi2d':
                bf = self._bar_fields(it, K)
                vert = dict(kind='bar', name=nm + ' vert', P=P, e=np.array([0., 0, 1]),
                            K=K, C=C, eta=eta, shared=False, **bf)
                lat = dict(kind='bar', name=nm + ' lat', P=P, e=np.array([0., 1, 0]),
                           K=K, C=C, eta=eta, shared=True, **bf)
                lon = dict(kind='spring', name=nm + ' long', P=P, e=np.array([1., 0, 0]),
                           K=s.q(it['Kx'], 'stiffness'), C=s.q(it.get('Cx', 0), 'damping'),
                           eta=float(it.get('eta_x', 0)))
                self.elements += [vert, lat, lon]
                continue
            d = it['dir']
            if isinstance(d, str):
                e = {'x': [1., 0, 0], 'y': [0., 1, 0], 'z': [0., 0, 1]}[d]
            else:
                e = [float(c) for c in d]
            e = np.array(e)
            e = e / np.linalg.norm(e)
            el = dict(kind={'spring': 'spring', 'bar': 'bar', 'dual_bar': 'dual'}[typ],
                      name=nm, P=P, e=e, K=K, C=C, eta=eta, shared='shares_mass_with' in it)
            if typ in ('bar', 'dual_bar'):
                el.update(self._bar_fields(it, K))
            if typ == 'dual_bar':
                el['lam'] = float(it['lambda'])
                el['M3'] = (s.q(it['M3'], 'mass') if 'M3' in it
                            else s.q(it['weight3'], 'force') / s.g)
                el['K3'] = s.q(it['K3'], 'stiffness')
                el['C3'] = s.q(it.get('C3', 0), 'damping')
                el['eta3'] = float(it.get('eta3', 0))
            self.elements.append(el)

    def rows(self, el):
        n = self.n
        ga = np.zeros(n)
        gb = np.zeros(n)
        ga[0:6] = G(el['P'] - self.cR, el['e'])
        gb[6:12] = G(el['P'] - self.cF, el['e'])
        return ga, gb

    def assemble(self):
        n = self.n
        M = np.zeros((n, n))
        K = np.zeros((n, n))
        C = np.zeros((n, n))
        KI = np.zeros((n, n))
        M[0:3, 0:3] = self.mR * np.eye(3)
        M[3:6, 3:6] = self.IR
        M[6:9, 6:9] = self.mF * np.eye(3)
        M[9:12, 9:12] = self.IF
        idual = 12
        for el in self.elements:
            ga, gb = self.rows(el)
            el['t'] = ga - gb
            if add_element(el, ga, gb, idual, M, K, C, KI):
                el['iz3'] = idual
                idual += 1
        self.M, self.K, self.C, self.KI = M, K, C, KI

    # --- modes ---------------------------------------------------------
    def modes(self):
        import scipy.linalg as sl
        w, V = sl.eigh(self.K, self.M)
        order = np.argsort(w)
        w, V = w[order], V[:, order]
        return w, V

    def energy_fractions(self, phi):
        d = np.diag(self.M)
        e = np.array([d[i] * phi[i] ** 2 + d[i + 6] * phi[i + 6] ** 2 for i in range(6)])
        ea = sum(d[i] * phi[i] ** 2 for i in range(12, self.n))
        tot = e.sum() + ea
        return e / tot, ea / tot

    # --- loads and responses --------------------------------------------
    def hub_load(self, k):
        e = np.eye(3)[k]
        f = np.zeros(self.n, dtype=complex)
        f[0:6] = G(self.hub - self.cR, e)
        return f

    def resp_row(self, d):
        c = np.zeros(self.n)
        if d < 3:
            c[6:12] = G(self.resp - self.cF, np.eye(3)[d])
        else:
            c[6 + d] = 1.0
        return c

    def rigid(self, F, Mo, w):
        """Unisolated response at the response point: 6 complex numbers."""
        MS = np.zeros((6, 6))
        MS[0:3, 0:3] = self.mS * np.eye(3)
        MS[3:6, 3:6] = self.IS
        fS = np.concatenate([F, np.cross(self.hub - self.cS, F) + Mo])
        q = -np.linalg.solve(MS, fS) / w ** 2
        u = q[0:3] + np.cross(q[3:6], self.resp - self.cS)
        return np.concatenate([u, q[3:6]])

    def A(self, w):
        return self.K - w * w * self.M + 1j * (w * self.C + self.KI)

    def effectivity(self, w, excitation=None):
        """E per direction (None where not excited)."""
        A = self.A(w)
        L = math.sqrt(np.trace(self.IS) / self.mS)
        scale = np.array([1, 1, 1, L, L, L])
        out = [None] * 6
        if excitation is None:
            groups = [(0, [0, 4]), (1, [1, 3, 5]), (2, [2])]
            for k, dirs in groups:
                F = np.eye(3)[k]
                h = self.rigid(F, np.zeros(3), w)
                q = np.linalg.solve(A, self.hub_load(k))
                big = np.max(np.abs(h) * scale)
                for d in dirs:
                    if abs(h[d]) * scale[d] <= 1e-12 * big:
                        continue
                    o = self.resp_row(d) @ q
                    out[d] = abs(h[d]) / abs(o)
        else:
            F, Mo = excitation
            h = self.rigid(F, Mo, w)
            f = np.zeros(self.n, dtype=complex)
            f[0:3] = F
            f[3:6] = np.cross(self.hub - self.cR, F) + Mo
            q = np.linalg.solve(A, f)
            big = np.max(np.abs(h) * scale)
            for d in range(6):
                if abs(h[d]) * scale[d] <= 1e-12 * big:
                    continue
                out[d] = abs(h[d]) / abs(self.resp_row(d) @ q)
        return out

    def excitation(self):
        ex = self.spec.y.get('excitation', 'unit_hub_forces')
        if ex == 'unit_hub_forces':
            return None
        s = self.spec

        def cplx(v, kind):
            if isinstance(v, list):
                return s.q(v[0], kind) + 1j * s.q(v[1], kind)
            return s.q(v, kind) + 0j
        F = np.array([cplx(v, 'force') for v in ex.get('force', [0, 0, 0])])
        # a moment is force x length
        Mo = np.array([cplx_moment(s, v) for v in ex.get('moment', [0, 0, 0])])
        return F, Mo

    # --- static and weight ----------------------------------------------
    def vertical_rate(self):
        return sum(el['K'] * el['e'][2] ** 2 for el in self.elements)

    def static_deflection(self):
        return self.mF * self.spec.g / self.vertical_rate()

    def isolator_mass(self):
        m = 0.0
        for el in self.elements:
            if el['kind'] in ('bar', 'dual') and not el['shared']:
                m += el['M']
            if el['kind'] == 'dual':
                m += el['M3']
        return m

    def notches(self, el):
        mu = el['M'] * (el['rho'] * (el['rho'] - 1) + el['j'])
        if el['kind'] == 'bar':
            return [math.sqrt(el['K'] / mu) / (2 * math.pi)]
        K, K3, M3 = el['K'], el['K3'], el['M3']
        c = el['lam'] * (el['lam'] - 1)
        a, b, g = M3 * mu, -(K * M3 + K3 * (mu + M3 * c)), K * K3
        r = np.roots([a, b, g])
        return sorted(math.sqrt(x.real) / (2 * math.pi) for x in r)


def cplx_moment(s, v):
    def one(x):
        if isinstance(x, (int, float)):
            return float(x) * SYSTEM_UNIT[s.system]['force'] * SYSTEM_UNIT[s.system]['length']
        m = re.fullmatch(r'([-+0-9.eE]+)\s*(.*)', str(x).strip())
        f, d = parse_unit(m.group(2))
        assert d == (1, 2, -2), x
        return float(m.group(1)) * f
    if isinstance(v, list):
        return one(v[0]) + 1j * one(v[1])
    return one(v) + 0j


# --- transient ------------------------------------------------------------
def plane_model(m, vertical_tol=1e-9):
    """The z/pitch reduction of docs/transient.md: (M, K, C, KI, f, rows)."""
    keep = [el for el in m.elements if abs(el['e'][2]) > vertical_tol]
    duals = [el for el in keep if el['kind'] == 'dual']
    n = 4 + len(duals)
    M = np.zeros((n, n))
    K = np.zeros((n, n))
    C = np.zeros((n, n))
    KI = np.zeros((n, n))
    M[0, 0], M[1, 1] = m.mR, m.IR[1, 1]
    M[2, 2], M[3, 3] = m.mF, m.IF[1, 1]
    rows = {}
    iz = 4
    for el in keep:
        ez = el['e'][2]
        ga = np.zeros(n)
        gb = np.zeros(n)
        ga[0:2] = ez * np.array([1.0, -(el['P'][0] - m.cR[0])])
        gb[2:4] = ez * np.array([1.0, -(el['P'][0] - m.cF[0])])
        if add_element(el, ga, gb, iz, M, K, C, KI):
            iz += 1
        rows[el['name']] = ga - gb
    f = np.zeros(n)
    f[0] = 1.0
    f[1] = -(m.hub[0] - m.cR[0])
    return M, K, C, KI, f, rows, (1, 3)


def full_model(m):
    rows = {el['name']: el['t'] for el in m.elements}
    return m.M, m.K, m.C, m.KI, m.hub_load(2).real, rows, (4, 10)


def transient(m, dofs, shape, T, n_g, sim_time, eta_hz=None, h=None):
    """Exact state-space solution (expm, the load generated by an exosystem).
    Returns per element (steady, vibratory, travel, excursion) and the pitch
    figures (steady, vibratory), plus the eta frequency used."""
    import scipy.linalg as sl
    from scipy.optimize import minimize_scalar
    M, K, C, KI, f, rows, ip = plane_model(m) if dofs == 'z,pitch' else full_model(m)
    n = M.shape[0]
    w2, V = sl.eigh(K, M)
    lam_max = abs(w2).max()
    el_idx = [i for i in range(n) if w2[i] > 1e-9 * lam_max]
    rig_idx = [i for i in range(n) if i not in el_idx]
    weq = None
    if np.abs(KI).max() > 0:
        if eta_hz is not None:
            weq = 2 * math.pi * eta_hz
        else:
            share = [(V[:, i] @ f) ** 2 / w2[i] for i in el_idx]
            weq = math.sqrt(w2[el_idx[int(np.argmax(share))]])
        C = C + KI / weq
    GW = m.mS * m.spec.g
    p = n_g * GW
    W = 2 * math.pi / T
    # the rigid modes stretch nothing and C, K_I do not couple them (t . phi
    # = 0): solve in the elastic modal subspace, q = Phi_E y, so that the
    # aircraft's rigid travel (metres) does not round the deflections (um)
    PE = V[:, el_idx]
    rows = {k: PE.T @ r for k, r in rows.items()}
    pitch_row = np.zeros(n)
    pitch_row[ip[0]] = 1
    pitch_row[ip[1]] = -1
    pitch_row = PE.T @ pitch_row
    K = np.diag(w2[el_idx])
    C = PE.T @ C @ PE
    f = PE.T @ f
    n = len(el_idx)
    Minv = np.eye(n)
    N = 2 * n + 3
    A = np.zeros((N, N))
    A[0:n, n:2 * n] = np.eye(n)
    A[n:2 * n, 0:n] = -Minv @ K
    A[n:2 * n, n:2 * n] = -Minv @ C
    # exosystem z = [1, cos Wt, sin Wt]
    A[2 * n + 1, 2 * n + 2] = -W
    A[2 * n + 2, 2 * n + 1] = W
    if shape == 'sin2':
        b = np.array([0.5, -0.5, 0.0]) * p
        zexo = np.array([1.0, 1.0, 0.0])
    else:
        raise NotImplementedError('ramp')
    Af = A.copy()
    Af[n:2 * n, 2 * n:] = np.outer(Minv @ f, b)
    X0 = np.zeros(N)
    X0[2 * n:] = zexo
    if h is None:
        h = (2 * math.pi / math.sqrt(w2.max())) / 200
    nl = int(math.ceil(T / h))
    hl = T / nl
    Pl = sl.expm(Af * hl)
    times = [0.0]
    Xs = [X0]
    X = X0
    for k in range(nl):
        X = Pl @ X
        times.append((k + 1) * hl)
        Xs.append(X)
    XT = X.copy()
    XT[2 * n:] = 0
    Afree = A.copy()
    nf = int(math.ceil((sim_time - T) / h))
    hf = (sim_time - T) / nf
    Pf = sl.expm(Afree * hf)
    X = XT
    Xs[-1] = XT
    for k in range(nf):
        X = Pf @ X
        times.append(T + (k + 1) * hf)
        Xs.append(X)
    Xs = np.array(Xs)
    times = np.array(times)

    def state_at(t):
        if t <= T:
            k = min(int(t / hl), nl - 1)
            return sl.expm(Af * (t - k * hl)) @ Xs[k]
        k = min(int((t - T) / hf), nf - 1)
        return sl.expm(Afree * (t - T - k * hf)) @ Xs[nl + k]

    def extreme(row, lo, hi, sub):
        """signed value of the largest |row . q| over samples lo..hi, refined."""
        vals = Xs[lo:hi + 1, 0:n] @ row
        k = int(np.argmax(np.abs(vals)))
        best = vals[k]
        kk = lo + k
        a = times[max(kk - 1, lo)]
        bnd = times[min(kk + 1, hi)]
        if bnd > a:
            r = minimize_scalar(lambda t: -abs(state_at(t)[0:n] @ row - sub), bounds=(a, bnd),
                                method='bounded', options={'xatol': 1e-13})
            v = state_at(r.x)[0:n] @ row
            if abs(v) > abs(best):
                best = v
        return best

    out = {}
    for name, t in rows.items():
        steady = extreme(t, 0, nl, 0)
        vib = abs(extreme(t, nl + 1, nl + nf, 0))
        out[name] = (steady, vib)
    pr = pitch_row
    out['@pitch'] = (extreme(pr, 0, nl, 0), abs(extreme(pr, nl + 1, nl + nf, 0)))
    return out, weq, (np.sqrt(w2[el_idx]) / (2 * math.pi))
