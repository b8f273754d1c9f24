# Gradient-check problem (tests/test_objective.c): points in several frames and units in one at: list; x mirrored from the aircraft cg, z of every element from the upper cg, j, mass in lbm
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
name: "w1-mixed-at"
isolators:
  - type: bar
    name: V
    dir: z
    relative_to: upper_cg
    at: [{relative_to: datum, at: ["-12 in", "-12 in", "6 in"]}, ["1 ft", -1, -1], {relative_to: aircraft_cg, at: [1, 1, 0.5]}, [-1, 1, -1]]
    K: "8000 lbf/in"
    rho: -6
    j: 10
    weight: "5 lbf"
  - type: spring
    name: H
    dir: [1, 1, 0]
    at: [[-1, 1, 0.5], [1, -1, 0.5]]
    K: "40000 lbf/in"
  - type: spring
    name: G
    dir: [1, -1, 0]
    at: [[1, 1, 0.5], [-1, -1, 0.5]]
    K: "40000 lbf/in"
design:
  variables:
    - {name: xm, field: x, elements: "V-*", mirror: true, relative_to: aircraft_cg, bounds: ["6 in", "2 ft"]}
    - {name: z, field: z, elements: "*", relative_to: upper_cg, bounds: [-2, 0]}
    - {name: j, field: j, elements: "V-*", bounds: [0, 40]}
    - {name: M, field: mass, elements: "V-*", bounds: ["2 lbm", "10 lbm"]}
objective: {maximize: effectivity, at: 2N/rev, direction: pitch}
constraints:
  - {quantity: static_deflection, max: "0.10 in"}
  - {quantity: effectivity, at: [1/rev], directions: [pitch, x, z, y, roll], min: 0.70}
