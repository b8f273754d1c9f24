# Dual-frequency IRIS tuning problem (issue 4): the BO-105 dual-frequency
# bench unit of bo105-dual-bench.yaml, with its notches held on 4/rev and
# 8/rev by construction (the bar mass and K3 follow from the notch quadratic
# for every design), is re-designed to widen both buckets at TR 0.1 under a
# limit on the unit's weight (bar + M3).
#
# Variables: where M3 sits (lambda = l/r) and how heavy it is, and the bar's
# R/r (j of a point mass, 0). The main spring stays at 59,210 lb/in (the
# static deflection is fixed by the airframe). Objective: the sum of both
# bucket widths (max). Constraints: the unit's weight <= 20 lb (the start
# weighs 43.2 lb); TR at the 8/rev notch <= 0.1 (the paper's "better than
# 10:1"); and, added by isotune for every dual bar tuned by its notches, the
# targets stay reachable with a margin, 1 - 4 s1 s2 / B^2 >= 0.02 (the bar's
# own notch and the absorber's frequency apart; at 0 they meet at
# sqrt(s1 s2) and no design exists beyond).
# Found: buckets summing to 23.9 % (start 13.8 %), every algorithm within
# 0.01 % of the objective. Ipopt and multistart end optimal with R/r on its
# -8 bound and the weight and the reachability margin active; SLSQP (this
# file's) and MMA end feasible, not proven optimal (exit 8), at 15.9 and
# 17.9 lb: the objective is nearly flat in the weight there (docs/tuning.md).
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
constraints:
  - {quantity: isolator_weight, max: "20 lbf"}
  - {quantity: tr_at_notch, notch: 2, max: 0.1}
optimizer: {algorithm: "nlopt:LD_SLSQP", xtol_rel: 1e-10, ftol_rel: 1e-12, constraint_tol: 1e-6}
