# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 52:60
# expect-key: design.variables[4].bounds
# expect-message: lambda = 0.5, K3 = 300000 lbf/ft and K = 54000 lbf/ft: absorber below is impossible
# a dual bar tuned by its notches with K3 given (K3 = 5 K) and absorber: below; its lambda bounds hold 1/2,
# where (with K at its lower bound) c K3 / K = -1.39 <= -1 leaves one positive root, with the absorber above: no design there builds
isotune: 1
name: "dual bar tuned by its notches with K3 given, in an aircraft"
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
    lambda: 0.2
    K3: "25000 lbf/in"
    absorber: below
    eta3: 0.03
    notches: [N/rev, 2N/rev]
design:
  pivot_spacing: "3 in"
  variables:
    - {name: rhoD, field: rho, elements: ["DAVI-* vert", "DAVI-* lat"], bounds: [-12, -4]}
    - {name: rhoI, field: rho, elements: [iris], bounds: [-6, -2]}
    - {name: KI, field: K, elements: [iris], range: [0.9, 1.25], scale: log}
    - {name: jI, field: j, elements: [iris], bounds: [0.1, 2]}
    - {name: lam, field: lambda, elements: [iris], bounds: [0.1, 0.8]}
    - {name: eta3, field: eta3, elements: [iris], bounds: [0.01, 0.1]}
    - {name: xI, field: x, elements: [iris], relative_to: upper_cg, bounds: ["-0.6 ft", "0.6 ft"]}
objective:
  - {minimize: isolator_weight, weight: 1}
  - {maximize: effectivity, at: 2N/rev, direction: z, weight: 0.5}
constraints:
  - {quantity: static_deflection, max: "0.10 in"}
  - {quantity: isolator_weight, max: "60 lbf"}
  - {quantity: effectivity, at: [1/rev], directions: [pitch, x, z, y, roll], min: 0.85}
  - {quantity: effectivity, at: [N/rev, 2N/rev], directions: [z, pitch], min: 1.0}
  - {quantity: natural_frequencies, min: 1.05, of: 1/rev}
  - {quantity: frequency_separation, min: 0.02, of: N/rev}
  - {quantity: travel, max: "0.5 in", gust: 1.5, duration: "0.5 s"}
  - {quantity: stroke, max: "1 in", load_factor: 2.5}
  - {quantity: bar_length, max: "40 in"}
  - {quantity: instability_margin, min: 0.05}
optimizer: {algorithm: "nlopt:LD_SLSQP", xtol_rel: 1e-10, ftol_rel: 1e-12, constraint_tol: 1e-6}
