# Panda collision spheres for the MPC's collision costs (STORM's published set, plus four on the open
# fingers), in each link's frame, metres: [x, y, z, radius]. Link names are those of panda.urdf.
links:
  panda_link1: [[0, -0.08, 0, 0.06], [0, -0.03, 0, 0.06], [0, 0, -0.12, 0.06], [0, 0, -0.17, 0.06]]
  panda_link2: [[0, 0, 0.03, 0.06], [0, 0, 0.08, 0.06], [0, -0.12, 0, 0.06], [0, -0.17, 0, 0.06]]
  panda_link3: [[0, 0, -0.06, 0.05], [0, 0, -0.1, 0.06], [0.08, 0.06, 0, 0.055], [0.08, 0.02, 0, 0.055]]
  panda_link4: [[0, 0, 0.02, 0.055], [0, 0, 0.06, 0.055], [-0.08, 0.095, 0, 0.06], [-0.08, 0.06, 0, 0.055]]
  panda_link5: [[0, 0.055, 0, 0.06], [0, 0.075, 0, 0.06], [0, 0, -0.22, 0.06], [0, 0.05, -0.18, 0.05],
                [0.01, 0.08, -0.14, 0.025], [0.01, 0.085, -0.11, 0.025], [0.01, 0.09, -0.08, 0.025], [0.01, 0.095, -0.05, 0.025],
                [-0.01, 0.08, -0.14, 0.025], [-0.01, 0.085, -0.11, 0.025], [-0.01, 0.09, -0.08, 0.025], [-0.01, 0.095, -0.05, 0.025]]
  panda_link6: [[0, 0, 0, 0.05], [0.08, 0.035, 0, 0.052], [0.08, -0.01, 0, 0.05]]
  panda_link7: [[0, 0, 0.07, 0.05], [0.02, 0.04, 0.08, 0.025], [0.04, 0.02, 0.08, 0.025], [0.04, 0.06, 0.085, 0.02],
                [0.06, 0.04, 0.085, 0.02]]
  panda_hand: [[0, -0.075, 0.01, 0.028], [0, -0.045, 0.01, 0.028], [0, -0.015, 0.01, 0.028],
               [0, 0.015, 0.01, 0.028], [0, 0.045, 0.01, 0.028], [0, 0.075, 0.01, 0.028],
               [0, -0.075, 0.03, 0.026], [0, -0.045, 0.03, 0.026], [0, -0.015, 0.03, 0.026],
               [0, 0.015, 0.03, 0.026], [0, 0.045, 0.03, 0.026], [0, 0.075, 0.03, 0.026],
               [0, -0.075, 0.05, 0.024], [0, -0.045, 0.05, 0.024], [0, -0.015, 0.05, 0.024],
               [0, 0.015, 0.05, 0.024], [0, 0.045, 0.05, 0.024], [0, 0.075, 0.05, 0.024],
               # The open fingers (the fingers are not on the kinematic chain; the MPC moves with them open).
               [0, -0.05, 0.075, 0.016], [0, -0.05, 0.098, 0.014], [0, 0.05, 0.075, 0.016], [0, 0.05, 0.098, 0.014]]
# Link pairs checked against each other for self collision: the wrist and hand against the shoulder and
# upper arm (neighbouring links overlap by construction and are never checked).
self_collision_pairs:
  - [panda_hand, panda_link1]
  - [panda_hand, panda_link2]
  - [panda_hand, panda_link3]
  - [panda_hand, panda_link4]
  - [panda_link7, panda_link1]
  - [panda_link7, panda_link2]
  - [panda_link7, panda_link3]
  - [panda_link6, panda_link1]
  - [panda_link6, panda_link2]
  - [panda_link5, panda_link1]
