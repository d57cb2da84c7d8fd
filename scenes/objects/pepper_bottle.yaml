# Pepper bottle (a glass shaker with a screw cap; the paper gives no size): body 50 mm across, 170 mm
# tall with its cap, 0.18 kg. Object frame: standing, z up.
mass: 0.18
rgba: [0.25, 0.22, 0.20, 1]
parts:
  - {shape: cylinder, radius: 0.025, half_length: 0.065, pos: [0, 0, -0.015]}
  - {shape: cylinder, radius: 0.019, half_length: 0.020, pos: [0, 0, 0.070]}
holdings:
  - name: base            # wrapped round the lower body, thumb up, cap and top free
    grip: wrap_large
    contact: [0.045, 0, -0.035]
    palm_normal: [0, 1, 0]
    fingers: [-1, 0, 0]
    standoff: 0.028
  - name: cap             # hanging, held by the cap from above
    grip: pinch
    contact: [0, 0, 0.090]
    palm_normal: [0, 0, -1]
    fingers: [-1, 0, 0]
    standoff: 0.005
  - name: lying           # lying across the open palm
    grip: support
    object_rpy_deg: [90, 0, 0]
    contact: [0, -0.025, -0.015]
    palm_normal: [0, 1, 0]
    fingers: [-1, 0, 0]
    standoff: 0.002
