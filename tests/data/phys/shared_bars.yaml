# Independent-check spec: a hand-written two-dimensional DAVI (bar items V
# and L at the same points, L shares_mass_with V, point by point).
isotune: 1
units: si
rotor: {blades: 4, speed: "300 rpm"}
upper: {mass: 1000, inertia: {xx: 300, yy: 400, zz: 100}, cg: [0, 0, 1.5]}
lower: {mass: 4000, inertia: {xx: 3000, yy: 9000, zz: 8000}, cg: [0, 0, 0]}
hub: [0, 0, 3]
isolators:
  - {type: bar, name: V, dir: z, relative_to: upper_cg, at: [[1,1,-1],[1,-1,-1],[-1,-1,-1],[-1,1,-1]], K: 3e6, rho: -6, j: 2, tune: N/rev}
  - {type: bar, name: L, dir: [0, 1, 0], relative_to: upper_cg, at: [[1,1,-1],[1,-1,-1],[-1,-1,-1],[-1,1,-1]], K: 3e6, rho: -6, j: 2, tune: N/rev, shares_mass_with: V}
  - {type: spring, name: X, dir: x, relative_to: upper_cg, at: [[1,1,-1],[-1,-1,-1]], K: 3e7}
