# Damped aircraft tuning problem (issue 4): yuh61a.yaml (four vertical IRIS
# units with a 0.0134 loss factor, elastomeric legs with 0.1) with the
# vertical units' spring rate and loss factor and the lateral bar's spring
# rate as variables; the bars stay tuned to 4/rev. Minimise the bar weight
# with E_z(4/rev) >= 30, E(1/rev) >= 0.85 in z, pitch and roll and every mode
# above 1.05 x 1/rev. It exercises the damped (complex) path of the exact
# gradients: K(1 + i eta) with eta as a variable.
isotune: 1
name: "YUH-61A with IRIS: lightest damped units for E_z(4/rev) >= 30"
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 4, speed: "283 rpm"}          # ASSUMED
upper:
  weight: "2800 lbf"
  inertia: {xx: 120, yy: 130, zz: 20}         # ASSUMED, slug ft^2 about its own cg
  cg: [0, 0, 2.5]                             # ft above the airframe cg (ASSUMED)
lower:
  weight: "10000 lbf"
  inertia: {xx: 3000, yy: 12000, zz: 11000}   # ASSUMED (1968 case 7 scaling)
  cg: [0, 0, 0]
hub: [0, 0, 5]
isolators:
  - type: bar
    name: vertical
    dir: z
    relative_to: upper_cg
    at: [[1.5, 1.5, -1.5], [1.5, -1.5, -1.5], [-1.5, -1.5, -1.5], [-1.5, 1.5, -1.5]]
    K: "45000 lbf/in"
    rho: -8
    j: 0
    tune: 4/rev
    eta: 0.0134
  - type: spring
    name: leg-x
    dir: x
    relative_to: upper_cg
    at: [[1.5, 1.5, -1.5], [1.5, -1.5, -1.5], [-1.5, -1.5, -1.5], [-1.5, 1.5, -1.5]]
    K: "15000 lbf/in"                         # ASSUMED
    eta: 0.1
  - type: bar
    name: lateral
    dir: y
    relative_to: upper_cg
    at: [0, 0, -1.5]
    K: "16000 lbf/in"                         # the four 4,000 lb/in legs
    rho: -8
    j: 0
    tune: 4/rev
    eta: 0.1
design:
  variables:
    - {name: K_vert, field: K, elements: ["vertical-*"], range: [0.5, 1.5], scale: log}
    - {name: eta_vert, field: eta, elements: ["vertical-*"], bounds: [0.005, 0.05]}
    - {name: K_lat, field: K, elements: [lateral], range: [0.5, 2], scale: log}
objective: isolator_weight
constraints:
  - {quantity: effectivity, at: [4/rev], directions: [z], min: 30}
  - {quantity: effectivity, at: [1/rev], directions: [z, pitch, roll], min: 0.85}
  - {quantity: natural_frequencies, min: 1.05, of: 1/rev}
optimizer: {algorithm: "nlopt:LD_SLSQP", xtol_rel: 1e-10, ftol_rel: 1e-12, constraint_tol: 1e-6}
