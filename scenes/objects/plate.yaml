# Household-A plate: a ceramic side plate, 220 mm across and 18 mm thick at the rim, 0.40 kg.
# Object frame: lying flat, z up.
mass: 0.40
rgba: [0.95, 0.95, 0.93, 1]
parts:
  - {shape: cylinder, radius: 0.110, half_length: 0.009}
holdings:
  - name: rim             # pinched at the near rim, held flat
    grip: pinch
    contact: [0.18, 0, 0.009]
    palm_normal: [0, 0, -1]
    fingers: [-1, 0, 0]
    standoff: 0.02
  - name: below           # carried on the open palm
    grip: support
    contact: [0, 0, -0.009]
    palm_normal: [0, 0, 1]
    fingers: [-1, 0, 0]
    standoff: 0.002
  - name: upright         # standing on its rim, pinched at the bottom, face toward the robot
    grip: pinch
    object_rpy_deg: [0, 90, 0]
    contact: [0.11, 0, 0]
    palm_normal: [-1, 0, 0]
    fingers: [0, 0, -1]
    standoff: 0.012
