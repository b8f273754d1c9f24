# Independent-check spec: five davi2d isolators on a pentagon (no symmetry
# about x), bars given by weight, C and eta on the bars and on the
# longitudinal springs, the hub ahead of and beside the upper cg, 5 blades,
# the 1968 form with full parallel axes and the aircraft cg at the datum.
isotune: 1
name: "five DAVIs on a pentagon"
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 5, speed: "350 rpm"}
aircraft:
  weight: "9000 lbf"
  inertia: {xx: 3100, yy: 11000, zz: 10200, xz: 250}
upper:
  weight: "1900 lbf"
  inertia: {xx: 95, yy: 100, zz: 12}
  cg: [0.3, 0, 2.0]
hub: [0.5, 0.2, 3.4]
isolators:
  - type: davi2d
    name: P
    relative_to: upper_cg
    at: [[1.6, 0, -1.2], [0.49, 1.52, -1.2], [-1.29, 0.94, -1.2], [-1.29, -0.94, -1.2], [0.49, -1.52, -1.2]]
    K: "30000 lbf/in"
    C: "15 lbf*s/in"
    eta: 0.02
    Kx: "300000 lbf/in"
    Cx: "40 lbf*s/in"
    eta_x: 0.01
    rho: -5
    j: 12
    weight: "3.4 lbf"
