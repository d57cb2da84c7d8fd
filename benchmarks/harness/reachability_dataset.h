#pragma once
// The learned reachability model's data: TCP poses over the handover workspace, the grasps the oracle
// offers on every shipped scenario, and those grasps perturbed, each labelled with the IK score
// (IkReachability over many seeds: the best joint-limit weighted manipulability over the arm's redundancy,
// minus the pose distance where no IK solution exists). Split by region: the workspace is cut into cells
// and each cell is train, validation or test as a whole (a seeded hash), so a held-out pose has no
// training pose beside it (training poses within train_gap_m of a held-out one, across a cell border or
// beside a scenario's grasps, are dropped); a scenario's grasps go with the cell of their centroid. Seeded: the same
// options give the same samples, whatever the number of jobs.
#include <cstdint>
#include <string>
#include <vector>

#include "controller/common/types.h"
#include "controller/kinematics/kinematic_chain.h"
#include "sim/scenario/scenario.h"

namespace handover {

enum class DataSplit { train = 0, validation = 1, test = 2 };
const char* splitName(DataSplit s);

struct ReachabilitySample {
  Pose T_base_tcp = Pose::Identity();
  double label = 0;
  DataSplit split = DataSplit::train;
  std::string group;  // the scenario of a suite grasp (or its perturbation); empty for workspace poses
  bool perturbed = false;
};

struct ReachabilityDatasetOptions {
  int workspace_poses = 20000;
  int perturbations_per_grasp = 4;   // within 4 cm and 20 degrees of each offered grasp
  int ik_seeds = 16;                 // defaultIkSeeds and random configurations, drawn once
  double cell_m = 0.15;              // the split's cells
  double train_gap_m = 0.05;         // no training position this near a validation or test position
  double validation_fraction = 0.15, test_fraction = 0.15;
  std::uint64_t seed = 1;
  int jobs = 1;
  Eigen::Vector3d workspace_min{0.15, -0.65, 0.02}, workspace_max{0.85, 0.65, 0.80};  // the task's
};

// The IK seeds the labels use (the same for `handover reachability`'s `ik` column).
std::vector<Vec7> reachabilityLabelSeeds(const KinematicChain& chain, int count, std::uint64_t seed);

std::vector<ReachabilitySample> makeReachabilityDataset(const ReachabilityDatasetOptions& options,
                                                        const KinematicChain& chain,
                                                        const std::vector<Scenario>& scenarios);

// CSV: x,y,z,qw,qx,qy,qz,label,split,group,perturbed.
std::string reachabilityCsv(const std::vector<ReachabilitySample>& samples);

}  // namespace handover
