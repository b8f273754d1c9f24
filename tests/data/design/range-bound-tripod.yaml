# tests/test_opt_flags.sh: a 3-bar SI tripod whose Kf ends on its range
# bound (range [0.3, 1.05]): the --out spec must keep that bound.
isotune: 1
name: "A: 3-bar tripod SI"
units: si
rotor: {blades: 3, speed: "320 rpm"}
upper:
  mass: 900
  inertia: {xx: 150, yy: 220, zz: 90, xz: 12}
  cg: [0.1, 0.05, 1.4]
lower:
  mass: 3100
  inertia: {xx: 1800, yy: 7000, zz: 6500, xz: -150}
  cg: [0.3, -0.02, 0]
hub: [0.1, 0.05, 2.3]
response_point: [2.0, 0.5, -0.3]
isolators:
  - type: bar
    name: fwd
    dir: z
    at: [0.9, 0.0, 0.9]
    K: "4.0e6 N/m"
    rho: -5
    j: 3
    tune: N/rev
    eta: 0.02
  - type: bar
    name: aft
    dir: z
    at: [[-0.5, 0.6, 0.9], [-0.5, -0.7, 0.9]]
    K: "3.0e6 N/m"
    rho: -5
    j: 3
    tune: N/rev
    eta: 0.02
  - type: spring
    name: shear
    dir: x
    at: [[0.9, 0.0, 0.9], [-0.5, 0.6, 0.9], [-0.5, -0.7, 0.9]]
    K: "2.0e7 N/m"
    C: "500 N*s/m"
  - type: spring
    name: shear-y
    dir: y
    at: [[0.9, 0.0, 0.9], [-0.5, 0.6, 0.9], [-0.5, -0.7, 0.9]]
    K: "1.5e7 N/m"
design:
  variables:
    - {name: Kf, field: K, elements: [fwd], range: [0.3, 1.05], scale: log}
    - {name: Ka, field: K, elements: ["aft-*"], range: [0.3, 3], scale: log}
    - {name: rho, field: rho, elements: [fwd, "aft-*"], bounds: [-10, -2]}
objective: isolator_weight
constraints:
  - {quantity: static_deflection, max: "3 mm"}
  - {quantity: effectivity, at: [1/rev], directions: [z, pitch, roll], min: 0.9}
  - {quantity: effectivity, at: [N/rev], directions: [z], min: 5}
  - {quantity: natural_frequencies, min: 1.05, of: 1/rev}
