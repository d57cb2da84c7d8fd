# The run configuration with every key at its default: `handover run|bench|reach --config FILE` take a
# file of this form (any key may be left out; unknown keys, wrong types and values out of range are
# errors naming the file and the key). `handover config --config FILE` prints the effective values.
# A test checks that this file holds every key, each at the code's default.

# The simulated episode (the harness around the robot's pipeline).
episode:
  time_limit_s: 25                 # timeout
  no_grasp_s: 4                    # a presented hand with no usable grasp this long: no_grasp
  body_tracking: {rate_hz: 15, latency_s: 0.05}
  grasp_generation: {rate_hz: 5, latency_s: 0.15}   # segmentation and grasp generation as one delay
  tracker_noise: 0.003             # m, per axis, of the oracle's palm position
  place_hold_distance: 0.1         # m (plus the object's bounding radius): still held when the gripper opens

# Perception from simulator truth.
oracle:
  position_noise: 0.003            # m per axis, one draw per update for the whole object
  rotation_noise: 0.02             # rad per axis
  hand_clearance: 0.015            # m between the open gripper and the hand
  table_clearance: 0.01            # m above the table top
  min_outward_approach: -0.2       # approach axis along the base-to-grasp direction at least this
  sampling:                        # antipodal grasps on the object's primitives
    stroke_margin: 0.01            # m narrower than the open gripper
    depths: [0.02, 0.012]          # m the pads' middle goes past the surface
    clearance: 0.003               # m between the open gripper and the object
    positions: 5                   # along each part
    around: 12                     # approach directions around round parts
    max_grasps: 200

# The sampling-based MPC (MPPI as STORM runs it).
mppi:
  particles: 500
  # s per horizon step: STORM's 15 x 0.02 s, then 0.02 to 0.2 s (dt[0] is the control period)
  dt: [0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.02,
       0.02, 0.03285714285714286, 0.04571428571428572, 0.05857142857142858, 0.07142857142857144,
       0.0842857142857143, 0.09714285714285716, 0.11000000000000001, 0.12285714285714287, 0.13571428571428573,
       0.14857142857142858, 0.16142857142857142, 0.1742857142857143, 0.18714285714285717, 0.2]
  beta: 10                         # softmax temperature on the costs (STORM: 1)
  step_size: 0.98                  # mean <- (1 - step) mean + step * weighted mean of the particles
  noise_std: 0.1                   # rad/s^2, smooth acceleration noise
  noise_knots: 5                   # per joint over the horizon
  resample_noise: true             # pick new sequences from a seeded pool every iteration
  zero_sequences: 4                # particles with zero acceleration
  acceleration_scale: 0.5          # actions clamped to this share of the robot's acceleration limits
  iterations_per_step: 1
  seed: 1                          # episodes derive their own from the episode seed
  threads: 1                       # rollouts split over this many threads (same results for any count)

# One block per MPC cost term; `enabled: false` drops a term.
costs:
  pose_goal: {enabled: true, weight: 1, alpha_rot: 70, alpha_pos: 220}
  straight_line: {enabled: true, weight: 30, min_speed: 0.01, fade_distance: 0.1}
  joint_goal: {enabled: true, weight: 100}
  goal_velocity: {enabled: true, weight: 50, radius: 0.15}
  # tcp_radius >= 0 keeps the TCP point out too (the fingers carry no spheres); -1: off
  table_collision: {enabled: true, weight: 5000, margin: 0, tcp_radius: -1}
  hand_collision: {enabled: true, weight: 5000, margin: 0.03, tcp_radius: -1}
  occlusion: {enabled: true, weight: 5000, margin: 0, tcp_radius: 0.01, radius: 0.05}
  self_collision: {enabled: true, weight: 5000}
  joint_limits: {enabled: true, weight: 5000, shrink: 0.05}
  manipulability: {enabled: true, weight: 30, threshold: 0.03}
  stop: {enabled: true, weight: 100, deceleration: 1.5}

# The MPC's straight-line guess, evaluated as one particle each control step.
proposal:
  speed: 0.3                       # m/s
  angular_speed: 0.8               # rad/s
  k_position: 2                    # 1/s
  k_rotation: 2                    # 1/s
  k_velocity: 10                   # 1/s toward the wanted joint velocity
  damping: 0.05                    # damped least squares lambda
  acceleration_fraction: 0.5       # of the joints' acceleration limits

# The task state machine (Wait, Approach, Grasp, Drop).
task:
  standoff_m: 0.15
  workspace_min: [0.15, -0.65, 0.02]   # where a presented hand counts (base frame, m)
  workspace_max: [0.85, 0.65, 0.8]
  still_radius: 0.03               # m: the hand counts as still while it stays this close ...
  still_time: 0.3                  # s ... for this long
  hand_lost_s: 0.5                 # s without tracking before Approach gives up
  standoff_position: 0.03          # m and degrees: the standoff counts as reached
  standoff_angle_deg: 20
  grasp_position: 0.008            # m and degrees: the grasp pose counts as reached
  grasp_angle_deg: 6
  line_speed: 0.12                 # m/s along the straight lines of Grasp
  close_speed: 0.1                 # m/s
  close_force: 40                  # N
  hold_after_close_s: 0.2
  stall_s: 1                       # a straight line that gains less than 1 mm in this long has stalled
  approach_stall_s: 2.5            # an approach that gets no closer this long gives up on its grasp ...
  avoid_grasp_s: 5                 # ... which is passed over this long
  missed_width: 0.004              # m: fingers closer than this after closing mean a missed grasp
  grasp_smoothing: 0.7             # weight of the previous estimate of the selected grasp
  max_goal_set: 8
  goal_set_separation: 0.06        # m between goal-set grasps
  place_position: [0.3, -0.45, 0.3]   # TCP pointing down, base frame, m
  joint_goal_tolerance: 0.06       # rad, max over joints
  open_width: 0.08                 # m

# Grasp selection: w_s max(S_min - S, 0) + w_prev d(X, X_prev) + w_home d(X, X_home) - w_R R(X) / R_scale.
selection:
  w_score: 10
  min_score: 0.4
  w_prev: 1
  w_home: 0.5
  w_reach: 1
  reach_scale: 0.1
  min_reachability: 0.02           # -R methods: grasps below are not considered
  rotation_weight: 0.2             # m per rad in d(., .)

# The reactive baseline (and every method's straight lines in Grasp).
reactive:
  k_position: 2                    # 1/s
  k_rotation: 2                    # 1/s
  max_speed: 0.29                  # m/s, TCP: the MPC's median p95 TCP speed on the location suite
  max_angular_speed: 1             # rad/s
  line_speed: 0.12                 # m/s
  repulsion_distance: 0.12         # m from the hand sphere's surface
  repulsion_gain: 1                # times max_speed at contact
  table_clearance: 0.06            # m, TCP above the table top
  damping: 0.05                    # damped least squares lambda
  k_null: 0.5                      # 1/s toward home in the null space
  k_joint: 1.5                     # 1/s, joint goals
  joint_speed_fraction: 0.5        # of the joints' speed limits
  k_velocity: 12                   # 1/s
  acceleration_fraction: 0.5       # of the joints' acceleration limits

# Contact detection in Grasp: a change of the wrist force since the forward line started.
contact:
  force_threshold_n: 4
  consecutive: 5                   # periods above the threshold before it fires

# The obstacle model built from perception.
obstacles:
  hand_sphere_radius: 0.07         # m: the tracked hand as a sphere
