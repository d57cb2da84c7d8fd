#include "controller/pipeline/speed_scale.h"

#include <cmath>

#include "controller/common/input_error.h"

namespace handover {
namespace {
void check(double s) {
  if (!(s > 0 && s <= 1)) throw InputError("--speed-scale", "", "must be in (0, 1], not " + std::to_string(s));
}
}  // namespace

JointLimits speedScaledLimits(const JointLimits& limits, double s) {
  check(s);
  JointLimits l = limits;
  l.dq_max *= s;
  l.ddq_max *= s * s;
  l.dddq_max *= s * s * s;
  return l;
}

PipelineConfig speedScaledPipeline(PipelineConfig c, double s) {
  check(s);
  c.task.line_speed *= s;
  c.task.close_speed *= s;
  c.reactive.max_speed *= s;
  c.reactive.max_angular_speed *= s;
  c.reactive.line_speed *= s;
  c.rmpflow.max_speed *= s;
  c.rmpflow.max_angular_speed *= s;
  c.proposal.speed *= s;
  c.proposal.angular_speed *= s;
  return c;
}

}  // namespace handover
