# Regression (issue 10, mutation test): bo105 with the rotor at 1e+30 rpm; the published effectivity
# at 4/rev printed "computed inf": now "unbounded".
# BO-105 with IRIS: four vertical antiresonant units under an H-frame and a
# fifth, lateral bar.
# Source: Boeing Vertol, IRIS for the BO-105 and YUH-61A, 1976 (bench figures
# in bo105-bench.yaml).
#
# ASSUMED (not in the paper): a 5,120 lb aircraft (4 x 280 lb rotor +
# transmission, 4 x 1000 lb airframe, as the bench rig); inertias scaled from
# the 1968 study's 6,500 lb aircraft; the H-frame's units 1.2 ft from the
# upper cg fore and aft, 1.0 ft to the sides, 1.0 ft below it; the bench
# rig's units (59,210 lb/in, R/r -4, j 0, eta 0.0354) tuned to 4/rev of
# 424 rpm; longitudinal H-frame stiffness 20,000 lb/in per corner; a lateral
# bar on 30,000 lb/in tuned to 4/rev.
isotune: 1
name: "BO-105 with IRIS: H-frame with four vertical units and a lateral bar"
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 4, speed: "1e+30 rpm"}
upper:
  weight: "1120 lbf"
  inertia: {xx: 40, yy: 45, zz: 6}            # ASSUMED, slug ft^2 about its own cg
  cg: [0, 0, 2.0]                             # ft above the airframe cg (ASSUMED)
lower:
  weight: "4000 lbf"
  inertia: {xx: 1000, yy: 3600, zz: 3300}     # ASSUMED
  cg: [0, 0, 0]
hub: [0, 0, 3.5]
isolators:
  - type: bar
    name: vertical
    dir: z
    relative_to: upper_cg
    at: [[1.2, 1.0, -1.0], [1.2, -1.0, -1.0], [-1.2, -1.0, -1.0], [-1.2, 1.0, -1.0]]
    K: "59210 lbf/in"
    rho: -4
    j: 0
    tune: 4/rev
    eta: 0.0354
  - type: spring
    name: hframe-x
    dir: x
    relative_to: upper_cg
    at: [[1.2, 1.0, -1.0], [1.2, -1.0, -1.0], [-1.2, -1.0, -1.0], [-1.2, 1.0, -1.0]]
    K: "20000 lbf/in"                         # ASSUMED
  - type: bar
    name: lateral
    dir: y
    relative_to: upper_cg
    at: [0, 0, -1.0]
    K: "30000 lbf/in"                         # ASSUMED
    rho: -4
    j: 0
    tune: 4/rev
    eta: 0.03
published:
  - figure: tr_at_notch
    element: vertical-1
    max: 0.1
    source: "the vertical units keep better than 10:1 at 4/rev in the aircraft"
  - figure: effectivity
    at: 4/rev
    direction: z
    min: 10
    source: "isolation at 4/rev in the vertical direction (E_z > 10)"
