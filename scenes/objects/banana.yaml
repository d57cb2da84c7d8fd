# YCB 011 banana: 0.066 kg, about 36 mm thick and 190 mm long, curved. Four capsules along an arc of
# radius 0.15 m (tip to tip 0.20 m). Object frame: lying on a table, z up, length along x, bowing in y.
mass: 0.066
rgba: [0.93, 0.80, 0.20, 1]
parts:
  - {shape: capsule, from: [-0.0882, 0.0167, 0], to: [-0.0464, -0.0047, 0], radius: 0.014}
  - {shape: capsule, from: [-0.0464, -0.0047, 0], to: [0, -0.012, 0], radius: 0.018}
  - {shape: capsule, from: [0, -0.012, 0], to: [0.0464, -0.0047, 0], radius: 0.018}
  - {shape: capsule, from: [0.0464, -0.0047, 0], to: [0.0882, 0.0167, 0], radius: 0.014}
holdings:
  # contact: the point in front of the palm centre (object frame); palm_normal: palm z; fingers: palm x.
  - name: middle          # wrapped from above at the middle, lying across the robot's view, both ends free
    grip: wrap
    object_rpy_deg: [0, 0, 90]
    contact: [0, -0.057, 0]
    palm_normal: [0, 0, -1]
    fingers: [0, 1, 0]
    standoff: 0.021
  - name: end             # pinched at one end, pointing at the robot
    grip: pinch
    object_rpy_deg: [0, 0, 180]
    contact: [-0.158, 0.0167, 0]
    palm_normal: [0, 0, -1]
    fingers: [1, 0, 0]
    standoff: 0.03
  - name: below           # lying across the open palm
    grip: support
    object_rpy_deg: [0, 0, 90]
    contact: [0, -0.012, 0]
    palm_normal: [0, 0, 1]
    fingers: [0, 1, 0]
    standoff: 0.02
