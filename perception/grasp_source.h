#pragma once
// Where grasps come from: a perception pipeline on a real robot, an oracle in simulation.
#include <vector>

#include "perception/grasp.h"

namespace handover {

class GraspSource {
 public:
  virtual ~GraspSource() = default;
  // Grasps on the object the human holds, as seen at time `t` (s); empty if there is no object in view.
  // Called at the grasp generation rate (5 Hz in the paper).
  virtual std::vector<GraspCandidate> generate(double t) = 0;
};

}  // namespace handover
