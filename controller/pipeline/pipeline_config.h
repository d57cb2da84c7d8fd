#pragma once
// Everything the handover pipeline's modules are configured with, with defaults; one section each in a
// config file (scenes/config/defaults.yaml lists every key at its default).
#include "controller/common/config_fields.h"
#include "controller/motion/branch_guide.h"
#include "controller/motion/line_proposal.h"
#include "controller/motion/reactive_policy.h"
#include "controller/motion/rmpflow_policy.h"
#include "controller/mpc/cost_factory.h"
#include "controller/mpc/mpc_config.h"
#include "controller/task/contact_detector.h"
#include "controller/task/grasp_selector.h"
#include "controller/task/task_state_machine.h"

namespace handover {

struct PipelineConfig {
  MppiConfig mppi;
  CostsConfig costs;
  LineProposalConfig proposal;       // the MPC's straight-line guess
  BranchGuideConfig branch_guide;    // the MPC's joint-space detours to goals it cannot reach from where it is
  TaskConfig task;
  GraspSelectionConfig selection;
  ReactiveConfig reactive;           // the attractor baseline's motion, and every method's Grasp lines
  RmpflowConfig rmpflow;             // RMPflow's (the rmpflow methods)
  ForceThresholdConfig contact;
  double hand_sphere_radius = 0.07;  // m: the tracked hand as an obstacle sphere
};
// Sections mppi, costs, proposal, branch_guide, task, selection, reactive, rmpflow, contact, obstacles.
void fields(ConfigFields& f, PipelineConfig& c);

}  // namespace handover
