# Regression (CI fuzz, session 13): the in-place tuned-spec writer with no value to replace
# called qsort(NULL, 0, ...) (UBSan: null pointer passed as argument 1, nonnull).
# Regression (issue 10): a bench dual-bar design with no constraints (the fuzzer's NULL pointer
# arithmetic; the automatic reachability constraint is the only one). Runs load, TR, optimize, reload.
isotune: 1
name: "BO-105 dual-frequency IRIS unit: widest 4/rev and 8/rev buckets under a weight limit"
units: imperial
gravity: "77.2 ft/s^2"
rotor: {blades: 4, speed: "424 rpm"}
bench:
  input: {weight: "280 lbf"}
  output: {weight: "1000 lbf"}
  unit:
    type: dual_bar
    name: iris
    K: "73844 lbf/in"
    rho: -4
    j: 0
    eta: 0.0354
    lambda: 3
    weight3: "12 lbf"
    eta3: 0.01
    notches: [4/rev, 8/rev]
design:
  variables:
    - {name: lambd62.149********************************************************** M3, field: M3, elements: iris, bounds: ["0.05 slug", "0.6 slug"]}
    - {name: R_over_r, field: rho, elements: iris, bounds: [-6, -2]}
objective:
  - {maximize: bucket_width}                 # both notches, summed
optimizer: {algorithm: "nlopt:LD_SLSQP", xtol_rel: 1e-10, ftol_rel: 1e-12, constraint_tol: 1e-6}
