# MPC configuration with every key at its default (handover reach --config scenes/config/mpc.yaml).
# Omit any key to keep its default; unknown keys are errors.
mppi:
  particles: 500
  # s per horizon step: STORM's 15 x 0.02 s, then 0.02 to 0.2 s (dt[0] is the control period)
  dt: [0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.02,
       0.02, 0.032857142857142856, 0.045714285714285714, 0.05857142857142857, 0.07142857142857142,
       0.08428571428571428, 0.09714285714285714, 0.11, 0.12285714285714286, 0.13571428571428573,
       0.14857142857142858, 0.16142857142857142, 0.17428571428571427, 0.18714285714285714, 0.2]
  beta: 10.0                # softmax temperature on the costs
  step_size: 0.98           # mean <- (1 - step) mean + step * weighted mean of the particles
  noise_std: 0.1            # rad/s^2, smooth acceleration noise
  noise_knots: 5            # per joint over the horizon
  resample_noise: true      # pick new sequences from a seeded pool every iteration
  zero_sequences: 4         # particles with zero acceleration
  acceleration_scale: 0.5   # actions clamped to this share of the robot's acceleration limits
  iterations_per_step: 1
  seed: 1
  threads: 1                # rollouts split over this many threads (same results for any count)
costs:
  pose_goal: {weight: 1.0, alpha_rot: 70.0, alpha_pos: 220.0}
  straight_line: {weight: 30.0, min_speed: 0.01, fade_distance: 0.1}
  joint_goal: {weight: 100.0}
  goal_velocity: {weight: 50.0, radius: 0.15}
  # tcp_radius >= 0 keeps the TCP point out too (the fingers carry no spheres); -1: off
  table_collision: {weight: 5000.0, margin: 0.0, tcp_radius: -1.0}
  hand_collision: {weight: 5000.0, margin: 0.03, tcp_radius: -1.0}
  occlusion: {weight: 5000.0, margin: 0.0, radius: 0.05, tcp_radius: 0.01}
  self_collision: {weight: 5000.0}
  joint_limits: {weight: 5000.0, shrink: 0.05}
  manipulability: {weight: 30.0, threshold: 0.03}
  stop: {weight: 100.0, deceleration: 1.5}
