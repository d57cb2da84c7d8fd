#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "app/contact_arrival_options.h"
#include "app/commands.h"
#include "benchmarks/harness/contact_evaluation.h"
#include "benchmarks/harness/suite.h"
#include "controller/common/scenes_dir.h"
#include "controller/common/write_file.h"
#include "controller/learned/learned_contact.h"
#include "sim/mjcf/scene_builder.h"

namespace handover::cli {

Command addContactEval(CLI::App& app) {
  struct Options {
    ContactDatasetOptions data;
    std::string out, model;
    double probability = 0.5;
    int consecutive = ContactConfig{}.learned_consecutive;
    double blank_s = ContactConfig{}.learned_blank_s;
    bool windows = false;
  };
  auto o = std::make_shared<Options>();
  o->data.seed = 1000;
  o->data.samples = 20000;
  o->data.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  CLI::App* c = app.add_subcommand("contact-eval", "Generates a fresh held-out contact set from a seed (the trials `handover train "
                                                   "contact` makes) and runs the shipped contact detector on it; writes "
                                                   "DIR/predictions.csv (label,probability per window), DIR/trials.csv (onset and "
                                                   "firing of the learned and the threshold detector per trial) and DIR/metrics.json.");
  c->add_option("--seed", o->data.seed, "seed of the set (the trainer reports on seed 1000; it trains on 1 and validates on 2)")->capture_default_str();
  c->add_option("--samples", o->data.samples, "windows")->capture_default_str()->check(CLI::Range(10, 10000000));
  c->add_option("--out", o->out, "folder to write")->required();
  c->add_option("--model", o->model, "a contact model file (default: the shipped scenes/models/contact.tcn)");
  c->add_option("--probability", o->probability, "the learned detector fires at this probability")->capture_default_str()->check(CLI::Range(0.01, 0.99));
  c->add_option("--consecutive", o->consecutive, "the learned detector fires after this many evaluations in a row at the probability (contact.learned_consecutive)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  c->add_option("--blank", o->blank_s, "seconds after the reset in which the learned detector's evaluations do not count (contact.learned_blank_s)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 5.0));
  c->add_flag("--windows", o->windows, "also write DIR/windows.csv: every window's trial, time from the reset, label, the "
                                       "threshold detector's output and the 100 signals");
  addContactArrivalOptions(*c, o->data);
  c->add_option("--jobs", o->data.jobs, "threads simulating the trials")->capture_default_str()->check(CLI::Range(1, 256));
  return [o] {
    namespace fs = std::filesystem;
    const std::string scenes = scenesDir();
    const TemporalConvNet net = LearnedContact::loadNet(o->model.empty() ? shippedContactModel(scenes) : o->model);
    checkWritableDir(o->out);
    ContactDatasetOptions d = o->data;
    d.window = net.window();
    d.period_s = net.period();
    const KinematicChain chain = KinematicChain::fromUrdfFile(pandaUrdfPath(scenes));
    const std::vector<Scenario> scenarios = loadSuiteScenarios("perception", scenes);
    const CollisionModel collision = CollisionModel::fromYamlFile(collisionSpheresPath(scenes), chain);
    const ContactDataset data = makeContactDataset(d, chain, collision, scenarios);
    const std::vector<double> p = contactProbabilities(net, data);
    const nlohmann::json metrics = contactEvaluation(data, p, o->probability, o->consecutive, o->blank_s);
    std::vector<std::pair<fs::path, std::string>> files{{fs::path(o->out) / "predictions.csv", contactPredictionsCsv(data, p)},
                                                        {fs::path(o->out) / "trials.csv", contactTrialsCsv(data, p, o->probability, o->consecutive, o->blank_s)},
                                                        {fs::path(o->out) / "metrics.json", metrics.dump(2) + "\n"}};
    if (o->windows) files.push_back({fs::path(o->out) / "windows.csv", contactDatasetCsv(data)});
    writeWholeSet(files);
    const nlohmann::json& w = metrics["windows"];
    const nlohmann::json& l = metrics["latency"];
    std::cout << "contact-eval: " << data.samples.size() << " windows of " << data.trials.size() << " trials; AUROC " << w["auroc"].dump()
              << ", F1 " << w["at_fire_probability"]["f1"].dump() << ", accuracy " << w["at_fire_probability"]["accuracy"].dump()
              << " (all-negative " << w["at_fire_probability"]["all_negative_accuracy"].dump() << "); latency median/p95 "
              << l["learned"]["median_ms"].dump() << "/" << l["learned"]["p95_ms"].dump() << " ms (threshold "
              << l["threshold"]["median_ms"].dump() << "/" << l["threshold"]["p95_ms"].dump() << "); " << o->out << "\n";
    return 0;
  };
}

}  // namespace handover::cli
