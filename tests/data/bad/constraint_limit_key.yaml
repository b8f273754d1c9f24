# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 40:5
# expect-key: constraints[0].min
# expect-message: give min or max (the limit's key; this constraint has "limit")
# defect: a constraint limit written as limit: (it read only: give min or max)

isotune: 1
name: "UH-60-class aircraft, four DAVIs (tuning)"
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 4, speed: "258 rpm"}
aircraft:
  weight: "16800 lbf"
  inertia: {xx: 9878, yy: 36973, zz: 34715}   # slug ft^2 about the aircraft cg
  parallel_axis: diagonal
upper:
  weight: "3360 lbf"
  inertia: {xx: 251, yy: 254, zz: 9.14}
  cg: [0, 0, 2.5]                            # ft from the aircraft cg
hub: [0, 0, 3.5]
isolators:
  - type: davi2d
    name: DAVI
    relative_to: upper_cg
    at: [[-2, -2, -3], [2, -2, -3], [2, 2, -3], [-2, 2, -3]]
    K: "200000 lbf/ft"                       # each, vertical and lateral
    Kx: "80000 lbf/ft"                       # each, longitudinal
    rho: -3
    j: 5.3333                                # (1 - rho)^2 / 3: a uniform bar
    tune: N/rev
design:
  variables:
    - {name: R_over_r, field: rho, elements: ["DAVI-* vert", "DAVI-* lat"], bounds: [-12, -2], j: uniform}
    - {name: K, field: K, elements: ["DAVI-* vert", "DAVI-* lat"], range: [0.5, 3]}
    - {name: Kx, field: K, elements: ["DAVI-* long"], range: [0.5, 3]}
    - {name: z, field: z, elements: ["DAVI-*"], relative_to: upper_cg, bounds: [-3, 0]}
objective: isolator_weight
constraints:
  - {quantity: static_deflection, limit: "0.20 in"}
  - {quantity: effectivity, at: [1/rev], directions: [pitch, x, z, y, roll], min: 0.90}
  - {quantity: effectivity, at: [N/rev], directions: [pitch, x], min: 1.0}
  - {quantity: natural_frequencies, min: 1.05, of: 1/rev}
