# YUH-61A IRIS bench rig: one vertical unit between 700 lb and 2500 lb (a
# quarter of the rotor + transmission and of the airframe), 45,000 lb/in.
# Source: Boeing Vertol, IRIS for the BO-105 and YUH-61A, 1976. Published:
# TR 0.007 at the notch and TR 0.2 at 8/rev.
#
# ASSUMED (not in the paper): the rotor speed, 283 rpm (725 ft/s tip speed on
# the 49 ft rotor), so 4/rev = 18.87 Hz; a point-mass bar at R/r = -8 (the
# 1968 DAVI geometry); the loss factor 0.0134, which gives TR 0.007 at the
# notch (|TR| = eta / |1 - r + i eta|).
#
# DISCUSSED, not reproduced: TR(8/rev) = 0.2. For a single-notch unit tuned to
# 4/rev, TR(8/rev) = 3 / (4 r - 1) undamped, with r = D/mu = 1 + (M2 + M_B rho)/mu
# and mu = K / omega_4rev^2 = 38.4 slug fixed by the published spring. With
# R/r < 0 (every DAVI/IRIS bar here) r < 1 + M2/mu = 3.02, so TR(8/rev) > 0.27
# whatever the bar; this file gives 0.28. TR 0.2 needs r = 4: R/r = +2 with a
# 620 lb bar, or a rotor faster than 350 rpm. The check below asserts the bound.
isotune: 1
name: "YUH-61A IRIS bench rig, one vertical unit (45,000 lb/in) tuned to 4/rev"
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 4, speed: "283 rpm"}   # ASSUMED
bench:
  input: {weight: "700 lbf"}
  output: {weight: "2500 lbf"}
  unit:
    type: bar
    K: "45000 lbf/in"
    rho: -8                        # ASSUMED
    j: 0
    tune: 4/rev
    eta: 0.0134                    # ASSUMED (sets TR 0.007)
published:
  - figure: tr_at_notch
    value: 0.007
    tolerance: 0.0005
    source: "Boeing Vertol 1976: YUH-61A bench unit TR 0.007"
  - figure: tr_at
    at: 8/rev
    min: 0.27
    source: "Boeing Vertol 1976 prints 0.2 at 8/rev; with R/r < 0 the physics floor is 0.27 (header)"
