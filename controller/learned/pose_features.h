#pragma once
// A TCP pose as a learned model's input. rpy: x, y, z and roll, pitch, yaw (the paper's 6 inputs; the
// angles jump at +-pi and near pitch +-pi/2); rot6d: x, y, z and the rotation's first two columns (9
// inputs, continuous over the rotations: Zhou et al. 2019).
#include <string>

#include "controller/common/types.h"

namespace handover {

// Inputs of an encoding, or 0 if there is no such encoding.
int poseFeatureCount(const std::string& encoding);
// Writes poseFeatureCount(encoding) floats; `encoding` must be known.
void poseFeatures(const std::string& encoding, const Pose& T, float* out);

}  // namespace handover
