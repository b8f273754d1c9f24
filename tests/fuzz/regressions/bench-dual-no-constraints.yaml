# Regression (issue 10): a bench dual-bar design with no constraints (the fuzzer's NULL pointer
# arithmetic; the automatic reachability constraint is the only one). Runs load, TR, optimize, reload.
isotune: 1
name: "BO-105 dual-frequency IRIS unit: widest 4/rev and 8/rev buckets under a weight limit"
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 4, speed: "424 rpm"}
bench:
  input: {weight: "280 lbf"}
  output: {weight: "1000 lbf"}
  unit:
    type: dual_bar
    name: iris
    K: "59210 lbf/in"
    rho: -4
    j: 0
    eta: 0.0354
    lambda: 3
    weight3: "12 lbf"
    eta3: 0.01
    notches: [4/rev, 8/rev]
design:
  variables:
    - {name: lambda, field: lambda, elements: iris, bounds: [1.5, 6]}
    - {name: M3, field: M3, elements: iris, bounds: ["0.05 slug", "0.6 slug"]}
    - {name: R_over_r, field: rho, elements: iris, bounds: [-8, -2]}
objective:
  - {maximize: bucket_width}                 # both notches, summed
optimizer: {algorithm: "nlopt:LD_SLSQP", xtol_rel: 1e-10, ftol_rel: 1e-12, constraint_tol: 1e-6}
