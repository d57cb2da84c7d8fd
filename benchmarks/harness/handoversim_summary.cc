#include "benchmarks/harness/handoversim_summary.h"

#include <cmath>
#include <cstdio>

#include "benchmarks/harness/stored_result.h"

namespace handover {
namespace {

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

std::string handoverSimSection(const std::vector<std::string>& methods,
                               const std::map<std::string, std::vector<const nlohmann::json*>>& episodes,
                               const HandoverSimConfig& rules) {
  std::string md = std::string("\n## HandoverSim's protocol\n\nSuccess: the released object held by both fingers within ") +
                   fixed(rules.goal_radius_m, 2) + " m of the goal for " + fixed(rules.goal_hold_s, 2) +
                   " s; failures: hand contact at any force, object drop, timeout at " + fixed(rules.time_limit_s, 1) +
                   " s. Times over the "
                   "successful episodes: execution (simulated, from the episode's start), planning (the robot's "
                   "wall-clock compute: perception, task, motion), total = both.\n\n" +
                   std::string(
                   "| method | success | execution (s) | planning (s) | total (s) | hand contact | object drop | timeout |\n"
                   "|---|---|---|---|---|---|---|---|\n"
                   "| Yang et al. 2021, HandoverSim s0 (published) | 64.6% | 4.86 | 0.04 | 4.90 | | | |\n");
  for (const std::string& m : methods) {
    const auto it = episodes.find(m);
    if (it == episodes.end() || it->second.empty()) continue;
    int n = 0, ok = 0, contact = 0, drop = 0, timeout = 0;
    double execution = 0, planning = 0;
    for (const nlohmann::json* e : it->second) {
      ++n;
      const std::string failure = (*e)["failure"].is_string() ? (*e)["failure"].get<std::string>() : "";
      contact += failure == "hand_contact";
      drop += failure == "object_drop";
      timeout += failure == "timeout";
      if (!(*e)["success"].get<bool>()) continue;
      ++ok;
      execution += numberOrNan((*e)["execution_time_s"]);
      planning += e->contains("planning_time_s") ? numberOrNan((*e)["planning_time_s"]) : NAN;
    }
    auto share = [n](int k) { return fixed(100.0 * k / n, 1) + "%"; };
    const double exec_mean = ok ? execution / ok : NAN, plan_mean = ok ? planning / ok : NAN;
    md += "| " + m + " | " + share(ok) + " (" + std::to_string(ok) + "/" + std::to_string(n) + ") | " + fixed(exec_mean, 2) + " | " +
          fixed(plan_mean, 3) + " | " + fixed(exec_mean + plan_mean, 2) + " | " + share(contact) + " | " + share(drop) + " | " +
          share(timeout) + " |\n";
  }
  return md;
}

}  // namespace handover
