# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 34:11
# expect-key: bench.unit.tune
# expect-message: out of the range isotune accepts (1e-60 to 1e+60 rad/s)
# defect: issue 10: tune 1e308/rev gave an unlocated "bar tuning mass must be positive (got 0 kg)" from the bench rig
# BO-105 IRIS bench rig: one single-frequency metal antiresonant unit.
# Source: Boeing Vertol, IRIS (Improved Rotor Isolation System) for the BO-105
# and YUH-61A, 1976. Published: the metal unit tuned to 4/rev of 424 rpm
# (28.3 Hz) gives TR 0.03 at the notch (97 % isolation) and a bucket of
# 11.7 % at TR 0.1.
#
# ASSUMED (the paper gives none of these): the rig masses, a quarter of the
# BO-105's rotor + transmission (280 lb) and of its airframe (1000 lb); a
# point-mass bar (j = 0) at R/r = -4. With those, the undamped bucket width
# depends only on r = D/mu, D = M2 + M_B (rho^2 + j), mu = M_B [rho(rho-1) + j]
# (width ~ (r - 1)/10) and the loss factor: TR = ((1 - x) + i eta) /
# ((1 - r x) + i eta), x = (omega/omega_A)^2. TR(notch) = eta / |1 - r + i eta|
# = 0.03 and a damped bucket of 11.7 % together fix r = 2.179, eta = 0.0354,
# hence mu = 22.5 slug and K = omega_4rev^2 mu = 59,210 lb/in (a 36 lb bar).
isotune: 1
name: "BO-105 IRIS bench rig, single-frequency metal unit tuned to 4/rev"
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 4, speed: "424 rpm"}
bench:
  input: {weight: "280 lbf"}       # ASSUMED: quarter of rotor + transmission
  output: {weight: "1000 lbf"}     # ASSUMED: quarter of the airframe
  unit:
    type: bar
    K: "59210 lbf/in"              # ASSUMED (derived above from the 11.7 % bucket)
    rho: -4                        # ASSUMED
    j: 0                           # point-mass bar
    tune: 1e308/rev                    # 28.27 Hz
    eta: 0.0354                    # ASSUMED loss factor (sets TR 0.03 at the notch)
published:
  - figure: tr_at_notch
    value: 0.03
    tolerance: 0.002
    source: "Boeing Vertol 1976: BO-105 metal IRIS unit, TR 0.03 (97 % isolation) at 4/rev"
  - figure: bucket_width_fraction
    value: 0.117
    tolerance: 0.003
    source: "Boeing Vertol 1976: bucket width 11.7 % at TR 0.1"
