#pragma once
// The renderer's per-pixel geom ids turned into the masks the vision stack is measured against: the
// human hand (palm, fingers, forearm) and the object. For measuring only: no module of the vision path
// reads them.
#include <cstdint>
#include <vector>

#include "perception/rgbd_frame.h"
#include "sim/mujoco/world.h"

namespace handover {

struct GroundTruthMasks {
  std::vector<uint8_t> hand, object;  // width * height, 1 = belongs
  int hand_pixels = 0, object_pixels = 0;
};

// From a frame rendered with segmentation (RenderOptions::segmentation); empty masks without.
GroundTruthMasks groundTruthMasks(const World& world, const RgbdFrame& frame);

// |a and b| / |a or b|; 1 when both are empty.
double maskIou(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b);

}  // namespace handover
