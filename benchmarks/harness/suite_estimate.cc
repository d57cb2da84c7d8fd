#include "benchmarks/harness/suite_estimate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace handover {
namespace {

// The main job (scripts/main.sh, and its oracle half) at b3451ac and 5bf74ed (Euler, the contact midphase),
// 2 jobs on 2 cores of an AMD Zen 5: 8544 and 8236 simulated s of vision episodes in 341 and 334 s, 8008
// and 7965 of oracle ones in 258 and 269 s (80 and 66 ms per simulated second per job, yardstick 25-26 us
// when the VM was quiet), 12.35 simulated s per episode.
constexpr double kOracleStepsPerSimSecond = 2550, kVisionStepsPerSimSecond = 3100, kSimSecondsPerEpisode = 12.35;

}  // namespace

EpisodeCost episodeCost(const std::string& perception) {
  if (perception == "oracle") return {kOracleStepsPerSimSecond, kSimSecondsPerEpisode};
  return {kVisionStepsPerSimSecond, kSimSecondsPerEpisode};
}

SuiteEstimate estimateSuite(const std::vector<ConfigurationLeft>& left, const EpisodeCost& cost, int jobs,
                            double yardstick_step_s) {
  SuiteEstimate e;
  for (const ConfigurationLeft& c : left) e.episodes_min += c.at_least, e.episodes_max += c.at_most;
  const double per_episode_s = cost.sim_s_per_episode * cost.yardstick_steps_per_sim_s * yardstick_step_s;
  // Episodes run one per job; a job cannot run more than one configuration's trials at once, so the
  // wall time is the larger of the work over the jobs and the longest configuration.
  int longest_min = 0, longest_max = 0;
  for (const ConfigurationLeft& c : left) longest_min = std::max(longest_min, c.at_least), longest_max = std::max(longest_max, c.at_most);
  const int n = std::max(1, jobs);
  e.minutes_min = std::max(double(e.episodes_min) / n, double(longest_min)) * per_episode_s / 60;
  e.minutes_max = std::max(double(e.episodes_max) / n, double(longest_max)) * per_episode_s / 60;
  return e;
}

std::string describe(const SuiteEstimate& e, int jobs, double yardstick_step_s) {
  char time[64], buf[256];
  if (e.minutes_max < 1)  // short suites in seconds
    std::snprintf(time, sizeof time, "%.0f-%.0f s", e.minutes_min * 60, e.minutes_max * 60);
  else
    std::snprintf(time, sizeof time, "%.1f-%.1f minutes", e.minutes_min, e.minutes_max);
  std::snprintf(buf, sizeof buf, "estimate: %d-%d episodes, about %s with %d job%s (yardstick step %.0f us on this machine)",
                e.episodes_min, e.episodes_max, time, jobs, jobs == 1 ? "" : "s", yardstick_step_s * 1e6);
  return buf;
}

}  // namespace handover
