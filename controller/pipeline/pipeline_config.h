#pragma once
// Everything the handover pipeline's modules are configured with, with defaults; one section each in a
// config file (scenes/config/defaults.yaml lists every key at its default).
#include "controller/common/config_fields.h"
#include "controller/motion/branch_guide.h"
#include "controller/motion/line_proposal.h"
#include "controller/motion/reactive_policy.h"
#include "controller/motion/rmpflow_policy.h"
#include "controller/pipeline/hand_obstacle_model.h"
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
  ContactConfig contact;            // the Grasp state's contact detector
  HandModelConfig hand;              // the tracked hand as obstacles
};
// Sections mppi, costs, proposal, branch_guide, task, selection, reactive, rmpflow, contact, obstacles.
// (obstacles: the hand model's radii).
void fields(ConfigFields& f, PipelineConfig& c);

}  // namespace handover
