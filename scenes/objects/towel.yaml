# Household-A towel, folded: 220 x 150 x 40 mm, 0.25 kg. Rigid here (no cloth). Object frame: lying, z up.
mass: 0.25
rgba: [0.40, 0.70, 0.85, 1]
parts:
  - {shape: box, half_extents: [0.110, 0.075, 0.020]}
holdings:
  - name: below           # lying on the open palm
    grip: support
    contact: [0, 0, -0.020]
    palm_normal: [0, 0, 1]
    fingers: [-1, 0, 0]
    standoff: 0.002
  - name: edge            # pinched at the near edge, held out flat
    grip: pinch
    contact: [0.18, 0, 0.02]
    palm_normal: [0, 0, -1]
    fingers: [-1, 0, 0]
    standoff: 0.02
  - name: upright         # standing on its long edge, pinched at the bottom
    grip: pinch
    object_rpy_deg: [0, 90, 0]
    contact: [0.110, 0, 0]
    palm_normal: [-1, 0, 0]
    fingers: [0, 0, -1]
    standoff: 0.012
