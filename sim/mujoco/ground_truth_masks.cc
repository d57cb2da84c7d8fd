#include "sim/mujoco/ground_truth_masks.h"

#include "sim/mjcf/human_names.h"

namespace handover {

GroundTruthMasks groundTruthMasks(const World& world, const RgbdFrame& frame) {
  GroundTruthMasks gt;
  const mjModel* m = world.model();
  const int hand_body = world.id(mjOBJ_BODY, human::kHandBody), object_body = world.id(mjOBJ_BODY, human::kObjectBody);
  gt.hand.assign(frame.segmentation.size(), 0);
  gt.object.assign(frame.segmentation.size(), 0);
  for (size_t i = 0; i < frame.segmentation.size(); ++i) {
    const int geom = frame.segmentation[i];
    if (geom < 0 || geom >= m->ngeom) continue;
    const int body = m->geom_bodyid[geom];
    if (body == hand_body) gt.hand[i] = 1, ++gt.hand_pixels;
    if (body == object_body) gt.object[i] = 1, ++gt.object_pixels;
  }
  return gt;
}

double maskIou(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  long both = 0, either = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
    both += a[i] && b[i];
    either += a[i] || b[i];
  }
  return either ? static_cast<double>(both) / either : 1.0;
}

}  // namespace handover
