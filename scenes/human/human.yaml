# The human giver, standing across the table from the robot (robot base frame, metres; the table top is
# z = 0 and its far edge x = 0.85). The shoulder is that of an adult of about 1.75 m standing 0.2 m
# behind the table edge; reach is shoulder to palm centre with the arm extended and a slight lean.
shoulder: [1.05, 0.0, 0.62]
reach: 0.72
min_palm_height: 0.05
rest: [1.05, -0.20, 0.30]        # hand held close to the body, outside the Panda's 0.855 m reach
rest_at_handover_height: true    # the approach is level: the rest pose takes the handover height
# The paper's three handover places across the workspace in front of the robot (left = the robot's
# left, +y). Palm centre at the handover pose.
locations:
  left:   [0.55, 0.30, 0.30]
  center: [0.60, 0.00, 0.30]
  right:  [0.55, -0.30, 0.30]
