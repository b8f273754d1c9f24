# Independent-check spec: 5 isolators, inclined directions (not unit length),
# products of inertia on both bodies, hub and response point far from the cgs,
# lower cg off the origin, viscous and structural damping, 3 blades.
isotune: 1
name: "inclined six"
units: si
rotor: {blades: 3, speed: "320 rpm"}
upper:
  mass: "900 kg"
  inertia: {xx: 300, yy: 420, zz: 150, xy: 12, xz: -25, yz: 8}
  cg: [0.4, -0.1, 1.8]
lower:
  mass: "3500 kg"
  inertia: {xx: 2500, yy: 9000, zz: 8200, xy: -150, xz: 400, yz: 60}
  cg: [-0.6, 0.05, -0.3]
hub: [0.7, 0.2, 3.1]
response_point: [3.5, -0.8, -0.9]
isolators:
  - type: bar
    name: fwd
    dir: [0.3, 0, 0.95]
    at: [[1.1, 0.7, 1.0], [1.1, -0.7, 1.0]]
    K: "4.0e6 N/m"
    C: "800 N*s/m"
    eta: 0.02
    rho: -5
    j: 2.5
    tune: N/rev
  - type: bar
    name: aft
    dir: [-0.3, 0.1, 0.95]
    at: [[-0.5, 0.7, 0.9], [-0.5, -0.7, 0.9]]
    K: "3.0e6 N/m"
    eta: 0.03
    rho: -6
    j: 0
    mass: "6 kg"
  - type: spring
    name: lat
    dir: [0.2, 1, -0.1]
    at: [[0.3, 0, 1.2], [-0.4, 0.1, 0.6]]
    K: "2.0e6 N/m"
    C: "1500 N*s/m"
