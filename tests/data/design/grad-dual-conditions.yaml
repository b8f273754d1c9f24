# Gradient-check problem (tests/test_objective.c): the Kaman case 1 DAVIs and a dual-frequency bar tuned by its notches (N/rev, 2N/rev; eta3 > 0: damped), under operating conditions (speed, lower_mass_fraction, lower_mass, cg_shift): model variants, worst-case and weighted items, a min_effectivity speed band
# Variables on the dual bar's rho, K, lambda, M3, eta3 and x, and the DAVIs' rho.
# A gradient check only: as an optimization it is infeasible (the DAVI roll mode at 13.0 Hz stays within 0.8 % of N/rev at the slow condition, below the 2 % separation asked).
isotune: 1
name: "dual bar tuned by its notches in an aircraft, under operating conditions"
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
    at: [0.2, 0, -1]
    K: "5000 lbf/in"
    rho: -4
    j: 0.5
    lambda: 3
    weight3: "2 lbf"
    eta3: 0.04
    notches: [N/rev, 2N/rev]
design:
  pivot_spacing: "3 in"
  conditions:
    - {name: nominal}
    - {name: slow, speed: 0.95}
    - {name: fuel, lower_mass_fraction: -0.12}
    - {name: aft, cg_shift: ["0.2 ft", 0, "0.05 ft"], weight: 0.5}
    - {name: heavy, lower_mass: "3 slug", cg_shift: ["-0.1 ft", "0.05 ft", 0], weight: 2}
  variables:
    - {name: rhoD, field: rho, elements: ["DAVI-* vert", "DAVI-* lat"], bounds: [-12, -4]}
    - {name: rhoI, field: rho, elements: [iris], bounds: [-6, -2]}
    - {name: KI, field: K, elements: [iris], range: [0.8, 1.25], scale: log}
    - {name: lam, field: lambda, elements: [iris], bounds: [2, 3.5]}
    - {name: M3, field: M3, elements: [iris], bounds: ["0.03 slug", "0.09 slug"]}
    - {name: eta3, field: eta3, elements: [iris], bounds: [0.01, 0.1]}
    - {name: xI, field: x, elements: [iris], relative_to: upper_cg, bounds: ["-0.6 ft", "0.6 ft"]}
objective:
  - {minimize: isolator_weight, weight: 1}
  - {maximize: effectivity, at: 2N/rev, direction: z, over: all, aggregate: worst, weight: 0.5}
  - {maximize: min_effectivity, at: 2N/rev, direction: z, speed_band: [0.95, 1.03], points: 5, weight: 0.2}
  - {minimize: static_deflection, over: [fuel, heavy], aggregate: weighted, weight: 0.2}
constraints:
  - {quantity: static_deflection, max: "0.10 in", over: all}
  - {quantity: isolator_weight, max: "60 lbf"}
  - {quantity: effectivity, at: [1/rev], directions: [pitch, z, roll], min: 0.85, over: all}
  - {quantity: effectivity, at: [2N/rev], directions: [z], min: 1.0, over: all, aggregate: weighted}
  - {quantity: natural_frequencies, min: 1.05, of: 1/rev, over: [nominal, slow, heavy]}
  - {quantity: frequency_separation, min: 0.02, of: N/rev, over: [slow, aft]}
  - {quantity: travel, max: "0.5 in", gust: 1.5, duration: "0.5 s", over: [heavy, fuel]}
  - {quantity: stroke, max: "1 in", load_factor: 2.5, over: [heavy]}
  - {quantity: instability_margin, min: 0.05, over: all}
optimizer: {algorithm: "nlopt:LD_SLSQP", xtol_rel: 1e-10, ftol_rel: 1e-12, constraint_tol: 1e-6}
