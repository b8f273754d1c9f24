# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 49:55
# expect-key: design.variables[4].bounds
# expect-message: notch targets become unreachable: at a worst corner of its box, lambda = 3.5, M3 = 0.2 slug
# defect: bounds on a dual bar tuned by its notches reaching designs whose targets have no real bar and absorber
# frequencies (B < 2 sqrt(s1 s2)) passed check, and every such evaluation failed to build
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
    - {name: M3, field: M3, elements: [iris], bounds: ["0.03 slug", "0.2 slug"], scale: log}
objective: isolator_weight
constraints:
  - {quantity: static_deflection, max: "0.05 in"}
  - {quantity: effectivity, at: [1/rev], directions: [pitch, x, z, y, roll], min: 0.85}
  - {quantity: effectivity, at: [2N/rev], directions: [z], min: 1.4}
  - {quantity: effectivity, at: [2N/rev], directions: [pitch], min: 1.3}
  - {quantity: natural_frequencies, min: 1.05, of: 1/rev}
  - {quantity: travel, max: "0.5 in", gust: 1.5, duration: "0.5 s"}
optimizer: {algorithm: "nlopt:LD_SLSQP", xtol_rel: 1e-10, ftol_rel: 1e-12, constraint_tol: 1e-6}
