# Gradient-check problem (tests/test_objective.c): untuned bars given I0 and r: mass, rho, x mirrored with a range; bar_length and stroke with the bar structure's weight
# Written for the design-variable review; the bundled problems do not exercise these fields.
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
name: "s09 bars with I0 + r, untuned: mass, j, rho variables; mirror x source form"
isolators:
  - type: bar
    name: vb
    dir: z
    relative_to: upper_cg
    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]
    K: "95996 lbf/ft"
    rho: -6
    I0: "0.2 slug ft^2"
    r: "0.25 ft"
    weight: "6 lbf"
    eta: 0.02
  - type: spring
    name: sx
    dir: x
    relative_to: upper_cg
    at: [[-1, -1, -1], [1, 1, -1]]
    K: "500000 lbf/ft"
  - type: spring
    name: sy
    dir: y
    relative_to: upper_cg
    at: [[-1, -1, -1], [1, 1, -1]]
    K: "400000 lbf/ft"
design:
  pivot_spacing: "0.25 ft"
  structure_weight_per_length: "2 lbf/ft"
  variables:
    - {name: M, field: mass, elements: ["vb-*"], range: [0.5, 2]}
    - {name: rho, field: rho, elements: ["vb-*"], bounds: [-9, -3]}
    - {name: xm, field: x, elements: ["vb-*"], mirror: true, relative_to: upper_cg, range: [0.5, 1.5]}
objective:
  - {maximize: effectivity, at: N/rev, direction: z}
constraints:
  - {quantity: bar_length, max: "2 ft"}
  - {quantity: stroke, load_factor: 2, max: "1 in"}
  - {quantity: isolator_weight, max: "40 lbf"}
  - {quantity: effectivity, at: [1/rev], directions: [z, pitch], min: 0.9}
