# Gradient-check and end-to-end problem (tests/test_objective.c, tests/test_cli.sh): the Kaman case 1 DAVIs and a vertical dual-frequency bar under the upper body, tuned by its notches to N/rev and 2N/rev with M3 given (its bar mass and K3 follow for every design, so both notches stay on their targets)
# Lightest isolators (bars + M3) with E_z(2N/rev) raised to 1.4 (1.36 at the start), the static deflection, 1/rev isolation, modes and travel held.
# Found (SLSQP, 18 evaluations, optimal): 55.255 lbf (start 30.49), E_z(2N/rev) active, lambda and M3 on their bounds; Ipopt the same.
isotune: 1
name: "Kaman case 1 DAVIs with a dual-frequency bar: lightest isolators with the 2N/rev response cut"
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 2, speed: "413 rpm"}
aircraft:
  mass: "62.11 slug"
  inertia: {xx: 140, yy: 524, zz: 492}     # slug ft^2 about the aircraft cg
  parallel_axis: diagonal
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
    K: "95996.375 lbf/ft"
    Kx: "5000000 lbf/ft"
    rho: -8
    j: 27
    tune: N/rev
  - type: dual_bar
    name: iris
    dir: z
    relative_to: upper_cg
    at: [0, 0, -1]
    K: "5000 lbf/in"
    rho: -4
    j: 0.5
    lambda: 3
    weight3: "2 lbf"
    notches: [N/rev, 2N/rev]
design:
  variables:
    - {name: rhoD, field: rho, elements: ["DAVI-* vert", "DAVI-* lat"], bounds: [-12, -4]}
    - {name: rhoI, field: rho, elements: [iris], bounds: [-8, -2]}
    - {name: KI, field: K, elements: [iris], range: [0.7, 2], scale: log}
    - {name: lam, field: lambda, elements: [iris], bounds: [1.5, 3.5]}
    - {name: M3, field: M3, elements: [iris], bounds: ["0.03 slug", "0.12 slug"], scale: log}
objective: isolator_weight
constraints:
  - {quantity: static_deflection, max: "0.05 in"}
  - {quantity: effectivity, at: [1/rev], directions: [pitch, x, z, y, roll], min: 0.85}
  - {quantity: effectivity, at: [2N/rev], directions: [z], min: 1.4}
  - {quantity: effectivity, at: [2N/rev], directions: [pitch], min: 1.3}
  - {quantity: natural_frequencies, min: 1.05, of: 1/rev}
  - {quantity: travel, max: "0.5 in", gust: 1.5, duration: "0.5 s"}
optimizer: {algorithm: "nlopt:LD_SLSQP", xtol_rel: 1e-10, ftol_rel: 1e-12, constraint_tol: 1e-6}
