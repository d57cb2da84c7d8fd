# YCB 003 cracker box: 0.411 kg, 60 x 158 x 210 mm. Object frame: standing, z up, the 60 mm thickness
# along x.
mass: 0.411
rgba: [0.80, 0.15, 0.12, 1]
parts:
  - {shape: box, half_extents: [0.030, 0.079, 0.105]}
holdings:
  - name: bottom          # standing on the open palm
    grip: support
    contact: [0, 0, -0.105]
    palm_normal: [0, 0, 1]
    fingers: [-1, 0, 0]
    standoff: 0.002
  - name: side            # palm on a large face, fingers round the edge facing the robot
    grip: wrap_large
    object_rpy_deg: [0, 0, 90]
    contact: [-0.030, -0.034, 0.03]
    palm_normal: [1, 0, 0]
    fingers: [0, 1, 0]
    standoff: 0.003
  - name: top             # hanging from the hand, held over its top
    grip: wrap
    object_rpy_deg: [0, 0, 90]
    contact: [0, -0.02, 0.105]
    palm_normal: [0, 0, -1]
    fingers: [0, 1, 0]
    standoff: 0.003
