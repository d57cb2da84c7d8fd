#include "controller/mpc/mpc_config.h"

namespace handover {

std::vector<double> stormTimesteps() {
  std::vector<double> dt(15, 0.02);
  for (int i = 0; i < 15; ++i) dt.push_back(0.02 + (0.2 - 0.02) * i / 14.0);
  return dt;
}

void load(const YamlReader& r, MppiConfig& c) {
  r.read("particles", c.particles, 1, 100000);
  r.read("dt", c.dt, 2, 1e-4, 1.0);
  r.read("beta", c.beta, 1e-9, 1e9);
  r.read("step_size", c.step_size, 0.0, 1.0);
  r.read("noise_std", c.noise_std, 0.0, 100.0);
  r.read("noise_knots", c.noise_knots, 2, 1000);
  r.read("resample_noise", c.resample_noise);
  r.read("zero_sequences", c.zero_sequences, 0, 1000);
  r.read("acceleration_scale", c.acceleration_scale, 0.01, 1.0);
  r.read("iterations_per_step", c.iterations_per_step, 1, 100);
  r.read("threads", c.threads, 1, 64);
  int seed = static_cast<int>(c.seed);
  r.read("seed", seed, 0, 2147483647);
  c.seed = static_cast<std::uint64_t>(seed);
  if (c.zero_sequences + 2 > c.particles) r.fail("zero_sequences", "needs particles >= zero_sequences + 2");
  r.finish();
}

}  // namespace handover
