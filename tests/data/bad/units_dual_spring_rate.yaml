# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 23:15
# expect-key: bench.unit.absorber
# expect-message: with K3 = 154.17 lbf/in, lambda = 2, K = 571.01 lbf/in: c K3 / K = 0.54 exceeds
# defect: imperial bench (issue 7's rig in lbf/in): absorber below impossible; the spring rates K and K3 are given in lbf/in as written, not N/m (100000, 27000)
isotune: 1
name: units in error messages, dual bar spring rates
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 4, speed: "150 rpm"}
bench:
  input: {mass: "6.85 slug"}
  output: {mass: "34.26 slug"}
  unit:
    type: dual_bar
    K: "571.0147 lbf/in"
    rho: -4
    j: 0
    lambda: 2
    K3: "154.17397 lbf/in"
    notches: ["10 Hz", "20 Hz"]
    absorber: below
