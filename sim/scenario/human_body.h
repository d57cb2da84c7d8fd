#pragma once
// Where the human giver stands and what they can reach (scenes/human/human.yaml), base frame, metres.
#include <cstdint>
#include <map>
#include <string>

#include "controller/common/types.h"

namespace handover {

struct HumanBody {
  std::string source;
  std::uint64_t fingerprint = 0;  // of the file's text
  Eigen::Vector3d shoulder{1.05, 0.0, 0.62};  // the giving arm's shoulder
  double reach = 0.72;                        // shoulder to palm centre with the arm extended
  double min_palm_height = 0.05;              // above the table top
  Eigen::Vector3d rest{1.05, -0.20, 0.30};    // hand at rest, outside the robot's reach (z: see rest_at_handover_height)
  bool rest_at_handover_height = true;        // the hand rises to the handover height before reaching out
  std::map<std::string, Eigen::Vector3d> locations;  // the paper's named handover places (palm centre)

  bool canReach(const Eigen::Vector3d& p_world_palm) const { return (p_world_palm - shoulder).norm() <= reach; }
  std::string locationNames() const;
};

HumanBody loadHumanBody(const std::string& path);
std::string humanBodyPath(const std::string& scenes_dir);

}  // namespace handover
