#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/cli_args.h"
#include "app/commands.h"
#include "benchmarks/harness/reachability_dataset.h"
#include "controller/common/input_error.h"
#include "controller/common/scenes_dir.h"
#include "controller/common/write_file.h"
#include "controller/learned/learned_reachability.h"
#include "controller/task/ik_reachability.h"
#include "sim/mjcf/scene_builder.h"

namespace handover::cli {

namespace {

std::vector<Pose> readPoses(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the file");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, "line 1", "empty: expected the header x,y,z,qw,qx,qy,qz");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "x,y,z,qw,qx,qy,qz") throw InputError(path, "line 1", "expected the header x,y,z,qw,qx,qy,qz, found '" + line + "'");
  std::vector<Pose> poses;
  for (int n = 2; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::stringstream s(line);
    double v[7];
    std::string field;
    int k = 0;
    for (; k < 7 && std::getline(s, field, ','); ++k) {
      size_t used = 0;
      try {
        v[k] = std::stod(field, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != field.size() || !std::isfinite(v[k]))
        throw InputError(path, "line " + std::to_string(n), "field " + std::to_string(k + 1) + " '" + field + "' is not a finite number");
    }
    if (k != 7 || std::getline(s, field, ',')) throw InputError(path, "line " + std::to_string(n), "expected 7 numbers");
    const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1) > 1e-3) throw InputError(path, "line " + std::to_string(n), "the quaternion is not of unit length");
    Pose T = Pose::Identity();
    T.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
    T.linear() = q.normalized().toRotationMatrix();
    poses.push_back(T);
  }
  return poses;
}

}  // namespace

Command addReachability(CLI::App& app) {
  auto poses = std::make_shared<std::string>(), out = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand("reachability", "Scores TCP poses (CSV x,y,z,qw,qx,qy,qz, base frame) by the shipped "
                                                   "learned reachability model and by the IK score it was trained to predict "
                                                   "(16 seeds, as `handover train reachability`'s labels); writes the same "
                                                   "columns plus learned and ik.");
  c->add_option("--poses", *poses, "CSV with the header x,y,z,qw,qx,qy,qz")->required();
  c->add_option("--out", *out, "CSV to write")->required();
  return [poses, out] {
    const std::vector<Pose> T = readPoses(*poses);
    const std::string scenes = scenesDir();
    const LearnedReachability learned = LearnedReachability::load(shippedReachabilityModel(scenes));
    const KinematicChain chain = KinematicChain::fromUrdfFile(pandaUrdfPath(scenes));
    const IkReachability ik(chain, reachabilityLabelSeeds(chain, 16, 1));
    std::vector<double> scores;
    learned.scoreBatch(T, scores);
    std::string csv = "x,y,z,qw,qx,qy,qz,learned,ik\n";
    char buf[256];
    for (size_t i = 0; i < T.size(); ++i) {
      const Eigen::Vector3d& p = T[i].translation();
      const Eigen::Quaterniond q(T[i].linear());
      std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.6g,%.6g\n", p.x(), p.y(), p.z(), q.w(), q.x(), q.y(),
                    q.z(), scores[i], ik.score(T[i]));
      csv += buf;
    }
    writeWhole(*out, csv);
    std::cout << "reachability: " << T.size() << " poses scored; " << *out << "\n";
    return 0;
  };
}

}  // namespace handover::cli
