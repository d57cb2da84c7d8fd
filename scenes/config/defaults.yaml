# The run configuration with every key at its default: `handover run|bench|reach --config FILE` take a
# file of this form (any key may be left out; unknown keys, wrong types and values out of range are
# errors naming the file and the key). `handover config --config FILE` prints the effective values.
# A test checks that this file holds every key, each at the code's default.

# The simulated episode (the harness around the robot's pipeline).
episode:
  protocol: paper                  # paper: success once placed; handoversim: HandoverSim's rules (below)
  handoversim:                     # success: released, both fingers on it, TCP this near the place position this long
    time_limit_s: 13               # s from the episode's start; no no_grasp failure
    goal_radius_m: 0.15
    goal_hold_s: 0.1
  time_limit_s: 25                 # timeout (paper's protocol)
  no_grasp_s: 4                    # a presented hand with no usable grasp this long: no_grasp
  perception: vision               # vision: the vision stack on rendered frames; oracle: simulator truth
  body_tracking: {rate_hz: 15, latency_s: 0.05}
  segmentation: {rate_hz: 9, latency_s: 0.05}       # vision: a frame rendered and segmented
  grasp_generation: {rate_hz: 5, latency_s: 0.15}   # oracle: segmentation and grasp generation as one delay
  camera: {width: 640, height: 360}  # vision: the rendered frames
  tracker_noise: 0.003             # m, per axis, of the oracle's joint positions (palm, wrist, elbow, tips)
  place_hold_distance: 0.1         # m (plus the object's bounding radius): still held when the gripper opens

# Perception from simulator truth.
oracle:
  position_noise: 0.003            # m per axis, one draw per update for the whole object
  rotation_noise: 0.02             # rad per axis
  hand_clearance: 0.015            # m between the open gripper and the hand
  table_clearance: 0.01            # m above the table top
  min_outward_approach: -0.2       # approach axis along the base-to-grasp direction at least this
  forget_after: 3                  # updates a grasp once offered may fail the checks in a row (as the tracker's)
  sampling:                        # antipodal grasps on the object's primitives
    stroke_margin: 0.01            # m narrower than the open gripper
    depths: [0.02, 0.012]          # m the pads' middle goes past the surface
    clearance: 0.003               # m between the open gripper and the object
    positions: 5                   # along each part
    around: 12                     # approach directions around round parts
    max_grasps: 200

# Which configurations can be done at all (`handover feasibility`, the `feasible` column of a suite):
# a grasp whose standoff has an IK solution inside the joint limits, the straight line in to the grasp
# tracked by IK, every configuration clear of the table, the human hand and the arm itself.
feasibility:
  random_seeds: 48                 # IK starts spread over the joint ranges, besides the current configuration and home
  seed: 1
  line_step: 0.01                  # m between checked configurations on the line in
  clearance: 0                     # m between the robot's spheres and the table or the hand
  limit_margin: 0.01               # rad kept from each joint limit
  position_tolerance: 0.02         # m and degrees from each pose on the way that count as at it (the task
  angle_tolerance_deg: 10          # takes the standoff within 3 cm and 20 degrees and closes on contact)

# Vision: the simulated body tracker (Azure Kinect body tracking as a sensor model).
skeleton:
  bias: 0.008                      # m per axis, fixed per episode and joint
  jitter: 0.002                    # m per axis and frame, visible joints
  predicted_jitter: 0.006          # m per axis and frame, occluded joints predicted from the others
  occlusion_tolerance: 0.05        # m: a depth return this much in front of a joint hides it
  window: 2                        # pixels around the joint's projection

# Vision: segmentation, the object's cloud and grasps on it.
vision:
  segmentation:
    region: {palm_radius: 0.3, forearm_radius: 0.1}   # m: where the hand and the object can be
    table_height: 0                # m, the table top in the base frame
    table_clearance: 0.006         # m above it that still counts as table
    robot_margin: 0.012            # m: points this close to the robot's surface are the robot's
    skin_hue_min_deg: 15           # skin: red-dominant, hue, saturation and value bounds
    skin_hue_max_deg: 60
    skin_saturation_min: 0.12
    skin_saturation_max: 0.45
    skin_value_min: 0.36
    depth_jump: 0.015              # m between neighbouring pixels of one surface
    object_contact: 0.04           # m: an object component must come this close to the hand
    min_pixels: 25                 # smaller components are noise
    hand_grow: 3                   # pixels the hand's depth surface is grown by (hidden hand behind it)
  voxel: 0.008                     # m: the object's cloud, one point per cell
  outlier_radius: 0.02             # m: points with fewer than outlier_neighbours others this close go
  outlier_neighbours: 3
  normal_radius: 0.02              # m, neighbourhood of the surface normals
  hidden_hand_depth: 0.1           # m behind the hand's visible surface that may still be hand
  min_cloud_points: 20             # fewer: no grasps from this frame
  grasps:
    depth: 0.02                    # m the pads' middle goes past the first surface
    stroke_margin: 0.01            # m kept on each side of a piece (twice this narrower than the open gripper)
    gap: 0.012                     # m along the closing direction that separates pieces
    slab_step: 0.012               # m between slabs across the object
    axis_separation_deg: 15        # closing directions: the object's axes, each once within this
    clearance: 0.003               # m between the open gripper and the object's points
    hand_clearance: 0.015          # m from the hand's points
    table_height: 0
    table_clearance: 0.01          # m: no part of the gripper lower than this above the table
    min_outward_approach: -0.2     # as the oracle: not approached from behind the object
    end_probe: 0.01                # m past each end of a piece where the robot must not hide the view
    face_alignment: 0.85           # |normal . closing| at a contact: a face under the pad from this on
    edge_alignment: 0.4            # up to this, edges of faces turned away; between: slanted, refused
    min_points: 6                  # points between the fingers
    max_grasps: 60
  tracking:
    icp_max_distance: 0.02         # m between corresponding points of consecutive clouds
    icp_iterations: 15
    same_grasp: 0.03               # pose distance (m, 0.043 m per rad) under which two grasps are one
    forget_after: 3                # updates without fitting
    max_grasps: 60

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
  goal_velocity: {enabled: true, weight: 50, radius: 0.15, angle_radius_deg: 20}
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

# The MPC's detours: pose goals that IK from the arm's configuration does not reach inside the joint limits
# (clear of the table) become a joint goal, the nearest clear IK solution from seeded starts (those clear
# of the hand and out of the camera's view of it first), until the arm is within arrive_rad of it.
branch_guide:
  enabled: true
  check_period_s: 0.2              # s between checks
  arrive_rad: 0.3                  # rad, max over joints: then the pose goals again
  detour_stall_s: 2                # s: a detour that gets no closer by progress_rad in this long is blocked,
  progress_rad: 0.05               # rad (max over joints): its goals are given up
  limit_margin: 0.15               # rad inside the joint limits
  random_seeds: 48                 # IK starts spread over the joint ranges
  position_tolerance: 0.02         # m and degrees from a goal that count as reaching it (the task takes a
  angle_tolerance_deg: 10          # standoff within 3 cm and 20 degrees)
  stall_s: 2                       # s: the TCP's error to the nearest goal (in those tolerances) not down by
  stall_progress: 0.1              # this fraction of itself: head for the nearest clear IK solution
  line_check: false                # rank detours by whether their joint line crosses the hand or its view; all do: by home first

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
  hold_after_close_s: 0.1          # s held still after the grasp ends (the human lets go 0.1 s after both fingers touch)
  stall_s: 1                       # a straight line that gains less than 1 mm in this long has stalled
  stall_back_out_m: 0.06           # m: going in, stalled farther than this from the grasp with no contact: back out open
  approach_stall_s: 2.5            # an approach that gets no closer this long gives up on its grasp ...
  avoid_grasp_s: 5                 # ... which is passed over this long
  missed_width: 0.004              # m: fingers closer than this after closing mean a missed grasp
  grasp_smoothing: 0.7             # weight of the previous estimate of the selected grasp
  grasp_smoothing_gate: 0.02       # m (+0.043 per rad) beyond which the grasp has moved: taken as seen
  max_goal_set: 8
  goal_set_separation: 0.06        # m between goal-set grasps
  place_position: [0.3, -0.45, 0.3]   # TCP pointing down, base frame, m
  lift_to_z: 0.25                  # m: holding the object lower (TCP), lift it straight up to here before the place pose
  held_clearance: 0.2              # m: carrying the object to the place pose, the MPC keeps the TCP this far from the table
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
  reachability: learned            # -R methods' model: learned (scenes/models/reachability.mlp) or ik (solved per grasp)

# The task-space attractor (methods attractor, attractor-r) and every method's straight lines in Grasp.
reactive:
  k_position: 2                    # 1/s
  k_rotation: 2                    # 1/s
  max_speed: 0.29                  # m/s, TCP: the MPC's median p95 TCP speed on the location suite
  max_angular_speed: 1             # rad/s
  line_speed: 0.12                 # m/s
  repulsion_distance: 0.12         # m from the hand's surface (its nearest part)
  repulsion_gain: 1                # times max_speed at contact
  table_clearance: 0.06            # m, TCP above the table top
  damping: 0.05                    # damped least squares lambda
  k_null: 0.5                      # 1/s toward home in the null space
  k_joint: 1.5                     # 1/s, joint goals
  joint_speed_fraction: 0.5        # of the joints' speed limits
  k_velocity: 12                   # 1/s
  acceleration_fraction: 0.5       # of the joints' acceleration limits

# RMPflow, the baseline as Yang et al. 2021 built it (methods yang2021, yang2021-r): leaf policies with
# metrics, combined as qdd = (sum J^T M J)^+ sum J^T M f.
rmpflow:
  max_speed: 0.29                  # m/s, TCP: the attractor's cap, the MPC's median p95 TCP speed (speeds matched)
  max_angular_speed: 1             # rad/s
  k_position: 2                    # 1/s: the attractors' slope near the goal
  k_damping: 10                    # 1/s toward the attractors' desired velocity
  goal_metric_far: 1               # the attractors' metric far from the goal ...
  goal_metric_near: 10             # ... and at it
  goal_metric_radius: 0.1          # m between them
  rotation_metric: 0.3             # orientation against position, (m/rad)^2
  hand_radius: 0.1                 # m beyond the hand (its nearest part) where the link spheres' avoidance acts
  table_radius: 0.05               # m above the table top, the same for the table
  repulsion: 4                     # m/s^2 at half the radius
  repulsion_damping: 20            # 1/s on approach
  limit_fraction: 0.1              # of each joint's range: joint-limit avoidance
  k_home: 0.5                      # 1/s^2, C-space pull to home
  k_cspace_damping: 2              # 1/s
  cspace_metric: 0.02
  k_joint: 4                       # 1/s^2, joint goals
  joint_speed_fraction: 0.5        # of the joints' speed limits, joint goals
  acceleration_fraction: 0.5       # of the joints' acceleration limits

# Contact detection in Grasp: closes the gripper before the grasp pose is reached.
contact:
  detector: learned                # learned (the paper's net on the last 5 samples: scenes/models/contact.tcn) or
                                   # threshold (a change of the wrist force since the forward line started)
  force_threshold_n: 4
  consecutive: 5                   # periods above the threshold before it fires
  probability: 0.5                 # learned: fires at this contact probability
  learned_consecutive: 3           # learned: ... in this many evaluations in a row (one per net period, 10 ms)
  learned_blank_s: 0.2             # learned: none counted in this long after the line's start (README)

# The obstacle model built from perception: the tracked hand as a sphere on the palm centre and capsules
# on the tracked joints (0: that part left out).
obstacles:
  hand_sphere_radius: 0.07         # m, on the palm centre
  finger_radius: 0.03              # m, palm centre to the middle fingertip
  thumb_radius: 0.025              # m, palm centre to the thumb tip
  forearm_radius: 0.045            # m, wrist to elbow
