# Household-A box (a small cardboard box, e.g. tea; no published size): 70 x 120 x 90 mm, 0.20 kg.
# Object frame: standing, z up, the 70 mm side along x.
mass: 0.20
rgba: [0.30, 0.45, 0.75, 1]
parts:
  - {shape: box, half_extents: [0.035, 0.060, 0.045]}
holdings:
  - name: bottom
    grip: support
    contact: [0, 0, -0.045]
    palm_normal: [0, 0, 1]
    fingers: [-1, 0, 0]
    standoff: 0.002
  - name: side
    grip: wrap_large
    object_rpy_deg: [0, 0, 90]
    contact: [-0.035, -0.015, 0.0]
    palm_normal: [1, 0, 0]
    fingers: [0, 1, 0]
    standoff: 0.003
  - name: top
    grip: wrap
    object_rpy_deg: [0, 0, 90]
    contact: [0, -0.01, 0.045]
    palm_normal: [0, 0, -1]
    fingers: [0, 1, 0]
    standoff: 0.003
