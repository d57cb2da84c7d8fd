#include "benchmarks/harness/contact_evaluation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <map>
#include <sstream>

#include "benchmarks/harness/contact_metrics.h"

namespace handover {
namespace {

nlohmann::json countsJson(const BinaryCounts& c) {
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"windows", c.total()}, {"positives", c.tp + c.fn}, {"accuracy", num(c.accuracy())},
          {"all_negative_accuracy", num(c.allNegativeAccuracy())}, {"precision", num(c.precision())},
          {"recall", num(c.recall())}, {"f1", num(c.f1())}, {"tp", c.tp}, {"fp", c.fp}, {"tn", c.tn}, {"fn", c.fn}};
}

nlohmann::json latencyJson(const LatencySummary& s) {
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"trials_with_contact", s.contacts}, {"detected", s.detected}, {"false_alarms", s.false_alarms},
          {"misses", s.misses}, {"quiet", s.quiet}, {"median_ms", num(s.median_ms)}, {"p95_ms", num(s.p95_ms)}};
}

// The learned detector's first firing per trial, s from the reset (-1: never): its `consecutive`-th armed
// window in a row at or above `fire`, from `blank_s` after the reset on.
std::map<int, double> learnedFirings(const ContactDataset& data, const std::vector<double>& p, double fire, int consecutive,
                                     double blank_s) {
  if (consecutive < 1) throw std::invalid_argument("contact evaluation: consecutive must be at least 1");
  std::map<int, double> first;
  int run = 0, trial = -1;
  for (size_t i = 0; i < data.samples.size(); ++i) {
    const ContactSample& s = data.samples[i];
    if (s.trial != trial) run = 0;
    trial = s.trial;
    double& fired = first.emplace(s.trial, -1.0).first->second;
    run = s.armed && s.time >= blank_s && p[i] >= fire ? run + 1 : 0;
    if (run >= consecutive && fired < 0) fired = s.time;
  }
  return first;
}

}  // namespace

std::vector<double> contactProbabilities(const TemporalConvNet& net, const ContactDataset& data) {
  std::vector<double> p;
  p.reserve(data.samples.size());
  const int rows = net.window() * net.signals();
  TemporalConvNet::Matrix x;
  TemporalConvNet::Vector logits;
  std::vector<TemporalConvNet::Matrix> work;
  for (size_t start = 0; start < data.samples.size(); start += 512) {
    const size_t n = std::min<size_t>(512, data.samples.size() - start);
    x.resize(rows, static_cast<Eigen::Index>(n));
    for (size_t i = 0; i < n; ++i) {
      const std::vector<float>& w = data.samples[start + i].window;
      if (static_cast<int>(w.size()) != rows) throw std::invalid_argument("contact window of another shape than the network's");
      x.col(static_cast<Eigen::Index>(i)) = Eigen::Map<const TemporalConvNet::Vector>(w.data(), rows);
    }
    net.forward(x, logits, work);
    for (size_t i = 0; i < n; ++i) p.push_back(1 / (1 + std::exp(-double(logits[static_cast<Eigen::Index>(i)]))));
  }
  return p;
}

nlohmann::json contactEvaluation(const ContactDataset& data, const std::vector<double>& p, double fire, int consecutive,
                                 double blank_s) {
  std::vector<bool> labels, armed_labels, armed_threshold_labels;
  std::vector<double> armed_p, armed_threshold;
  for (size_t i = 0; i < data.samples.size(); ++i) {
    const ContactSample& s = data.samples[i];
    labels.push_back(s.label);
    if (s.armed) {
      armed_labels.push_back(s.label);
      armed_p.push_back(p[i]);
      armed_threshold.push_back(s.threshold ? 1.0 : 0.0);
    }
  }
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json j;
  j["fire_probability"] = fire;
  j["fire_consecutive"] = consecutive;
  j["blank_s"] = blank_s;
  j["trials"] = data.trials.size();
  j["windows"] = {{"auroc", num(auroc(labels, p))}, {"at_fire_probability", countsJson(countAt(labels, p, fire))}};
  j["armed_windows"] = {{"auroc", num(auroc(armed_labels, armed_p))},
                        {"at_fire_probability", countsJson(countAt(armed_labels, armed_p, fire))},
                        {"threshold_detector", countsJson(countAt(armed_labels, armed_threshold, 0.5))}};
  const std::map<int, double> learned = learnedFirings(data, p, fire, consecutive, blank_s);
  std::vector<TrialFiring> ours, theirs;
  for (const ContactTrial& t : data.trials) {
    if (t.contact_at_reset) continue;  // touching already: no onset to time
    const auto it = learned.find(t.trial);
    ours.push_back({t.onset, it == learned.end() ? -1.0 : it->second});
    theirs.push_back({t.onset, t.threshold_fired});
  }
  j["latency"] = {{"learned", latencyJson(summarizeLatency(ours))}, {"threshold", latencyJson(summarizeLatency(theirs))}};
  return j;
}

std::string contactPredictionsCsv(const ContactDataset& data, const std::vector<double>& p) {
  std::ostringstream out;
  out.precision(6);
  out << "label,probability\n";
  for (size_t i = 0; i < data.samples.size(); ++i) out << (data.samples[i].label ? 1 : 0) << "," << p[i] << "\n";
  return out.str();
}

std::string contactTrialsCsv(const ContactDataset& data, const std::vector<double>& p, double fire, int consecutive, double blank_s) {
  const std::map<int, double> learned = learnedFirings(data, p, fire, consecutive, blank_s);
  std::ostringstream out;
  out.precision(6);
  out << "trial,scenario,onset_s,contact_at_reset,learned_fired_s,threshold_fired_s,line_speed,depth,push,pull,back_out,off_centre,moving_start,arrival\n";
  for (const ContactTrial& t : data.trials) {
    const auto it = learned.find(t.trial);
    out << t.trial << "," << t.scenario << "," << t.onset << "," << t.contact_at_reset << "," << (it == learned.end() ? -1.0 : it->second)
        << "," << t.threshold_fired << "," << t.line_speed << "," << t.depth << "," << t.push << "," << t.pull << "," << t.back_out
        << "," << t.off_centre << "," << t.moving_start << "," << t.arrival << "\n";
  }
  return out.str();
}

}  // namespace handover
