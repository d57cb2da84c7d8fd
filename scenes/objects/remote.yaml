# Household-A remote control: 180 x 48 x 22 mm, 0.12 kg with batteries. Object frame: lying, z up,
# length along x.
mass: 0.12
rgba: [0.12, 0.12, 0.14, 1]
parts:
  - {shape: box, half_extents: [0.090, 0.024, 0.011]}
holdings:
  - name: end             # pinched at the near end, pointing at the robot
    grip: pinch
    contact: [0.16, 0, 0.011]
    palm_normal: [0, 0, -1]
    fingers: [-1, 0, 0]
    standoff: 0.02
  - name: middle          # wrapped from above at the middle, lying across
    grip: wrap
    object_rpy_deg: [0, 0, 90]
    contact: [0, -0.045, 0]
    palm_normal: [0, 0, -1]
    fingers: [0, 1, 0]
    standoff: 0.014
  - name: below           # lying along the open palm
    grip: support
    contact: [0, 0, -0.011]
    palm_normal: [0, 0, 1]
    fingers: [-1, 0, 0]
    standoff: 0.002
