# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 14:12
# expect-key: aircraft.inertia
# expect-message: the derived lower-body inertia (aircraft minus upper body, parallel axes) is not positive definite: xx=-24.9298 yy=485.47 zz=491.87 slug ft^2
# defect: imperial spec, the upper body's xx above the aircraft's: the derived lower-body xx is negative; the message gives it in slug ft^2 (the unit written), not kg m^2 (-33.80)
isotune: 1
name: units in error messages, negative derived lower-body inertia
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 2, speed: "413 rpm"}
aircraft:
  mass: "62.11 slug"
  inertia: {xx: "140 slug ft^2", yy: 524, zz: 492}
upper:
  mass: "12.42 slug"
  inertia: {xx: 130, yy: 3.6, zz: 0.13}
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
    weight: "4.1699 lbf"
