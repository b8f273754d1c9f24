# Independent-check spec: dual_bar elements in an aircraft (explicit bodies,
# both with products of inertia), inclined dual bars, one dual bar with M3
# beyond the output pivot and one between the pivots, I0 + r on a plain bar,
# a combined complex hub load with a moment, 5 blades.
isotune: 1
name: "dual bars in an aircraft"
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 5, speed: "300 rpm"}
upper:
  weight: "1500 lbf"
  inertia: {xx: 60, yy: 70, zz: 15, xy: 2, yz: -3}
  cg: [0.2, 0, 2.2]
lower:
  weight: "6000 lbf"
  inertia: {xx: 1400, yy: 5200, zz: 4800, xz: 120}
  cg: [0.5, 0.1, 0]
hub: [0.3, 0, 4.0]
response_point: [-4, 1.5, -1]
excitation:
  force: [[100, 20], -30, [250, -40]]
  moment: ["500 lbf*ft", 0, [0, "-200 lbf ft"]]
harmonics: ["1/rev", "N/rev", "2N/rev", "9/rev"]
isolators:
  - type: dual_bar
    name: dv
    dir: [0.1, -0.2, 1]
    relative_to: upper_cg
    at: [[1.2, 1.0, -1.0], [1.2, -1.0, -1.0], [-1.2, -1.0, -1.0], [-1.2, 1.0, -1.0]]
    K: "40000 lbf/in"
    eta: 0.03
    C: "20 lbf*s/in"
    rho: -4
    j: 0.5
    mass: "0.9 slug"
    lambda: 3
    weight3: "10 lbf"
    K3: "9000 lbf/in"
    eta3: 0.01
    C3: "1 lbf*s/in"
  - type: dual_bar
    name: dl
    dir: y
    relative_to: upper_cg
    at: [0, 0, -1.0]
    K: "25000 lbf/in"
    rho: -3
    j: 0
    mass: "0.7 slug"
    lambda: 0.4
    M3: "0.2 slug"
    K3: "3000 lbf/in"
  - type: bar
    name: bx
    dir: x
    relative_to: upper_cg
    at: [[1.2, 1.0, -1.0], [-1.2, -1.0, -1.0]]
    K: "15000 lbf/in"
    rho: 2.5
    I0: "0.05 slug ft^2"
    r: "0.5 ft"
    mass: "0.3 slug"
