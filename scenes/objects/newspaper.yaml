# Household-A newspaper, folded to 290 x 220 x 12 mm, 0.25 kg (a tabloid of about 40 pages). Rigid here.
# Object frame: lying flat, z up, the long side along x.
mass: 0.25
rgba: [0.88, 0.88, 0.84, 1]
parts:
  - {shape: box, half_extents: [0.145, 0.110, 0.006]}
holdings:
  - name: edge            # pinched at the near edge, held out flat toward the robot
    grip: pinch
    contact: [0.215, 0, 0.006]
    palm_normal: [0, 0, -1]
    fingers: [-1, 0, 0]
    standoff: 0.02
  - name: below           # lying on the open palm
    grip: support
    contact: [0, 0, -0.006]
    palm_normal: [0, 0, 1]
    fingers: [-1, 0, 0]
    standoff: 0.002
  - name: upright         # standing on its edge, pinched at the bottom edge, facing the robot
    grip: pinch
    object_rpy_deg: [0, 90, 0]
    contact: [0.145, 0, 0]
    palm_normal: [-1, 0, 0]
    fingers: [0, 0, -1]
    standoff: 0.012
