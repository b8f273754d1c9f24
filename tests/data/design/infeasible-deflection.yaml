# An infeasible tuning problem (tests/test_cli.sh): problems/kaman1968/tune-case01.yaml
# with its static deflection limit at 0.005 in, below what any design within the
# bounds reaches (the stiffest K, 5 x the 1968 value, gives 0.0100 in: the least
# max violation is 1, scaled). With optimizer.feasibility_phase 0, SLSQP stops on
# NLOPT_ROUNDOFF_LIMITED (it was reported "failed", exit 6) where MMA and Ipopt
# report infeasible: the violation is stationary there (K on its upper bound), so
# every algorithm now reports infeasible (exit 5).

isotune: 1
name: "Kaman 1968 case 1 tuning, an unreachable static deflection"
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 2, speed: "413 rpm"}
aircraft:
  mass: "62.11 slug"
  inertia: {xx: 140, yy: 524, zz: 492}     # slug ft^2 about the aircraft cg
  parallel_axis: diagonal                  # the 1968 program: no products of inertia from cg offsets
upper:
  mass: "12.42 slug"
  inertia: {xx: 3.56, yy: 3.6, zz: 0.13}
  cg: [0, 0, 1.5]                          # ft from the aircraft cg
hub: [0, 0, 2]
isolators:
  - type: davi2d
    name: DAVI
    relative_to: upper_cg
    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]
    K: "95996.375 lbf/ft"                  # each, vertical and lateral; total 383985.5 lbf/ft over 4
    Kx: "5000000 lbf/ft"                   # each, longitudinal; total 20000000 lbf/ft over 4
    rho: -8
    j: 27
    tune: N/rev                            # exact tuning: the bar mass follows K, R/r and j
design:
  variables:
    - {name: R_over_r, field: rho, elements: ["DAVI-* vert", "DAVI-* lat"], bounds: [-12, -2], j: uniform}
    - {name: K, field: K, elements: ["DAVI-* vert", "DAVI-* lat"], range: [0.2, 5], scale: log}
    - {name: Kx, field: K, elements: ["DAVI-* long"], range: [0.2, 5], scale: log}
    - {name: z, field: z, elements: ["DAVI-*"], relative_to: upper_cg, bounds: [-3, 0]}
objective: isolator_weight                 # total bar weight (min)
constraints:                               # the 1968 criteria
  - {quantity: static_deflection, max: "0.005 in"}
  - {quantity: effectivity, at: [1/rev], directions: [pitch, x, z, y, roll], min: 0.90}
  - {quantity: effectivity, at: [N/rev], directions: [pitch, x], min: 1.0}
  - {quantity: effectivity, at: [2N/rev, 3N/rev, 4N/rev], directions: [pitch, x, z, y, roll], min: 1.0}
  - {quantity: natural_frequencies, min: 1.05, of: 1/rev}
optimizer: {algorithm: "nlopt:LD_SLSQP", feasibility_phase: 0, xtol_rel: 1e-10, ftol_rel: 1e-12, constraint_tol: 1e-6}
