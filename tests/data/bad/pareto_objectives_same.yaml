# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 59:17
# expect-key: study.pareto.objectives
# expect-message: objectives: the two quantities must differ
# defect: the validator's objectives error was placed at study.pareto, not at the key
#
# Kaman 1968 DAVI study, case 6: the weight / static-deflection trade with
# R/r free (-12 ... -2, uniform bar), against Table IX's R/r = -4 designs
# (pareto-case06-table9.yaml). Source: USAAVLABS TR 68-46 (Schuett, Kaman
# Aircraft, December 1968), Table IX.
# The model and the design are tune-case06.yaml's: variables R/r, K, Kx, z;
# exact tuning at N/rev. The sweep's limit on static deflection replaces the
# file's 0.10 in cap; every other 1968 criterion is kept. At the four
# Table IX deflections this front must weigh less than the printed designs.
#   isotune pareto problems/kaman1968/pareto-case06-free.yaml
#   isotune pareto problems/kaman1968/pareto-case06-free.yaml --points 51 --range "0.05 in:0.125 in"

isotune: 1
name: "Kaman 1968 case 6, weight-deflection trade (free R/r)"
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 4, speed: "297 rpm"}
aircraft:
  mass: "201.86 slug"
  inertia: {xx: 1478.8, yy: 5534.8, zz: 5196.8}  # slug ft^2 about the aircraft cg
  parallel_axis: diagonal                  # the 1968 program: no products of inertia from cg offsets
upper:
  mass: "40.37 slug"
  inertia: {xx: 37.6, yy: 38.03, zz: 1.37}
  cg: [0, 0, 2.5]                          # ft from the aircraft cg
hub: [0, 0, 3]
isolators:
  - type: davi2d
    name: DAVI
    relative_to: upper_cg
    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]
    K: "311994 lbf/ft"                     # each, vertical and lateral; total 1247976 lbf/ft over 4
    Kx: "10000000 lbf/ft"                  # each, longitudinal; total 40000000 lbf/ft over 4
    rho: -4
    j: 8.333
    tune: N/rev                            # exact tuning: the bar mass follows K, R/r and j
design:
  variables:
    - {name: R_over_r, field: rho, elements: ["DAVI-* vert", "DAVI-* lat"], bounds: [-12, -2], j: uniform}
    - {name: K, field: K, elements: ["DAVI-* vert", "DAVI-* lat"], range: [0.2, 5], scale: log}
    - {name: Kx, field: K, elements: ["DAVI-* long"], range: [0.2, 5], scale: log}
    - {name: z, field: z, elements: ["DAVI-*"], relative_to: upper_cg, bounds: [-3, 0]}
objective: isolator_weight                 # total bar weight (min)
constraints:                               # the 1968 criteria
  - {quantity: static_deflection, max: "0.10 in"}
  - {quantity: effectivity, at: [1/rev], directions: [pitch, x, z, y, roll], min: 0.90}
  - {quantity: effectivity, at: [N/rev], directions: [pitch, x], min: 1.0}
  - {quantity: effectivity, at: [2N/rev, 3N/rev, 4N/rev], directions: [pitch, x, z, y, roll], min: 1.0}
  - {quantity: natural_frequencies, min: 1.05, of: 1/rev}
optimizer: {algorithm: "nlopt:LD_SLSQP", xtol_rel: 1e-10, ftol_rel: 1e-12, constraint_tol: 1e-6}
study:
  pareto:                                  # the four Table IX deflections
    objectives: [static_deflection, static_deflection]
    range: ["0.050 in", "0.125 in"]
    points: 4
