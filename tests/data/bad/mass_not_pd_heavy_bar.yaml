# expect-status: ISO_ERR_SINGULAR
# expect-exit: 3
# expect-where: 0:0
# expect-cli-where: 23:3
# expect-key:
# expect-message: bar "DAVI-1 vert" adds M (rho^2 + j) = 1.89e+18 kg
# defect: bars of j = 1e18: the assembled mass matrix is not numerically positive definite; the message said only "dsygv info 22", without the bar or a location
isotune: 1
name: "Kaman 1968 case 1 (HS, RT, 2000 lb)"
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 2, speed: "413 rpm"}
aircraft:
  mass: "62.11 slug"
  inertia: {xx: 140, yy: 524, zz: 492}     # slug ft^2 about the aircraft cg
  parallel_axis: diagonal                  # the 1968 program: no products of inertia from cg offsets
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
    K: "95996.375 lbf/ft"                  # each, vertical and lateral; total 383985.5 lbf/ft over 4
    Kx: "5000000 lbf/ft"                   # each, longitudinal; total 20000000 lbf/ft over 4
    rho: -8
    j: 1e18
    weight: "4.1699 lbf"                   # printed total 16.6796 lb over 4
