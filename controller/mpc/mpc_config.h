#pragma once
// Configuration of the sampling-based MPC (MPPI, as STORM runs it). Defaults: STORM's problem size and
// update rule, the paper's weights. Loaded from YAML (scenes/config/defaults.yaml documents every key).
#include <cstdint>
#include <string>
#include <vector>

#include "controller/common/config_fields.h"

namespace handover {

// STORM's horizon: 15 steps of 0.02 s, then 15 steps spaced linearly from 0.02 to 0.2 s (1.95 s in all).
std::vector<double> stormTimesteps();

struct MppiConfig {
  int particles = 500;
  std::vector<double> dt = stormTimesteps();  // s per horizon step; dt[0] is the control period
  double beta = 10.0;              // softmax temperature on the costs (STORM: 1)
  double step_size = 0.98;         // mean <- (1 - step) mean + step * sum w_i a_i
  double noise_std = 0.1;          // rad/s^2, of the smooth acceleration noise (fixed covariance)
  int noise_knots = 5;             // knots per joint over the horizon, joined by a Catmull-Rom spline
  bool resample_noise = true;      // each iteration picks new sequences from a pool (STORM: fixed samples)
  int zero_sequences = 4;          // particles with zero acceleration throughout
  double acceleration_scale = 0.5; // actions are clamped to this share of the robot's acceleration limits
  int iterations_per_step = 1;
  std::uint64_t seed = 1;
  int threads = 1;                 // rollouts split over this many threads; results do not depend on it
};

void fields(ConfigFields& f, MppiConfig& c);

}  // namespace handover
