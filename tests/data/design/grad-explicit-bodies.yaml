# Gradient-check problem (tests/test_objective.c): explicit upper + lower with products of inertia, response point off the cg, tilted bars and springs, a 17 Hz harmonic, yaw effectivity, a cg-shift + mass condition
# Written for the design-variable review; the bundled problems do not exercise these fields.
isotune: 1
name: "s08 explicit bodies, combined complex excitation, response point, yaw, custom harmonic, conditions cg_shift"
units: si
rotor: {blades: 3, speed: "300 rpm"}
harmonics: ["1/rev", "N/rev", "2N/rev", "17 Hz"]
upper:
  mass: "1500 kg"
  inertia: {xx: 400, yy: 420, zz: 60, xz: 15}
  cg: [0.1, 0.05, 0.8]
lower:
  mass: "6000 kg"
  inertia: {xx: 15000, yy: 55000, zz: 52000, xy: 300}
  cg: [0, 0, 0]
hub: [0.1, 0.05, 1.3]
response_point: [2.0, 0.3, -0.2]
isolators:
  - type: bar
    name: V
    dir: z
    relative_to: upper_cg
    at: [[-0.9, -0.9, -0.6], [0.9, -0.9, -0.6], [0.9, 0.9, -0.6], [-0.9, 0.9, -0.6]]
    K: "3.0e6 N/m"
    eta: 0.03
    rho: -6
    j: 0
    tune: N/rev
  - type: bar
    name: S
    dir: [0.7, 0.7, 0.1]
    relative_to: upper_cg
    at: [[-0.9, 0.9, -0.6], [0.9, -0.9, -0.6]]
    K: "1.5e6 N/m"
    C: "500 N*s/m"
    rho: -4
    j: 1
    mass: "3 kg"
  - type: spring
    name: T
    dir: [0.7, -0.7, 0]
    relative_to: upper_cg
    at: [[0.9, 0.9, -0.6], [-0.9, -0.9, -0.6]]
    K: "1.5e6 N/m"
    eta: 0.08
design:
  conditions:
    - {name: nominal}
    - {name: shift, cg_shift: [0.2, -0.1, 0.05], lower_mass: "-500 kg"}
  variables:
    - {name: KV, field: K, elements: "V-*", range: [0.5, 2], scale: log}
    - {name: rhoV, field: rho, elements: "V-*", bounds: [-9, -3]}
    - {name: MS, field: mass, elements: "S-*", bounds: ["1 kg", "10 kg"], scale: log}
    - {name: jS, field: j, elements: "S-*", bounds: [0, 5]}
    - {name: CS, field: C, elements: "S-*", bounds: [0, 2000]}
    - {name: etaT, field: eta, elements: "T-*", bounds: [0.01, 0.2], scale: log}
    - {name: yS, field: y, elements: ["S-*", "T-*"], mirror: true, relative_to: upper_cg, bounds: [0.4, 1.5]}
    - {name: zall, field: z, elements: "*", relative_to: lower_cg, bounds: [0, 0.5]}
objective:
  - {maximize: effectivity, at: 17 Hz, direction: yaw, over: all, aggregate: worst}
  - {maximize: effectivity, at: N/rev, direction: roll, over: all, aggregate: weighted, weight: 0.5}
constraints:
  - {quantity: effectivity, at: [1/rev], directions: [x, y, z, roll, pitch, yaw], min: 0.5, over: all}
  - {quantity: effectivity, at: [2N/rev], directions: [z, pitch], min: 1.0}
  - {quantity: natural_frequencies, min: 1.1, of: 1/rev, over: all}
  - {quantity: static_deflection, max: "8 mm", over: all}
