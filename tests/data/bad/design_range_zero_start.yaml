# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 33:91
# expect-key: design.variables[0].range
# expect-message: would fix x at 0; give bounds
# defect: range: [0.5, 2] on a coordinate that starts at 0 (isolators on the centre line) gave the bounds [0, 0]; the variable was silently fixed and optimize reported infeasible
isotune: 1
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 2, speed: "413 rpm"}
aircraft:
  mass: "62.11 slug"
  inertia: {xx: 140, yy: 524, zz: 492}
  parallel_axis: diagonal
upper:
  mass: "12.42 slug"
  inertia: {xx: 3.56, yy: 3.6, zz: 0.13}
  cg: [0, 0, 1.5]
hub: [0, 0, 2]
name: "p1-range-coord-zero"
isolators:
  - type: davi2d
    name: DAVI
    relative_to: upper_cg
    at: [[0, -1, -1], [0, 1, -1], [-1, 0, -1], [1, 0, -1]]
    K: "95996.375 lbf/ft"
    Kx: "500000 lbf/ft"
    rho: -8
    j: 27
    tune: N/rev
design:
  variables:
    - {name: x, field: x, elements: ["DAVI-1*", "DAVI-2*"], relative_to: upper_cg, range: [0.5, 2]}
objective: isolator_weight
constraints:
  - {quantity: static_deflection, max: "0.10 in"}
  - {quantity: effectivity, at: [1/rev], directions: [pitch, x, z, y, roll], min: 0.80}
