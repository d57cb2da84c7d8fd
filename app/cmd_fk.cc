#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli_args.h"
#include "app/commands.h"
#include "controller/kinematics/kinematic_chain.h"
#include "sim/mjcf/scene_builder.h"

namespace handover::cli {
namespace {

nlohmann::json poseJson(const Pose& T) {
  const Eigen::Quaterniond q(T.linear());
  const Eigen::Vector3d p = T.translation();
  return {{"pos", {p.x(), p.y(), p.z()}}, {"quat", {q.w(), q.x(), q.y(), q.z()}}};
}

int printPoses(const std::vector<double>& values) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(pandaUrdfPath(scenesDir()));
  Vec7 q;
  for (int i = 0; i < kDof; ++i) {
    q[i] = values[i];
    const JointLimits& L = chain.limits();
    if (q[i] < L.q_min[i] || q[i] > L.q_max[i])
      throw UsageError("--q: joint " + std::to_string(i + 1) + " value " + std::to_string(q[i]) + " outside [" +
                       std::to_string(L.q_min[i]) + ", " + std::to_string(L.q_max[i]) + "]");
  }
  std::vector<Pose> frames;
  chain.forward(q, frames);
  nlohmann::json out;
  out["flange"] = poseJson(frames[chain.frameIndex("panda_link8")]);
  out["hand"] = poseJson(frames[chain.frameIndex("panda_hand")]);
  out["tcp"] = poseJson(frames[chain.frameIndex("panda_hand_tcp")]);
  std::cout << out.dump() << "\n";
  return 0;
}

}  // namespace

Command addFk(CLI::App& app) {
  auto text = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand("fk", "Poses of the flange, hand and TCP in the base frame for a joint vector (JSON).");
  c->add_option("--q", *text, "seven joint angles, rad, comma-separated: q1,...,q7")->required();
  return [text] { return printPoses(parseNumbers("--q", *text, kDof)); };
}

}  // namespace handover::cli
