# A weight/deflection front whose softest point's travel exceeds its limit
# by time integration while the envelope the optimizer met is within it
# (test_cli: pareto exits 12, and `transient --dofs all` on that point's
# tuned spec confirms it). tests/data/cli/travel-exceeds.yaml with the
# middle pair a DAVI (the weight) and the front pair's rate a variable.
isotune: 1
name: "6 mounts with a DAVI pair: a Pareto front point whose travel exceeds by time integration"
units: imperial
gravity: "32.174 ft/s^2"
rotor: {blades: 5, speed: "180 rpm"}
upper:
  weight: "9000 lbf"
  inertia: {xx: 2500, yy: 3000, zz: 900}
  cg: [0, 0, 4]
lower:
  weight: "36000 lbf"
  inertia: {xx: 30000, yy: 160000, zz: 150000, xz: 4000}
  cg: [-1.2, 0.4, 0]
hub: [0.5, 0, 8]
isolators:
  - {type: spring, name: VF, dir: z, at: [[2.5, -2, 2.5], [2.5, 2, 2.5]], K: "200000 lbf/in"}
  - {type: davi2d, name: DM, at: [[0, -2.2, 2.0], [0, 2.2, 2.0]], K: "600000 lbf/in", Kx: "600000 lbf/in", rho: -8, j: 27, tune: N/rev}
  - {type: spring, name: VR, dir: z, at: [[-2.5, -2, 2.8], [-2.5, 2, 2.8]], K: "20000 lbf/in"}
  - {type: spring, name: LAT, dir: y, at: [[2.5, 0, 2.5], [-2.5, 0, 2.8]], K: "80000 lbf/in"}
  - {type: spring, name: LON, dir: -x, at: [[0, -2.2, 2.0], [0, 2.2, 2.0]], K: "20000 lbf/in"}
design:
  variables:
    - {name: R_over_r, field: rho, elements: ["DM-* vert", "DM-* lat"], bounds: [-12, -2], j: uniform}
    - {name: Kv, field: K, elements: ["VF-*"], range: [0.5, 2], scale: log}
objective: isolator_weight
constraints:
  - {quantity: travel, load_factor: 0, gust: 1, duration: "0.2 s", max: "0.023 in"}
