# The scripted human's right hand and forearm: adult size, 19.4 cm from the wrist crease to the tip of
# the straight middle finger (adult hand length is 17-21 cm). Lengths in metres, angles in degrees.
# Palm frame: origin at the centre of the palmar surface, x from the wrist toward the fingertips,
# z out of the palm, y = z cross x (for this right hand the thumb is on the -y side).
palm_half_extents: [0.045, 0.042, 0.014]   # 9.0 x 8.4 x 2.8 cm; the palm box spans z in [-0.028, 0]
forearm: {length: 0.26, radius: 0.026}
rgba: [0.86, 0.68, 0.56, 1]
fingers:
  # base: the first joint, palm frame; base_rpy_deg: direction of the straight finger (its x).
  thumb:  {base: [-0.022, -0.036, -0.012], base_rpy_deg: [-60, 0, -40], lengths: [0.040, 0.032, 0.026], radius: 0.011}
  index:  {base: [0.045, -0.030, -0.012], lengths: [0.043, 0.025, 0.020], radius: 0.0090}
  middle: {base: [0.045, -0.010, -0.012], lengths: [0.047, 0.028, 0.021], radius: 0.0092}
  ring:   {base: [0.043, 0.011, -0.012], lengths: [0.044, 0.027, 0.020], radius: 0.0085}
  little: {base: [0.038, 0.030, -0.012], lengths: [0.034, 0.020, 0.018], radius: 0.0075}
grips:
  # Per finger: [abduction about the base z, flexion 1, 2, 3]; flexion curls toward the palm side.
  flat:
    thumb: [0, 0, 0, 0]
    index: [-4, 5, 5, 0]
    middle: [0, 5, 5, 0]
    ring: [4, 5, 5, 0]
    little: [8, 5, 5, 0]
  support:        # open palm, fingers slightly cupped: an object lying on the palm
    thumb: [0, 10, 10, 0]
    index: [-3, 15, 15, 5]
    middle: [0, 15, 15, 5]
    ring: [3, 15, 15, 5]
    little: [6, 15, 15, 5]
  wrap:           # power grasp around a 3-5 cm handle
    thumb: [0, 45, 35, 20]
    index: [0, 70, 75, 45]
    middle: [0, 70, 75, 45]
    ring: [0, 72, 75, 45]
    little: [0, 75, 75, 45]
  wrap_large:     # power grasp around a 6-8 cm body
    thumb: [0, 30, 20, 10]
    index: [0, 45, 50, 30]
    middle: [0, 45, 50, 30]
    ring: [0, 48, 50, 30]
    little: [0, 50, 50, 30]
  pinch:          # thumb and index tips together, the other fingers tucked in
    thumb: [0, 40, 25, 15]
    index: [0, 45, 45, 25]
    middle: [0, 65, 70, 45]
    ring: [0, 80, 90, 60]
    little: [0, 85, 90, 60]
