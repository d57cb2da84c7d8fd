# Household-A toothpaste: a 100 ml tube, 190 mm long with its cap, 44 x 28 mm in section, 0.13 kg.
# Object frame: lying, z up, the cap on +x.
mass: 0.13
rgba: [0.92, 0.92, 0.96, 1]
parts:
  - {shape: box, half_extents: [0.085, 0.022, 0.014]}
  - {shape: cylinder, radius: 0.013, half_length: 0.010, pos: [0.095, 0, 0], rpy_deg: [0, 90, 0]}
holdings:
  - name: end             # pinched at the crimped end, the cap toward the robot
    grip: pinch
    object_rpy_deg: [0, 0, 180]
    contact: [-0.155, 0, 0.014]
    palm_normal: [0, 0, -1]
    fingers: [1, 0, 0]
    standoff: 0.02
  - name: middle          # wrapped from above at the middle, lying across
    grip: wrap
    object_rpy_deg: [0, 0, 90]
    contact: [0, -0.045, 0]
    palm_normal: [0, 0, -1]
    fingers: [0, 1, 0]
    standoff: 0.017
  - name: below           # lying along the open palm
    grip: support
    contact: [0, 0, -0.014]
    palm_normal: [0, 0, 1]
    fingers: [-1, 0, 0]
    standoff: 0.002
