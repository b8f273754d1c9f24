# expect-status: ISO_ERR_SINGULAR
# expect-exit: 3
# expect-where: 0:0
# expect-cli-where: 15:3
# expect-key:
# expect-message: roll (about the axis through (0, 0, 0.143) m), add springs along z offset from that axis along y, e.g. a pair at y = +-0.357 m from it
# defect: one z bar: the advice for roll was a y spring at the bar, which leaves y and roll free together (tests/data/cli/mechanism_advice_followed.yaml follows the new advice and solves)
isotune: 1
units: si
rotor: {blades: 4, speed: 300}
upper: {mass: 500, inertia: {xx: 50, yy: 60, zz: 20}, cg: [0, 0, 1]}
lower: {mass: 3000, inertia: {xx: 2000, yy: 6000, zz: 5500}, cg: [0, 0, 0]}
hub: [0, 0, 2]
isolators:
  - {type: bar, dir: z, at: [0, 0, 0.5], K: 1e7, rho: -4, j: 0, tune: N/rev}
