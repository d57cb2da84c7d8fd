// handover-train: trains the learned models with libtorch (a program of its own, so that only it links
// libtorch; `handover train ...` runs it). Models are written in the project's own format
// (controller/learned/mlp.h) and run by the project's own code.
#include <CLI/CLI.hpp>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "app/contact_arrival_options.h"
#include "app/train/torch_mlp.h"
#include "app/train/timing.h"
#include "app/train/torch_tcn.h"
#include "benchmarks/harness/contact_evaluation.h"
#include "benchmarks/harness/rank_metrics.h"
#include "benchmarks/harness/reachability_dataset.h"
#include "benchmarks/harness/suite.h"
#include "benchmarks/harness/yardstick_scene.h"
#include "controller/learned/learned_contact.h"
#include "controller/learned/learned_reachability.h"
#include "controller/common/input_error.h"
#include "controller/common/scenes_dir.h"
#include "controller/common/write_file.h"
#include "controller/learned/pose_features.h"
#include "sim/mjcf/scene_builder.h"

namespace handover {
namespace {

struct ReachabilityOptions {
  std::string out;
  ReachabilityDatasetOptions data;
  MlpTraining training;
  bool install = false;
};

// Per pose: what the network's speed scales with.
int multiplyAdds(const std::string& encoding, const std::vector<int>& hidden) {
  int in = poseFeatureCount(encoding), n = 0;
  for (int h : hidden) {
    n += in * h;
    in = h;
  }
  return n + in;
}

Mlp::Matrix features(const std::string& encoding, const std::vector<const ReachabilitySample*>& s) {
  Mlp::Matrix x(poseFeatureCount(encoding), s.size());
  for (size_t i = 0; i < s.size(); ++i) poseFeatures(encoding, s[i]->T_base_tcp, x.col(i).data());
  return x;
}

// Scoring 100 grasp poses in one batch, in yardstick steps measured alternately with it (the VM's speed
// drifts): the median over 20 rounds of 200 batches and 2000 steps each.
double hundredGraspsInSteps(const Mlp& net, const std::vector<const ReachabilitySample*>& poses_from) {
  const LearnedReachability model(net);
  std::vector<Pose> poses;
  for (size_t i = 0; i < 100 && i < poses_from.size(); ++i) poses.push_back(poses_from[i]->T_base_tcp);
  std::vector<double> scores;
  return physicsStepsPerCall([&] { model.scoreBatch(poses, scores); }, 200, 2000);
}

Mlp::Vector labels(const std::vector<const ReachabilitySample*>& s) {
  Mlp::Vector y(s.size());
  for (size_t i = 0; i < s.size(); ++i) y[i] = static_cast<float>(s[i]->label);
  return y;
}

int trainReachability(const ReachabilityOptions& o) {
  namespace fs = std::filesystem;
  checkWritableDir(o.out);
  const std::string scenes = scenesDir();
  const KinematicChain chain = KinematicChain::fromUrdfFile(pandaUrdfPath(scenes));
  const std::vector<Scenario> scenarios = loadSuiteScenarios("perception", scenes);
  std::fprintf(stderr, "reachability: labelling %d workspace poses and the offered grasps of %zu scenarios (%d IK seeds each)\n",
               o.data.workspace_poses, scenarios.size(), o.data.ik_seeds);
  const std::vector<ReachabilitySample> data = makeReachabilityDataset(o.data, chain, scenarios);
  writeWhole(fs::path(o.out) / "reachability_dataset.csv", reachabilityCsv(data));
  std::vector<const ReachabilitySample*> split[3];
  for (const ReachabilitySample& s : data) split[static_cast<int>(s.split)].push_back(&s);
  std::fprintf(stderr, "reachability: %zu train, %zu validation, %zu test samples\n", split[0].size(), split[1].size(), split[2].size());

  nlohmann::json metrics;
  metrics["samples"] = {{"train", split[0].size()}, {"validation", split[1].size()}, {"test", split[2].size()}};
  metrics["options"] = {{"workspace_poses", o.data.workspace_poses}, {"perturbations_per_grasp", o.data.perturbations_per_grasp},
                        {"ik_seeds", o.data.ik_seeds}, {"cell_m", o.data.cell_m}, {"train_gap_m", o.data.train_gap_m}, {"seed", o.data.seed},
                        {"epochs", o.training.epochs}, {"batch", o.training.batch}, {"learning_rate", o.training.learning_rate}};
  // The paper's network, the same on a continuous rotation encoding, and narrower ones for speed.
  struct Variant {
    std::string name, encoding;
    std::vector<int> hidden;
  };
  const std::vector<Variant> variants = {{"rpy", "rpy", {64, 64, 64, 64, 64}},
                                         {"rot6d", "rot6d", {64, 64, 64, 64, 64}},
                                         {"rot6d_40", "rot6d", {40, 40, 40, 40, 40}},
                                         {"rot6d_32", "rot6d", {32, 32, 32, 32, 32}},
                                         {"rot6d_small", "rot6d", {32, 32, 32}}};
  std::vector<std::pair<double, double>> validation;  // Spearman, 100 grasps in physics steps
  for (const Variant& v : variants) {
    const std::string& encoding = v.encoding;
    MlpTraining training = o.training;
    training.hidden = v.hidden;
    const auto t0 = std::chrono::steady_clock::now();
    const Mlp::Matrix x_test = features(encoding, split[2]);
    TorchCheck check{&x_test, {}};
    const Mlp net = trainMlp("reachability", encoding, features(encoding, split[0]), labels(split[0]), features(encoding, split[1]),
                             labels(split[1]), training, [&](int epoch, double train, double val) {
                               if (epoch % 20 == 0 || epoch + 1 == o.training.epochs)
                                 std::fprintf(stderr, "  %s epoch %d: loss %.4f, validation %.4f\n", v.name.c_str(), epoch, train, val);
                             }, &check);
    const double train_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    net.save((fs::path(o.out) / ("reachability_" + v.name + ".mlp")).string());
    size_t weights = 0;
    for (const Mlp::Layer& l : net.layers()) weights += l.W.size() + l.b.size();
    nlohmann::json m;
    m["hundred_grasps_in_physics_steps"] = hundredGraspsInSteps(net, split[2]);
    m["encoding"] = encoding;
    m["hidden"] = v.hidden;
    m["weights"] = weights;
    m["multiply_adds"] = multiplyAdds(encoding, v.hidden);
    for (int k : {1, 2}) {
      const Mlp::Matrix x = features(encoding, split[k]);
      Mlp::Vector y;
      std::vector<Mlp::Matrix> work;
      net.forward(x, y, work);
      std::vector<double> model(y.data(), y.data() + y.size()), ik, workspace_model, workspace_ik, grasp_model, grasp_ik;
      std::vector<std::string> group;
      for (size_t i = 0; i < split[k].size(); ++i) {
        ik.push_back(split[k][i]->label);
        group.push_back(split[k][i]->perturbed ? "" : split[k][i]->group);
        if (split[k][i]->group.empty()) {
          workspace_model.push_back(model[i]);
          workspace_ik.push_back(ik[i]);
        } else if (!split[k][i]->perturbed) {
          grasp_model.push_back(model[i]);
          grasp_ik.push_back(ik[i]);
        }
      }
      const TopOneAgreement exact = topOneAgreement(group, model, ik), near = topOneAgreement(group, model, ik, 0.01);
      const std::string name = k == 1 ? "validation" : "test";
      m[name] = {{"spearman", spearman(model, ik)}, {"spearman_workspace", spearman(workspace_model, workspace_ik)},
                 {"spearman_offered_grasps", spearman(grasp_model, grasp_ik)},
                 {"top1_groups", exact.groups}, {"top1_exact", exact.rate()}, {"top1_within_0.01", near.rate()}};
      if (k == 2) {
        // The project's inference of the exported network against the trained torch module's, held-out poses.
        const std::vector<float>& torch_out = check.outputs;
        double diff = 0;
        for (size_t i = 0; i < torch_out.size(); ++i) diff = std::max(diff, std::abs(double(torch_out[i]) - model[i]));
        m["max_abs_diff_to_libtorch"] = diff;
      }
    }
    m["train_seconds"] = train_s;
    metrics[v.name] = m;
    validation.push_back({m["validation"]["spearman_offered_grasps"].get<double>(), m["hundred_grasps_in_physics_steps"].get<double>()});
    std::fprintf(stderr, "reachability %s: 100 grasps in %.2f physics steps; validation Spearman on offered grasps %.3f; test Spearman %.3f (workspace %.3f), top-1 %d/%d exact, %.2f within 0.01; %.0f s\n",
                 v.name.c_str(), m["hundred_grasps_in_physics_steps"].get<double>(), m["validation"]["spearman_offered_grasps"].get<double>(), m["test"]["spearman"].get<double>(), m["test"]["spearman_workspace"].get<double>(),
                 static_cast<int>(std::lround(m["test"]["top1_exact"].get<double>() * m["test"]["top1_groups"].get<int>())),
                 m["test"]["top1_groups"].get<int>(), m["test"]["top1_within_0.01"].get<double>(), train_s);
  }
  // Shipped: the best validation Spearman on the offered grasps, the sets the -R methods choose from (over
  // the workspace poses a small network ranks nearly as well, within a grasp set not always); the speed is
  // recorded, not chosen by (it would make the choice depend on the machine's load); the test split decides nothing.
  size_t chosen = 0;
  for (size_t i = 1; i < variants.size(); ++i)
    if (validation[i].first > validation[chosen].first) chosen = i;
  const std::string best = variants[chosen].name;
  metrics["chosen"] = best;
  metrics["chosen_by"] = "the best validation Spearman on the offered grasps";
  writeWhole(fs::path(o.out) / "reachability_metrics.json", metrics.dump(2) + "\n");
  if (o.install) {
    // The model and its metrics replaced together, each whole (write_file.h).
    std::ifstream in(fs::path(o.out) / ("reachability_" + best + ".mlp"), std::ios::binary);
    const std::string model((std::istreambuf_iterator<char>(in)), {});
    writeWholeSet({{fs::path(scenes) / "models" / "reachability.mlp", model},
                   {fs::path(scenes) / "models" / "reachability_metrics.json", metrics.dump(2) + "\n"}});
    std::fprintf(stderr, "reachability: installed the %s model as %s/models/reachability.mlp\n", best.c_str(), scenes.c_str());
  }
  std::cout << "reachability: " << o.out << "/reachability_{rpy,rot6d,rot6d_40,rot6d_32,rot6d_small}.mlp, reachability_metrics.json, "
            << "reachability_dataset.csv; chosen by validation: " << best << "\n";
  return 0;
}


struct ContactOptions {
  ContactOptions() { data.samples = 160000; }
  std::string out;
  ContactDatasetOptions data;
  int validation_samples = 20000, test_samples = 40000;
  std::vector<std::string> variants = {"paper", "small"};
  int stride = 4;  // training and validation windows 40 ms apart: four times the trials; the test set has them all
  std::uint64_t test_seed = 1000;  // `handover contact-eval`'s default: the same held-out set
  TcnTraining training;
  double fire_probability = 0.5;
  bool install = false;
};

TemporalConvNet::Matrix windowColumns(const ContactDataset& d) {
  const Eigen::Index rows = d.samples.empty() ? 0 : static_cast<Eigen::Index>(d.samples.front().window.size());
  TemporalConvNet::Matrix x(rows, static_cast<Eigen::Index>(d.samples.size()));
  for (size_t i = 0; i < d.samples.size(); ++i)
    x.col(static_cast<Eigen::Index>(i)) = Eigen::Map<const TemporalConvNet::Vector>(d.samples[i].window.data(), rows);
  return x;
}

std::vector<float> windowLabels(const ContactDataset& d) {
  std::vector<float> y;
  for (const ContactSample& s : d.samples) y.push_back(s.label ? 1.0f : 0.0f);
  return y;
}

// One window through the network (as LearnedContact runs it every sample), in yardstick steps measured
// alternately with it: the median over 20 rounds.
double windowInSteps(const TemporalConvNet& net, const TemporalConvNet::Matrix& x) {
  const TemporalConvNet::Matrix one = x.leftCols(1);
  TemporalConvNet::Vector logit;
  std::vector<TemporalConvNet::Matrix> work;
  return physicsStepsPerCall([&] { net.forward(one, logit, work); }, 50, 1000);
}

int trainContact(const ContactOptions& o) {
  namespace fs = std::filesystem;
  checkWritableDir(o.out);
  const std::string scenes = scenesDir();
  const KinematicChain chain = KinematicChain::fromUrdfFile(pandaUrdfPath(scenes));
  const std::vector<Scenario> scenarios = loadSuiteScenarios("perception", scenes);
  const CollisionModel collision = CollisionModel::fromYamlFile(collisionSpheresPath(scenes), chain);
  auto make = [&](std::uint64_t seed, int samples, int stride, const char* what) {
    ContactDatasetOptions d = o.data;
    d.seed = seed;
    d.stride = stride;
    d.samples = samples;
    const auto t0 = std::chrono::steady_clock::now();
    ContactDataset data = makeContactDataset(d, chain, collision, scenarios);
    int positives = 0;
    for (const ContactSample& s : data.samples) positives += s.label;
    std::fprintf(stderr, "contact: %s set, seed %llu: %zu windows of %zu trials, %.1f%% in contact (%.0f s)\n", what,
                 static_cast<unsigned long long>(seed), data.samples.size(), data.trials.size(),
                 100.0 * positives / std::max<size_t>(1, data.samples.size()),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return data;
  };
  const ContactDataset train = make(o.data.seed, o.data.samples, o.stride, "training");
  const ContactDataset validation = make(o.data.seed + 1, o.validation_samples, o.stride, "validation");
  const ContactDataset test = make(o.test_seed, o.test_samples, 1, "test");
  writeWhole(fs::path(o.out) / "contact_dataset.csv", contactDatasetCsv(train));
  const TemporalConvNet::Matrix x_train = windowColumns(train), x_val = windowColumns(validation), x_test = windowColumns(test);

  nlohmann::json metrics;
  metrics["options"] = {{"samples", o.data.samples}, {"validation_samples", o.validation_samples}, {"test_samples", o.test_samples},
                        {"seed", o.data.seed}, {"validation_seed", o.data.seed + 1}, {"test_seed", o.test_seed},
                        {"window", o.data.window}, {"stride", o.stride}, {"line_start_s", o.data.line_start_s}, {"period_s", o.data.period_s}, {"epochs", o.training.epochs},
                        {"batch", o.training.batch}, {"learning_rate", o.training.learning_rate},
                        {"fire_probability", o.fire_probability}, {"moving_start", o.data.moving_start},
                        {"method_arrival", o.data.method_arrival}};
  // The paper's widths, and a smaller one (its weights in git are 16x fewer bytes).
  struct Variant {
    std::string name;
    TcnShape shape;
  };
  TcnShape small;
  small.encoder = {64, 128};
  small.temporal_channels = 128;
  small.head = {64};
  std::vector<Variant> variants;
  for (const std::string& name : o.variants) variants.push_back({name, name == "paper" ? TcnShape{} : small});
  std::vector<double> validation_auroc;
  std::vector<size_t> sizes;
  for (const Variant& v : variants) {
    TcnTraining training = o.training;
    training.shape = v.shape;
    const auto t0 = std::chrono::steady_clock::now();
    TcnCheck check{&x_test, {}};
    int kept_epoch = -1;
    const TemporalConvNet net = trainTcn(x_train, windowLabels(train), x_val, windowLabels(validation), o.data.window, o.data.period_s,
                                         training, [&](int epoch, double loss, double val) {
                                           if (epoch % 5 == 0 || epoch + 1 == training.epochs)
                                             std::fprintf(stderr, "  %s epoch %d: loss %.4f, validation %.4f\n", v.name.c_str(), epoch, loss, val);
                                         }, &check, &kept_epoch);
    const double train_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    net.save((fs::path(o.out) / ("contact_" + v.name + ".tcn")).string());
    nlohmann::json m;
    m["weights"] = net.weightCount();
    m["encoder"] = v.shape.encoder;
    m["temporal_channels"] = v.shape.temporal_channels;
    m["temporal_kernels"] = v.shape.temporal_kernels;
    m["head"] = v.shape.head;
    m["train_seconds"] = train_s;
    m["kept_epoch"] = kept_epoch;
    m["window_in_physics_steps"] = windowInSteps(net, x_test);
    m["validation"] = contactEvaluation(validation, contactProbabilities(net, validation), o.fire_probability);
    const std::vector<double> p_test = contactProbabilities(net, test);
    m["test"] = contactEvaluation(test, p_test, o.fire_probability);
    TemporalConvNet::Vector ours;
    std::vector<TemporalConvNet::Matrix> work;
    net.forward(x_test, ours, work);
    double diff = 0;
    for (size_t i = 0; i < check.logits.size(); ++i) diff = std::max(diff, std::abs(double(check.logits[i]) - ours[static_cast<Eigen::Index>(i)]));
    m["max_abs_logit_diff_to_libtorch"] = diff;
    validation_auroc.push_back(m["validation"]["windows"]["auroc"].is_number() ? m["validation"]["windows"]["auroc"].get<double>() : 0.0);
    sizes.push_back(net.weightCount());
    const nlohmann::json& t = m["test"];
    auto num = [](const nlohmann::json& j) { return j.is_number() ? j.get<double>() : NAN; };
    std::fprintf(stderr, "contact %s: validation AUROC %.4f; test AUROC %.4f, F1 %.3f, accuracy %.3f (all-negative %.3f); latency median %.0f ms (threshold %.0f); %.0f s\n",
                 v.name.c_str(), validation_auroc.back(), num(t["windows"]["auroc"]), num(t["windows"]["at_fire_probability"]["f1"]),
                 num(t["windows"]["at_fire_probability"]["accuracy"]), num(t["windows"]["at_fire_probability"]["all_negative_accuracy"]),
                 num(t["latency"]["learned"]["median_ms"]), num(t["latency"]["threshold"]["median_ms"]), train_s);
    metrics[v.name] = m;
  }
  // Shipped: the smallest network within 0.005 of the best validation AUROC (fixed before any test
  // result; the weights are committed). The test set decides nothing.
  double best = 0;
  for (double a : validation_auroc) best = std::max(best, a);
  size_t chosen = 0;
  for (size_t i = 0; i < variants.size(); ++i)
    if (validation_auroc[i] >= best - 0.005 && (validation_auroc[chosen] < best - 0.005 || sizes[i] < sizes[chosen])) chosen = i;
  metrics["chosen"] = variants[chosen].name;
  metrics["chosen_by"] = "the fewest weights within 0.005 of the best validation AUROC";
  writeWhole(fs::path(o.out) / "contact_metrics.json", metrics.dump(2) + "\n");
  if (o.install) {
    std::ifstream in(fs::path(o.out) / ("contact_" + variants[chosen].name + ".tcn"), std::ios::binary);
    const std::string model((std::istreambuf_iterator<char>(in)), {});
    writeWholeSet({{fs::path(scenes) / "models" / "contact.tcn", model},
                   {fs::path(scenes) / "models" / "contact_metrics.json", metrics.dump(2) + "\n"}});
    std::fprintf(stderr, "contact: installed the %s model as %s/models/contact.tcn\n", variants[chosen].name.c_str(), scenes.c_str());
  }
  std::string trained;
  for (const Variant& v : variants) trained += (trained.empty() ? "" : ",") + v.name;
  std::cout << "contact: " << o.out << "/contact_{" << trained << "}.tcn, contact_metrics.json, contact_dataset.csv; chosen by validation: "
            << variants[chosen].name << "\n";
  return 0;
}

}  // namespace
}  // namespace handover

int main(int argc, char** argv) {
  using namespace handover;
  CLI::App app("handover-train: trains the learned models with libtorch (run as `handover train ...`).", "handover train");
  app.require_subcommand(1);
  auto r = std::make_shared<ReachabilityOptions>();
  r->data.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  CLI::App* reach = app.add_subcommand("reachability", "The reachability dataset (IK labels, split by region), the paper's MLP "
                                                       "(x, y, z, roll, pitch, yaw) and a rot6d variant, compared on the test split");
  reach->add_option("--out", r->out, "folder for the dataset, both models and the metrics")->required();
  reach->add_option("--poses", r->data.workspace_poses, "workspace poses")->capture_default_str()->check(CLI::Range(10, 1000000));
  reach->add_option("--perturbations", r->data.perturbations_per_grasp, "perturbed copies of each offered grasp")->capture_default_str()->check(CLI::Range(0, 100));
  reach->add_option("--ik-seeds", r->data.ik_seeds, "IK seeds per label")->capture_default_str()->check(CLI::Range(3, 1000));
  reach->add_option("--epochs", r->training.epochs, "training epochs")->capture_default_str()->check(CLI::Range(1, 100000));
  reach->add_option("--seed", r->data.seed, "seed of the dataset and the training")->capture_default_str();
  reach->add_option("--jobs", r->data.jobs, "threads labelling the dataset (training runs on one)")->capture_default_str()->check(CLI::Range(1, 256));
  reach->add_flag("--install", r->install, "copy the model chosen by validation to scenes/models/reachability.mlp");
  auto c = std::make_shared<ContactOptions>();
  c->data.jobs = r->data.jobs;
  CLI::App* contact = app.add_subcommand("contact", "The contact dataset (simulated grasp lines, pushes and pulls, labelled by the "
                                                    "simulator's contacts), the paper's temporal conv net and a smaller one, compared on a held-out set");
  contact->add_option("--out", c->out, "folder for the dataset, both models and the metrics")->required();
  contact->add_option("--samples", c->data.samples, "training windows")->capture_default_str()->check(CLI::Range(100, 10000000));
  contact->add_option("--validation-samples", c->validation_samples, "validation windows")->capture_default_str()->check(CLI::Range(100, 10000000));
  contact->add_option("--test-samples", c->test_samples, "held-out test windows")->capture_default_str()->check(CLI::Range(100, 10000000));
  contact->add_option("--test-seed", c->test_seed, "seed of the test set (contact-eval's default)")->capture_default_str();
  contact->add_option("--stride", c->stride, "keep every n-th window of a training or validation trial")->capture_default_str()->check(CLI::Range(1, 100));
  contact->add_option("--line-start", c->data.line_start_s, "seconds after the detector's reset (the line's start, or a wait before it) whose windows are all kept, whatever the stride")
      ->capture_default_str()->check(CLI::Range(0.0, 10.0));
  addContactArrivalOptions(*contact, c->data);
  contact->add_option("--epochs", c->training.epochs, "training epochs")->capture_default_str()->check(CLI::Range(1, 100000));
  contact->add_option("--seed", c->data.seed, "seed of the training set (validation: seed + 1) and of the training")->capture_default_str();
  contact->add_option("--jobs", c->data.jobs, "threads simulating the trials (training runs on one)")->capture_default_str()->check(CLI::Range(1, 256));
  contact->add_option("--variants", c->variants, "networks to train: paper (the paper's widths), small")
      ->capture_default_str()->check(CLI::IsMember({"paper", "small"}));
  contact->add_flag("--install", c->install, "copy the model chosen by validation to scenes/models/contact.tcn");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  torch::set_num_threads(1);  // deterministic for a seed
  try {
    r->training.seed = r->data.seed;
    if (reach->parsed()) return trainReachability(*r);
    c->training.seed = c->data.seed;
    if (contact->parsed()) return trainContact(*c);
  } catch (const InputError& e) {
    std::cerr << "handover train: " << e.what() << "\n";
    return 2;
  } catch (const OutputError& e) {
    std::cerr << "handover train: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {  // libtorch's errors, the file system's
    std::cerr << "handover train: " << e.what() << "\n";
    return 3;
  }
  return 2;
}
