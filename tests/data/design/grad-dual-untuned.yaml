# Gradient-check problem (tests/test_objective.c): the Kaman case 1 DAVIs with a dual-frequency bar given by its mass, M3 and K3 (untuned: its notches move with the design), damped by eta3
# Variables on the dual bar's mass, M3, K, rho, j, lambda, eta3 and y; constraints on every aircraft quantity that reads it.
isotune: 1
name: "untuned dual bar (mass, M3, K3) in an aircraft"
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
    dir: [0.5, 0.3, 1]
    relative_to: upper_cg
    at: [0.8, 0.2, -1]
    K: "5000 lbf/in"
    rho: -4
    j: 0.5
    mass: "0.1 slug"
    lambda: 2.5
    M3: "0.06 slug"
    K3: "1500 lbf/in"
    eta3: 0.05
design:
  pivot_spacing: "3 in"
  variables:
    - {name: MI, field: mass, elements: [iris], bounds: ["0.05 slug", "0.2 slug"]}
    - {name: M3, field: M3, elements: [iris], bounds: ["0.03 slug", "0.09 slug"]}
    - {name: KI, field: K, elements: [iris], range: [0.8, 1.25], scale: log}
    - {name: rhoI, field: rho, elements: [iris], bounds: [-6, -2]}
    - {name: jI, field: j, elements: [iris], bounds: [0.1, 2]}
    - {name: lam, field: lambda, elements: [iris], bounds: [1.5, 3.5]}
    - {name: eta3, field: eta3, elements: [iris], bounds: [0.01, 0.1]}
    - {name: yI, field: y, elements: [iris], relative_to: upper_cg, bounds: ["-0.5 ft", "0.5 ft"]}
objective:
  - {minimize: isolator_weight, weight: 1}
  - {maximize: effectivity, at: 2N/rev, direction: z, weight: 0.5}
constraints:
  - {quantity: static_deflection, max: "0.10 in"}
  - {quantity: isolator_weight, max: "60 lbf"}
  - {quantity: effectivity, at: [1/rev], directions: [pitch, z, y, roll], min: 0.85}
  - {quantity: effectivity, at: [N/rev, 2N/rev], directions: [z, y, roll], min: 1.0}
  - {quantity: effectivity, at: [2N/rev], directions: [pitch], min: 1.0}
  - {quantity: natural_frequencies, min: 1.05, of: 1/rev}
  - {quantity: frequency_separation, min: 0.02, of: N/rev}
  - {quantity: travel, max: "0.5 in", gust: 1.5, duration: "0.5 s"}
  - {quantity: stroke, max: "1 in", load_factor: 2.5}
  - {quantity: bar_length, max: "40 in"}
  - {quantity: instability_margin, min: 0.05}
optimizer: {algorithm: "nlopt:LD_SLSQP", xtol_rel: 1e-10, ftol_rel: 1e-12, constraint_tol: 1e-6}
