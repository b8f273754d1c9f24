# The model of tests/data/bad/mechanism_single_bar.yaml with the springs its
# mechanism message advises: x and y at the bar, z pairs at y = +-0.357 m and
# x = +-0.357 m, a y pair at x = +-0.357 m (all on the axis height 0.143 m).
# It has no mechanism (tests/test_cli.sh).
isotune: 1
units: si
rotor: {blades: 4, speed: 300}
upper: {mass: 500, inertia: {xx: 50, yy: 60, zz: 20}, cg: [0, 0, 1]}
lower: {mass: 3000, inertia: {xx: 2000, yy: 6000, zz: 5500}, cg: [0, 0, 0]}
hub: [0, 0, 2]
isolators:
  - {type: bar, dir: z, at: [0, 0, 0.5], K: 1e7, rho: -4, j: 0, tune: N/rev}
  - {type: spring, dir: x, at: [0, 0, 0.5], K: 1e7}
  - {type: spring, dir: y, at: [0, 0, 0.5], K: 1e7}
  - {type: spring, dir: z, at: [[0, 0.357, 0.143], [0, -0.357, 0.143]], K: 1e7}
  - {type: spring, dir: z, at: [[0.357, 0, 0.143], [-0.357, 0, 0.143]], K: 1e7}
  - {type: spring, dir: y, at: [[0.357, 0, 0.143], [-0.357, 0, 0.143]], K: 1e7}
