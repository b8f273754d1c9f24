# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 33:78
# expect-key: design.variables[0].j
# expect-message: expected uniform
# defect: j: point on a rho variable said "links j to a rho variable", though it is one
isotune: 1
name: "t"
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 2, speed: "413 rpm"}
aircraft:
  mass: "62.11 slug"
  inertia: {xx: 140, yy: 524, zz: 492}
  parallel_axis: diagonal
upper:
  mass: "12.42 slug"
  inertia: {xx: 3.56, yy: 3.6, zz: 0.13}
  cg: [0, 0, 1.5]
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
design:
  variables:
    - {name: R, field: rho, elements: ["DAVI-* vert"], bounds: [-12, -2], j: point}
objective: isolator_weight
constraints:
  - {quantity: static_deflection, max: "0.10 in"}
  - {quantity: effectivity, at: [1/rev], directions: [pitch, x, z, y, roll], min: 0.90}
  - {quantity: natural_frequencies, min: 1.05, of: 1/rev}
optimizer: {algorithm: "nlopt:LD_SLSQP", xtol_rel: 1e-10, ftol_rel: 1e-12, constraint_tol: 1e-6}
