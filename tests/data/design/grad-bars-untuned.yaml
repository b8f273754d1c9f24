# Gradient-check problem (tests/test_objective.c): untuned bars (mass, log range), rho, K; spring K as a total (log), C (log), K; z from the lower cg, x from the datum; notch_error + static_deflection; bar_length, stroke, travel, instability_margin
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
name: "s02 bars+springs, untuned mass (log), total K on springs, z lower_cg, x datum, bar_length, stroke, travel"
isolators:
  - type: bar
    name: vb
    dir: z
    relative_to: upper_cg
    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]
    K: "95996 lbf/ft"
    rho: -6
    j: 16.333
    weight: "6 lbf"
    eta: 0.02
  - type: spring
    name: sx
    dir: x
    relative_to: upper_cg
    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]
    K: "500000 lbf/ft"
    C: "100 lbf*s/ft"
  - type: spring
    name: sy
    dir: y
    relative_to: upper_cg
    at: [[0, 0, -1]]
    K: "400000 lbf/ft"
design:
  pivot_spacing: "0.25 ft"
  structure_weight_per_length: "1.5 lbf/ft"
  variables:
    - {name: M, field: mass, elements: ["vb-*"], range: [0.3, 3], scale: log}
    - {name: rho, field: rho, elements: ["vb-*"], bounds: [-10, -3]}
    - {name: Kv, field: K, elements: ["vb-*"], range: [0.5, 2]}
    - {name: Kx_total, field: K, elements: ["sx-*"], total: true, range: [0.2, 5], scale: log}
    - {name: Cx, field: C, elements: ["sx-*"], bounds: [10, 500], scale: log}
    - {name: Ky, field: K, elements: ["sy*"], range: [0.5, 2]}
    - {name: zl, field: z, elements: ["vb-*", "sx-*"], relative_to: lower_cg, bounds: [0, 2]}
    - {name: xd, field: x, elements: ["sy*"], relative_to: datum, bounds: [-0.5, 0.5]}
objective:
  - {minimize: notch_error, target: N/rev, element: vb-1}
  - {minimize: static_deflection, weight: 0.1}
constraints:
  - {quantity: static_deflection, max: "0.12 in"}
  - {quantity: isolator_weight, max: "60 lbf"}
  - {quantity: bar_length, max: "2.5 ft"}
  - {quantity: stroke, load_factor: 3, max: "2.5 in"}
  - {quantity: travel, max: "0.5 in", load_factor: 1, gust: 2, duration: "0.6 s"}
  - {quantity: instability_margin, min: 0.1}
  - {quantity: effectivity, at: [1/rev, 3N/rev], directions: [z, x, y], min: 0.8}
  - {quantity: natural_frequencies, min: 1.05, of: 1/rev}
