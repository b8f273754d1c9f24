# Gradient-check problem (tests/test_objective.c): the Kaman case 1 DAVIs (damped, eta) with two dual-frequency bars tuned by their notches (N/rev and 2N/rev, M3 given), damped (eta, C and eta3, C3 > 0: the complex dA form)
# A vertical dual bar (rho, K, lambda, M3, eta3, x) and a longitudinal one (z: its pitch arm, lambda, M3, C); every aircraft quantity that reads them as a constraint.
isotune: 1
name: "two dual bars tuned by their notches in an aircraft (damped)"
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
    eta: 0.02
    tune: N/rev
  - type: dual_bar
    name: iris
    dir: z
    relative_to: upper_cg
    at: [0.2, 0, -1]
    K: "5000 lbf/in"
    eta: 0.03
    rho: -4
    j: 0.5
    lambda: 3
    weight3: "2 lbf"
    eta3: 0.05
    C3: "0.5 lbf*s/in"
    notches: [N/rev, 2N/rev]
  - type: dual_bar
    name: irisx
    dir: x
    relative_to: upper_cg
    at: [0, 0.3, -1.2]
    K: "8000 lbf/in"
    C: "2 lbf*s/in"
    rho: -5
    j: 1
    lambda: -0.5
    weight3: "3 lbf"
    eta3: 0.04
    notches: [N/rev, 2N/rev]
design:
  pivot_spacing: "3 in"
  variables:
    - {name: rhoD, field: rho, elements: ["DAVI-* vert", "DAVI-* lat"], bounds: [-12, -4]}
    - {name: rhoI, field: rho, elements: [iris], bounds: [-6, -2], j: uniform}
    - {name: KI, field: K, elements: [iris], range: [0.8, 1.25], scale: log}
    - {name: lam, field: lambda, elements: [iris], bounds: [2, 3.5]}
    - {name: M3, field: M3, elements: [iris], bounds: ["0.03 slug", "0.09 slug"]}
    - {name: eta3, field: eta3, elements: [iris], bounds: [0.01, 0.1]}
    - {name: etaI, field: eta, elements: [iris], bounds: [0.01, 0.1]}
    - {name: xI, field: x, elements: [iris], relative_to: upper_cg, bounds: ["-0.6 ft", "0.6 ft"]}
    - {name: zX, field: z, elements: [irisx], relative_to: upper_cg, bounds: ["-1.6 ft", "-0.8 ft"]}
    - {name: lamX, field: lambda, elements: [irisx], bounds: [-1, 0.5]}
    - {name: M3X, field: M3, elements: [irisx], bounds: ["0.05 slug", "0.15 slug"], scale: log}
    - {name: CX, field: C, elements: [irisx], bounds: ["0.5 lbf*s/in", "5 lbf*s/in"]}
objective:
  - {minimize: isolator_weight, weight: 1}
  - {maximize: effectivity, at: 2N/rev, direction: z, weight: 0.5}
  - {maximize: effectivity, at: N/rev, direction: x, weight: 0.2}
constraints:
  - {quantity: static_deflection, max: "0.10 in"}
  - {quantity: isolator_weight, max: "60 lbf"}
  - {quantity: effectivity, at: [1/rev], directions: [pitch, x, z, y, roll], min: 0.85}
  - {quantity: effectivity, at: [N/rev, 2N/rev], directions: [z, pitch, x], min: 1.0}
  - {quantity: natural_frequencies, min: 1.05, of: 1/rev}
  - {quantity: frequency_separation, min: 0.02, of: N/rev}
  - {quantity: travel, max: "0.5 in", gust: 1.5, duration: "0.5 s"}
  - {quantity: stroke, max: "1 in", load_factor: 2.5}
  - {quantity: bar_length, max: "40 in"}
  - {quantity: instability_margin, min: 0.05}
optimizer: {algorithm: "nlopt:LD_SLSQP", xtol_rel: 1e-10, ftol_rel: 1e-12, constraint_tol: 1e-6}
