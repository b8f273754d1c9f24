# Four vertical springs only (imperial, ft): x, y and yaw are free. The
# mechanism message gives its axis points and offsets in ft (tests/test_cli.sh).
isotune: 1
name: springs
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 4, speed: "300 rpm"}
aircraft:
  mass: "200 slug"
  inertia: {xx: 1500, yy: 5500, zz: 5200}
  parallel_axis: diagonal
upper:
  mass: "40 slug"
  inertia: {xx: 38, yy: 38, zz: 1.4}
  cg: [0, 0, 2.5]
hub: [0, 0, 3]
isolators:
  - type: spring
    name: V
    relative_to: upper_cg
    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]
    dir: z
    K: "300000 lbf/ft"
