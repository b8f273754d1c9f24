#!/usr/bin/env python3
"""The numpy reference of the "Big outputs, fast" benchmark (issue 11,
bench/sweep_csv.sh): the work of `isotune sweep SPEC --from 1 --to 100
--points 100000 --csv`, vectorised, then numpy.savetxt of the 100,000 x 7
table, with numbers that round-trip (%.17g).

The modal data are the spec's 12 modes (6 rigid, and the 6 natural
frequencies `isotune modes --json` prints), with seeded modal coefficients
of the same shapes as the solver's: the arithmetic per point is the
solver's modal sum (src/solver.c, response_mags), so the time compares like
with like; the values are not isotune's (they need its internal modal
coefficients).

    python3 bench/sweep_numpy.py SPEC ISOTUNE OUT.csv

Measurement only: numpy is not a dependency of isotune or of its CI."""
import json
import subprocess
import sys
import time

import numpy as np


def main():
    spec, isotune, out = sys.argv[1], sys.argv[2], sys.argv[3]
    t0 = time.perf_counter()
    modes = json.loads(subprocess.run([isotune, "modes", spec, "--json"], check=True,
                                      capture_output=True, text=True).stdout)
    t_modes = time.perf_counter() - t0
    fn = np.array(modes["natural_frequencies_hz"])
    rng = np.random.default_rng(1968)
    n_rigid = 6
    lam = np.concatenate([np.zeros(n_rigid), (2 * np.pi * fn) ** 2])        # lambda_r
    nm = lam.size
    c = np.zeros(nm)                                                       # c_r
    k = 0.02 * lam                                                         # k_r = eta lambda_r
    a = rng.standard_normal((6, nm)) + 1j * rng.standard_normal((6, nm))   # a_dr
    h = np.abs(rng.standard_normal(6))                                     # |h_d|

    t1 = time.perf_counter()
    f = np.linspace(1.0, 100.0, 100000)
    w = 2 * np.pi * f
    w2 = w * w
    # o_d = |sum_r a_dr / (lambda_r - omega^2 + i(omega c_r + k_r))|
    g = 1.0 / (lam[None, :] - w2[:, None] + 1j * (w[:, None] * c[None, :] + k[None, :]))
    o = np.abs(g @ a.T)
    E = (h[None, :] / w2[:, None]) / o
    t2 = time.perf_counter()
    table = np.column_stack([f, E])
    np.savetxt(out, table, fmt="%.17g", delimiter=",",
               header="frequency_hz,E_x,E_y,E_z,E_roll,E_pitch,E_yaw", comments="")
    t3 = time.perf_counter()
    print("numpy %s: modes %.1f ms, sweep %.1f ms, savetxt %.1f ms, total in python %.1f ms"
          % (np.__version__, 1e3 * t_modes, 1e3 * (t2 - t1), 1e3 * (t3 - t2), 1e3 * (t3 - t0)))


if __name__ == "__main__":
    main()
