# Household-A spoon: 180 mm long, bowl 50 x 36 mm, 0.040 kg. Bowl on +x. Object frame: lying, z up.
mass: 0.040
rgba: [0.78, 0.78, 0.80, 1]
parts:
  - {shape: box, half_extents: [0.065, 0.006, 0.002], pos: [-0.025, 0, 0]}
  - {shape: box, half_extents: [0.025, 0.018, 0.005], pos: [0.065, 0, 0]}
holdings:
  - name: handle          # pinched at the end of the handle, the bowl toward the robot
    grip: pinch
    object_rpy_deg: [0, 0, 180]
    contact: [-0.155, 0, 0.002]
    palm_normal: [0, 0, -1]
    fingers: [1, 0, 0]
    standoff: 0.02
  - name: bowl            # held by the bowl, the handle toward the robot
    grip: pinch
    contact: [0.16, 0, 0.005]
    palm_normal: [0, 0, -1]
    fingers: [-1, 0, 0]
    standoff: 0.02
  - name: middle          # pinched at the middle, lying across
    grip: pinch
    object_rpy_deg: [0, 0, 90]
    contact: [0, -0.09, 0.002]
    palm_normal: [0, 0, -1]
    fingers: [0, 1, 0]
    standoff: 0.02
