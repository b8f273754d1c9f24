# Regression (issue 10): a bench design with no constraints at all (m = 0: a single bar has no
# reachability constraint). Under clang UBSan (pointer-overflow) no runtime error in load, optimize, --out.
isotune: 1
name: "bench bar, no constraints"
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 4, speed: "424 rpm"}
bench:
  input: {weight: "280 lbf"}
  output: {weight: "1000 lbf"}
  unit:
    type: bar
    name: iris
    K: "59210 lbf/in"
    rho: -4
    j: 0
    eta: 0.0354
    tune: 4/rev
design:
  variables:
    - {name: R_over_r, field: rho, elements: iris, bounds: [-8, -2]}
objective:
  - {maximize: bucket_width}
