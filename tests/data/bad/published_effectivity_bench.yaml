# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 43:14
# expect-key: published[0].figure
# expect-message: effectivity is a figure of an aircraft spec
# defect: an effectivity figure in a bench spec passed check; solve computed NaN
# BO-105 IRIS bench rig with a dual-frequency unit: the single-frequency bar
# of bo105-bench.yaml carrying a second mass M3 on a spring K3, tuned to notch
# both 4/rev and 8/rev of 424 rpm (28.27 and 56.53 Hz).
# Source: Boeing Vertol, IRIS for the BO-105 and YUH-61A, 1976. Published:
# with the dual bar the 4/rev bucket is 12 % at TR 0.1 and the isolation at
# 8/rev is better than 10:1 (TR < 0.1).
#
# ASSUMED (not in the paper): the rig and main unit of bo105-bench.yaml
# (K 59,210 lb/in, R/r -4, j 0, eta 0.0354); M3 = 12 lb at lambda = l/r = 3
# (beyond the output pivot) with a loss factor 0.01 on K3. The bar mass and K3
# follow in closed form from the notch quadratic
#   M3 mu s^2 - [K M3 + K3 (mu + M3 lambda(lambda-1))] s + K K3 = 0
# with roots at the two targets (iso_dual_bar_tune). M3 and lambda were chosen
# by a scan so that the damped 4/rev bucket is 12 %; the same scan shows that
# lambda < 0 narrows the 4/rev bucket. On this rig M3 at the input pivot
# (lambda 0) gives no second notch: its zero cancels against the pole of the
# absorber on the held input. At the output pivot (lambda 1) it is a true zero.
isotune: 1
name: "BO-105 IRIS bench rig, dual-frequency unit tuned to 4/rev and 8/rev"
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 4, speed: "424 rpm"}
bench:
  input: {weight: "280 lbf"}       # ASSUMED, as bo105-bench.yaml
  output: {weight: "1000 lbf"}     # ASSUMED, as bo105-bench.yaml
  unit:
    type: dual_bar
    K: "59210 lbf/in"              # ASSUMED, as bo105-bench.yaml
    rho: -4
    j: 0
    eta: 0.0354
    lambda: 3                      # ASSUMED: M3 beyond the output pivot
    weight3: "12 lbf"              # ASSUMED
    eta3: 0.01                     # ASSUMED
    notches: [4/rev, 8/rev]        # bar mass and K3 derived
published:
  - {figure: effectivity, at: 4/rev, direction: z, min: 10}
