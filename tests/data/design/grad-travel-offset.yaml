# Gradient and value check of the travel and stroke quantities on an
# uneven layout:
# the 1968 case 1 bodies with the lower cg 0.3 ft aft and 0.1 ft left of
# the isolators' centre (explicit lower body), so the four DAVIs share the
# load unevenly and the lower body pitches and rolls under the hub load.
# Each element's travel and each bar's stroke take its own deflection
# (docs/physics.md, "Design quantities"); test_objective checks it against the transient module's held
# ramp, and every gradient against finite differences.
isotune: 1
name: "travel on an offset cg (gradient check)"
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 2, speed: "413 rpm"}
upper:
  mass: "12.42 slug"
  inertia: {xx: 3.56, yy: 3.6, zz: 0.13}
  cg: [0, 0, 1.5]
lower:
  mass: "49.69 slug"
  inertia: {xx: 101.5, yy: 485.5, zz: 491.9}
  cg: [0.3, -0.1, -0.375]
hub: [0, 0, 2]
isolators:
  - type: davi2d
    name: DAVI
    relative_to: upper_cg
    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]
    K: "95996.375 lbf/ft"
    Kx: "500000 lbf/ft"
    rho: -8
    j: 27
    tune: N/rev
design:
  variables:
    - {name: R_over_r, field: rho, elements: ["DAVI-* vert", "DAVI-* lat"], bounds: [-12, -2], j: uniform}
    - {name: K, field: K, elements: ["DAVI-* vert", "DAVI-* lat"], range: [0.2, 5], scale: log}
    - {name: Kx, field: K, elements: ["DAVI-* long"], range: [0.2, 5], scale: log}
    - {name: z, field: z, elements: ["DAVI-*"], relative_to: upper_cg, bounds: [-3, 0]}
    - {name: x1, field: x, elements: ["DAVI-1 *"], relative_to: upper_cg, bounds: [-2, 0]}
objective:
  - {minimize: isolator_weight}
constraints:
  - {quantity: travel, load_factor: 1.0, gust: 3.0, duration: "0.6 s", max: "0.5 in"}
  - {quantity: stroke, load_factor: 2.0, max: "2 in"}
optimizer: {algorithm: "nlopt:LD_SLSQP"}
