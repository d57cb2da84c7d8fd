#include "benchmarks/harness/reachability_dataset.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <thread>

#include "controller/common/fingerprint.h"
#include "controller/task/ik_reachability.h"
#include "sim/oracle/oracle_perception.h"
#include "sim/oracle/scenario_feasibility.h"

namespace handover {
namespace {

Pose randomPose(std::mt19937_64& rng, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> n(0, 1);
  Pose T = Pose::Identity();
  for (int i = 0; i < 3; ++i) T.translation()[i] = lo[i] + u(rng) * (hi[i] - lo[i]);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));  // uniform over the rotations
  T.linear() = q.normalized().toRotationMatrix();
  return T;
}

Pose perturbed(const Pose& T, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Vector3d d, axis;
  do d = Eigen::Vector3d(u(rng), u(rng), u(rng)); while (d.norm() > 1);
  do axis = Eigen::Vector3d(u(rng), u(rng), u(rng)); while (axis.norm() > 1 || axis.norm() < 1e-3);
  Pose P = T;
  P.translation() += 0.04 * d;
  P.linear() = Eigen::AngleAxisd(0.349 * u(rng), axis.normalized()).toRotationMatrix() * T.linear();
  return P;
}

DataSplit splitOf(const Eigen::Vector3d& p, const ReachabilityDatasetOptions& o) {
  std::uint64_t h = fnv1a(std::to_string(o.seed));
  for (int i = 0; i < 3; ++i) {
    const long cell = static_cast<long>(std::floor(p[i] / o.cell_m));
    h = fnv1a(std::to_string(h) + ":" + std::to_string(cell));
  }
  const double u = static_cast<double>(h % 1000003) / 1000003.0;
  return u < o.test_fraction ? DataSplit::test : u < o.test_fraction + o.validation_fraction ? DataSplit::validation : DataSplit::train;
}

}  // namespace

const char* splitName(DataSplit s) { return s == DataSplit::train ? "train" : s == DataSplit::validation ? "validation" : "test"; }

std::vector<Vec7> reachabilityLabelSeeds(const KinematicChain& chain, int count, std::uint64_t seed) {
  std::vector<Vec7> seeds = defaultIkSeeds();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const JointLimits& L = chain.limits();
  while (static_cast<int>(seeds.size()) < count) {
    Vec7 q;
    for (int i = 0; i < kDof; ++i) q[i] = L.q_min[i] + 0.05 + u(rng) * (L.q_max[i] - L.q_min[i] - 0.1);
    seeds.push_back(q);
  }
  return seeds;
}

std::vector<ReachabilitySample> makeReachabilityDataset(const ReachabilityDatasetOptions& o, const KinematicChain& chain,
                                                        const std::vector<Scenario>& scenarios) {
  std::vector<ReachabilitySample> samples;
  std::mt19937_64 rng(o.seed);
  for (int i = 0; i < o.workspace_poses; ++i) {
    ReachabilitySample s;
    s.T_base_tcp = randomPose(rng, o.workspace_min, o.workspace_max);
    s.split = splitOf(s.T_base_tcp.translation(), o);
    samples.push_back(s);
  }
  const OracleGraspConfig oracle;
  for (const Scenario& sc : scenarios) {
    const std::vector<OfferedGrasp> grasps = offeredGrasps(sc, oracle);
    if (grasps.empty()) continue;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const OfferedGrasp& g : grasps) centre += g.T_base_tcp.translation() / grasps.size();
    const DataSplit split = splitOf(centre, o);
    for (const OfferedGrasp& g : grasps) {
      samples.push_back({g.T_base_tcp, 0, split, sc.name, false});
      for (int k = 0; k < o.perturbations_per_grasp; ++k) samples.push_back({perturbed(g.T_base_tcp, rng), 0, split, sc.name, true});
    }
  }
  // No training position within the gap of a held-out one (a voxel hash of the held-out positions).
  if (o.train_gap_m > 0) {
    std::map<std::array<long, 3>, std::vector<Eigen::Vector3d>> held_out;
    auto voxel = [&](const Eigen::Vector3d& p) {
      return std::array<long, 3>{static_cast<long>(std::floor(p.x() / o.train_gap_m)), static_cast<long>(std::floor(p.y() / o.train_gap_m)),
                                 static_cast<long>(std::floor(p.z() / o.train_gap_m))};
    };
    for (const ReachabilitySample& s : samples)
      if (s.split != DataSplit::train) held_out[voxel(s.T_base_tcp.translation())].push_back(s.T_base_tcp.translation());
    auto near = [&](const Eigen::Vector3d& p) {
      const std::array<long, 3> v = voxel(p);
      for (long dx = -1; dx <= 1; ++dx)
        for (long dy = -1; dy <= 1; ++dy)
          for (long dz = -1; dz <= 1; ++dz) {
            const auto it = held_out.find({v[0] + dx, v[1] + dy, v[2] + dz});
            if (it == held_out.end()) continue;
            for (const Eigen::Vector3d& q : it->second)
              if ((q - p).norm() < o.train_gap_m) return true;
          }
      return false;
    };
    samples.erase(std::remove_if(samples.begin(), samples.end(),
                                 [&](const ReachabilitySample& s) { return s.split == DataSplit::train && near(s.T_base_tcp.translation()); }),
                  samples.end());
  }
  // Labels, in parallel; each sample's label depends only on its pose.
  const IkReachability ik(chain, reachabilityLabelSeeds(chain, o.ik_seeds, o.seed));
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i; (i = next++) < samples.size();) samples[i].label = ik.score(samples[i].T_base_tcp);
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, o.jobs); ++j) threads.emplace_back(work);
  for (std::thread& t : threads) t.join();
  return samples;
}

std::string reachabilityCsv(const std::vector<ReachabilitySample>& samples) {
  std::string csv = "x,y,z,qw,qx,qy,qz,label,split,group,perturbed\n";
  char buf[256];
  for (const ReachabilitySample& s : samples) {
    const Eigen::Vector3d& p = s.T_base_tcp.translation();
    const Eigen::Quaterniond q(s.T_base_tcp.linear());
    std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%s,%s,%d\n", p.x(), p.y(), p.z(), q.w(), q.x(), q.y(),
                  q.z(), s.label, splitName(s.split), s.group.c_str(), s.perturbed ? 1 : 0);
    csv += buf;
  }
  return csv;
}

}  // namespace handover
