# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 25:15
# expect-key: bench.unit.absorber
# expect-message: chooses the root of a bar tuned by its notches
# defect: absorber: on a dual bar without notches: was reported as an unknown key while the message listed it
isotune: 1
name: "t"
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 4, speed: "424 rpm"}
bench:
  input: {weight: "280 lbf"}
  output: {weight: "1000 lbf"}
  unit:
    type: dual_bar
    K: "59210 lbf/in"
    rho: -4
    j: 0
    eta: 0.0354
    lambda: 3
    weight3: "12 lbf"
    K3: "1000 lbf/in"
    mass: 0.5
    absorber: below
