# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 9:11
# expect-key: rotor.blades
# expect-message: need at least 2 blades (got 1)
# defect: a lag damper (ground-resonance input) on a one-bladed rotor (two blades: Floquet)
isotune: 1
rotor:
  blades: 1
  speed: "413 rpm"
  blade: {mass: "0.9 slug", hinge_offset: "0.5 ft", cg_from_hinge: "6 ft", inertia: "48 slug ft^2", lag_damper: "60 lbf ft s/rad"}
units: imperial
gravity: "32.2 ft/s^2"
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
    rho: -6
    j: 16.333
    weight: "3.145 lbf"                    # printed total 12.58 lb over 4
