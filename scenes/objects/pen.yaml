# Household-A pen: 140 mm long, 11 mm across, 0.012 kg. Object frame: the pen's axis along z, tip on +z.
mass: 0.012
rgba: [0.10, 0.20, 0.60, 1]
parts:
  - {shape: cylinder, radius: 0.0055, half_length: 0.070}
holdings:
  - name: back            # pinched at the back end, the tip toward the robot
    grip: pinch
    object_rpy_deg: [0, -90, 0]
    contact: [0, 0, -0.145]
    palm_normal: [-1, 0, 0]
    fingers: [0, 0, 1]
    standoff: 0.02
  - name: middle          # pinched at the middle, lying across
    grip: pinch
    object_rpy_deg: [90, 0, 0]
    contact: [0.09, 0, 0]
    palm_normal: [0, -1, 0]
    fingers: [-1, 0, 0]
    standoff: 0.02
  - name: tip             # pinched near the tip, the back toward the robot
    grip: pinch
    object_rpy_deg: [0, 90, 0]
    contact: [0, 0, 0.145]
    palm_normal: [1, 0, 0]
    fingers: [0, 0, -1]
    standoff: 0.02
