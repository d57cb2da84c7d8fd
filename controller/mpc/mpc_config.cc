#include "controller/mpc/mpc_config.h"

namespace handover {

std::vector<double> stormTimesteps() {
  std::vector<double> dt(15, 0.02);
  for (int i = 0; i < 15; ++i) dt.push_back(0.02 + (0.2 - 0.02) * i / 14.0);
  return dt;
}

void fields(ConfigFields& f, MppiConfig& c) {
  f.field("particles", c.particles, 1, 100000);
  f.field("dt", c.dt, 2, 1e-4, 1.0);
  f.field("beta", c.beta, 1e-9, 1e9);
  f.field("step_size", c.step_size, 0.0, 1.0);
  f.field("noise_std", c.noise_std, 0.0, 100.0);
  f.field("noise_knots", c.noise_knots, 2, 1000);
  f.field("resample_noise", c.resample_noise);
  f.field("zero_sequences", c.zero_sequences, 0, 1000);
  f.field("acceleration_scale", c.acceleration_scale, 0.01, 1.0);
  f.field("iterations_per_step", c.iterations_per_step, 1, 100);
  f.field("seed", c.seed, 2147483647);
  f.field("threads", c.threads, 1, 64);
  f.require(c.zero_sequences + 2 <= c.particles, "zero_sequences", "needs particles >= zero_sequences + 2");
}

}  // namespace handover
