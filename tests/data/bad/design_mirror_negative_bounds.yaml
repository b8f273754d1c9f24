# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 33:95
# expect-key: design.variables[0].bounds
# expect-message: with mirror: true the value is a distance
# defect: a mirrored coordinate took negative bounds; optimize then reported the "distance" -0.154 ft as optimal and moved every element to the other side (DAVI-1 from x = -1 ft to +0.154 ft), against "each element keeps the sign it starts with"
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
name: "q1-mirror-neg"
isolators:
  - type: davi2d
    name: DAVI
    relative_to: upper_cg
    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]
    K: "95996.375 lbf/ft"
    Kx: "500000 lbf/ft"
    rho: -8
    j: 27
    tune: N/rev
design:
  variables:
    - {name: xm, field: x, elements: ["DAVI-*"], mirror: true, relative_to: upper_cg, bounds: [-1, 2]}
objective: {maximize: effectivity, at: 2N/rev, direction: pitch}
constraints:
  - {quantity: static_deflection, max: "0.10 in"}
  - {quantity: effectivity, at: [1/rev], directions: [pitch, x, z, y, roll], min: 0.70}
