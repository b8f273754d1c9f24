# Gradient-check problem (tests/test_objective.c): untuned davi2d: C and eta of the longitudinal springs (keys absent), eta, mass (log), j; y mirrored from the lower cg; z from the aircraft cg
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
name: "s06 davi2d untuned: C/eta on long (keys absent), eta vert+lat, mass, j, mirror y lower_cg, z aircraft_cg"
isolators:
  - type: davi2d
    name: DAVI
    relative_to: upper_cg
    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]
    K: "95996.375 lbf/ft"
    Kx: "500000 lbf/ft"
    rho: -8
    j: 27
    weight: "9 lbf"
design:
  variables:
    - {name: Cx, field: C, elements: ["DAVI-* long"], bounds: [0, 300]}
    - {name: etax, field: eta, elements: ["DAVI-* long"], bounds: [0, 0.2]}
    - {name: eta, field: eta, elements: ["DAVI-* vert", "DAVI-* lat"], bounds: [0, 0.05]}
    - {name: M, field: mass, elements: ["DAVI-* vert", "DAVI-* lat"], range: [0.5, 2], scale: log}
    - {name: j, field: j, elements: ["DAVI-* vert", "DAVI-* lat"], bounds: [10, 60]}
    - {name: ym, field: y, elements: ["DAVI-*"], mirror: true, relative_to: lower_cg, bounds: [0.5, 2]}
    - {name: z, field: z, elements: ["DAVI-*"], relative_to: aircraft_cg, bounds: [-1, 1.2]}
objective:
  - {maximize: effectivity, at: N/rev, direction: pitch}
constraints:
  - {quantity: static_deflection, max: "0.10 in"}
  - {quantity: isolator_weight, max: "50 lbf"}
  - {quantity: effectivity, at: [1/rev], directions: [pitch, x, z, y, roll], min: 0.9}
  - {quantity: effectivity, at: [N/rev], directions: [x, z], min: 3}
  - {quantity: effectivity, at: [3N/rev], directions: [y, roll], min: 1}
  - {quantity: natural_frequencies, min: 1.05, of: 1/rev}
