# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 31:72
# expect-key: transient.eta_frequency
# expect-message: frequency must be positive
# defect: the frequency at which eta becomes viscous damping must be positive
isotune: 1
name: "Kaman 1968 case 33 (HT, RT, 2000 lb)"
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
    j: 27
    weight: "4.1699 lbf"                   # printed total 16.6796 lb over 4
transient: {input: sin2, duration: 0.6, load_factor: 3, eta_frequency: "0 Hz"}
