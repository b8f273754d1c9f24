isotune: 1
# Four mounts all tilted the same way ([0.3, 0.2, 1]) on a symmetric
# aircraft: the vertical load pushes the upper body forward and sideways,
# so the longitudinal and lateral springs (which the z,pitch plane model
# leaves out) deflect more than the mounts, while the mounts themselves
# agree between the two models to 0.3 % (test_cli: transient warns).
name: "uniformly inclined mounts"
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 5, speed: "300 rpm"}
upper:
  weight: "1500 lbf"
  inertia: {xx: 60, yy: 70, zz: 15}
  cg: [0, 0, 2.2]
lower:
  weight: "6000 lbf"
  inertia: {xx: 1400, yy: 5200, zz: 4800}
  cg: [0, 0, 0]
hub: [0, 0, 4.0]
isolators:
  - {type: spring, name: V, dir: [0.3, 0.2, 1], relative_to: upper_cg, K: "40000 lbf/in",
     at: [[1.2, 1.0, -1.0], [1.2, -1.0, -1.0], [-1.2, -1.0, -1.0], [-1.2, 1.0, -1.0]]}
  - {type: spring, name: lat, dir: y, relative_to: upper_cg, at: [0, 0, -1.0], K: "25000 lbf/in"}
  - {type: spring, name: lon, dir: x, relative_to: upper_cg, at: [[0, 1, -1.0], [0, -1, -1]], K: "15000 lbf/in"}
