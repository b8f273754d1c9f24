# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 35:53
# expect-key: design.variables[0].elements
# expect-message: no isolator element matches "DAVI-* latt"
# defect: a misspelt pattern in an elements: list matched nothing and was ignored: C was designed on the vertical bars alone and check said ok
isotune: 1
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
name: "s01 davi2d: C, eta, tune (Hz), j, x mirror, y aircraft_cg"
isolators:
  - type: davi2d
    name: DAVI
    relative_to: upper_cg
    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]
    K: "95996.375 lbf/ft"
    Kx: "5000000 lbf/ft"
    C: "40 lbf*s/ft"
    eta: 0.03
    rho: -8
    j: 27
    tune: N/rev
design:
  variables:
    - {name: C, field: C, elements: ["DAVI-* vert", "DAVI-* latt"], bounds: ["10 lbf*s/ft", "200 lbf*s/ft"]}
    - {name: eta, field: eta, elements: ["DAVI-* lat"], bounds: [0.005, 0.1]}
    - {name: tune, field: tune, elements: ["DAVI-* vert", "DAVI-* lat"], bounds: [12, 16]}
    - {name: j, field: j, elements: ["DAVI-* vert", "DAVI-* lat"], range: [0.5, 1.5], scale: log}
    - {name: xm, field: x, elements: ["DAVI-*"], mirror: true, relative_to: upper_cg, bounds: [0.5, 2]}
    - {name: ym, field: y, elements: ["DAVI-*"], mirror: true, relative_to: aircraft_cg, bounds: ["6 in", "30 in"]}
objective:
  - {minimize: isolator_weight, weight: 1}
  - {maximize: effectivity, at: N/rev, direction: z, weight: 0.5}
constraints:
  - {quantity: static_deflection, max: "0.10 in"}
  - {quantity: effectivity, at: [1/rev], directions: [pitch, x, z, y, roll], min: 0.85}
  - {quantity: effectivity, at: [N/rev], directions: [z, pitch, x], min: 1.0}
  - {quantity: effectivity, at: [2N/rev], directions: [z, roll], min: 1.0}
  - {quantity: natural_frequencies, min: 1.05, of: 1/rev}
  - {quantity: frequency_separation, min: 0.05, of: 1/rev}
optimizer: {algorithm: "nlopt:LD_SLSQP", xtol_rel: 1e-10, ftol_rel: 1e-12, constraint_tol: 1e-6}
