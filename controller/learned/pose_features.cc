#include "controller/learned/pose_features.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace handover {

int poseFeatureCount(const std::string& encoding) {
  if (encoding == "rpy") return 6;
  if (encoding == "rot6d") return 9;
  return 0;
}

void poseFeatures(const std::string& encoding, const Pose& T, float* out) {
  const Eigen::Vector3d p = T.translation();
  const Eigen::Matrix3d R = T.linear();
  for (int i = 0; i < 3; ++i) out[i] = static_cast<float>(p[i]);
  if (encoding == "rpy") {
    // R = Rz(yaw) Ry(pitch) Rx(roll)
    out[3] = static_cast<float>(std::atan2(R(2, 1), R(2, 2)));
    out[4] = static_cast<float>(std::asin(std::clamp(-R(2, 0), -1.0, 1.0)));
    out[5] = static_cast<float>(std::atan2(R(1, 0), R(0, 0)));
  } else if (encoding == "rot6d") {
    for (int i = 0; i < 3; ++i) {
      out[3 + i] = static_cast<float>(R(i, 0));
      out[6 + i] = static_cast<float>(R(i, 1));
    }
  } else {
    throw std::invalid_argument("poseFeatures: unknown encoding '" + encoding + "'");
  }
}

}  // namespace handover
