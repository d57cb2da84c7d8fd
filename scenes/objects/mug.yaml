# Household-A mug: 82 mm across, 95 mm tall, 0.118 kg (the YCB 025 mug's mass). A 6 mm wall of eight
# boxes, a base and a three-capsule handle on +x, so the rim and the handle are graspable.
# Object frame: standing, z up, origin at the body's centre.
mass: 0.118
rgba: [0.20, 0.55, 0.45, 1]
parts:
  - {shape: cylinder, radius: 0.041, half_length: 0.003, pos: [0, 0, -0.0445]}
  - {shape: box, half_extents: [0.003, 0.017, 0.0475], pos: [0.038, 0, 0], rpy_deg: [0, 0, 0]}
  - {shape: box, half_extents: [0.003, 0.017, 0.0475], pos: [0.02687, 0.02687, 0], rpy_deg: [0, 0, 45]}
  - {shape: box, half_extents: [0.003, 0.017, 0.0475], pos: [0, 0.038, 0], rpy_deg: [0, 0, 90]}
  - {shape: box, half_extents: [0.003, 0.017, 0.0475], pos: [-0.02687, 0.02687, 0], rpy_deg: [0, 0, 135]}
  - {shape: box, half_extents: [0.003, 0.017, 0.0475], pos: [-0.038, 0, 0], rpy_deg: [0, 0, 180]}
  - {shape: box, half_extents: [0.003, 0.017, 0.0475], pos: [-0.02687, -0.02687, 0], rpy_deg: [0, 0, 225]}
  - {shape: box, half_extents: [0.003, 0.017, 0.0475], pos: [0, -0.038, 0], rpy_deg: [0, 0, 270]}
  - {shape: box, half_extents: [0.003, 0.017, 0.0475], pos: [0.02687, -0.02687, 0], rpy_deg: [0, 0, 315]}
  - {shape: capsule, from: [0.041, 0, 0.030], to: [0.070, 0, 0.030], radius: 0.006}
  - {shape: capsule, from: [0.070, 0, 0.030], to: [0.070, 0, -0.025], radius: 0.006}
  - {shape: capsule, from: [0.070, 0, -0.025], to: [0.041, 0, -0.025], radius: 0.006}
holdings:
  - name: body            # wrapped round the body from the side, handle away from the hand
    grip: wrap_large
    object_rpy_deg: [0, 0, 90]
    contact: [0, -0.045, 0]
    palm_normal: [1, 0, 0]
    fingers: [0, 1, 0]
    standoff: 0.044
  - name: handle          # held by the handle, the body toward the robot
    grip: pinch
    contact: [0.16, 0, 0]
    palm_normal: [0, -1, 0]
    fingers: [-1, 0, 0]
    standoff: 0.02
  - name: below           # standing on the open palm
    grip: support
    object_rpy_deg: [0, 0, 90]
    contact: [0, 0, -0.0475]
    palm_normal: [0, 0, 1]
    fingers: [0, 1, 0]
    standoff: 0.002
