# Household-A scissors, closed: 200 mm long, 0.082 kg (YCB 037). Blades on +x, the two finger rings
# modelled as one plate. Object frame: lying, z up.
mass: 0.082
rgba: [0.75, 0.20, 0.20, 1]
parts:
  - {shape: box, half_extents: [0.055, 0.008, 0.003], pos: [0.045, 0, 0]}
  - {shape: box, half_extents: [0.030, 0.040, 0.004], pos: [-0.030, 0, 0]}
holdings:
  - name: blades          # held by the closed blades, the handles toward the robot (the safe way)
    grip: pinch
    contact: [0.15, 0, 0.003]
    palm_normal: [0, 0, -1]
    fingers: [-1, 0, 0]
    standoff: 0.02
  - name: handles         # held by the rings, the blades toward the robot
    grip: pinch
    object_rpy_deg: [0, 0, 180]
    contact: [-0.125, 0, 0.004]
    palm_normal: [0, 0, -1]
    fingers: [1, 0, 0]
    standoff: 0.02
  - name: below           # lying on the open palm
    grip: support
    contact: [0, 0, -0.004]
    palm_normal: [0, 0, 1]
    fingers: [-1, 0, 0]
    standoff: 0.002
