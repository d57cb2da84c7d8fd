#pragma once
// A robot run at a fraction s of its speed (`handover robot --speed-scale`): every limit that bounds how
// fast it moves is scaled as a trajectory slowed down by s would be (velocity s, acceleration s^2,
// jerk s^3), and every task-space speed cap by s. Positions and torques are unchanged.
#include "controller/kinematics/joint_limits.h"
#include "controller/pipeline/pipeline_config.h"

namespace handover {

// Throws InputError unless 0 < s <= 1.
JointLimits speedScaledLimits(const JointLimits& limits, double s);
PipelineConfig speedScaledPipeline(PipelineConfig config, double s);

}  // namespace handover
