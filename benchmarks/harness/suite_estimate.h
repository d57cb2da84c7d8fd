#pragma once
// What a suite will cost before it runs, on this machine: the episodes left (between every remaining
// configuration succeeding at once and every one using all its trials) times the measured cost of an
// episode in yardstick steps (yardstick_scene.h), times this machine's yardstick step, over the jobs.
#include <string>
#include <vector>

namespace handover {

// Measured on the main job with 2 jobs on 2 cores (README, Micro-benchmarks): a simulated second of an
// episode in yardstick steps, and the mean simulated length of an episode.
struct EpisodeCost {
  double yardstick_steps_per_sim_s;
  double sim_s_per_episode;
};
EpisodeCost episodeCost(const std::string& perception);  // vision | oracle

struct SuiteEstimate {
  int episodes_min = 0, episodes_max = 0;
  double minutes_min = 0, minutes_max = 0;
};

struct ConfigurationLeft {
  int at_least = 0, at_most = 0;  // more episodes
};

SuiteEstimate estimateSuite(const std::vector<ConfigurationLeft>& left, const EpisodeCost& cost, int jobs,
                            double yardstick_step_s);
// "estimate: 40-60 episodes, about 2-3 minutes with 2 jobs (yardstick step 31 us on this machine)".
std::string describe(const SuiteEstimate& e, int jobs, double yardstick_step_s);

}  // namespace handover
