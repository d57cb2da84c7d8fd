#pragma once
// The learned contact detector's data, made in simulation: trials of the gripper near and on held
// objects, each seeded. The Panda comes to a standoff behind one of the object's grasps (the detector's
// reset, as when the Grasp state starts): the attractor along the approach axis, or a method's approach
// from home; it may arrive still moving or wait at rest, then runs the Grasp state's straight line (the reactive policy's, at a drawn speed) toward a drawn
// depth: short of the object, onto it or past the grasp pose, sometimes off centre; it holds, and
// sometimes backs out. The scripted human may push the object into the gripper at the first touch, pull
// it back (the hand retreats holding it), and trembles more or less; the gripper stays open (the
// detector only runs before it closes). Windows of the paper's signals (contact_window.h) are labelled
// by the simulator, as the paper's "a contact event within the window": the gripper or arm touched the
// object, the human or the table in the window's span. Beside them, each trial records the contact
// onset and when the force threshold detector (run on every robot period from the reset on) first fired.
#include <cstdint>
#include <string>
#include <vector>

#include "controller/kinematics/kinematic_chain.h"
#include "controller/collision/collision_model.h"
#include "controller/learned/contact_window.h"
#include "controller/pipeline/pipeline_config.h"
#include "controller/task/contact_detector.h"
#include "sim/scenario/scenario.h"

namespace handover {

struct ContactSample {
  std::vector<float> window;  // steps x 20 (ContactWindow::copyTo)
  bool label = false;         // a contact within the window's span (any robot period, oldest to newest sample)
  bool threshold = false;     // the force threshold detector's output then (false before the reset)
  bool armed = false;         // every sample of the window is from the reset on (the detector is running)
  int trial = 0;
  double time = 0;            // s from the trial's reset (negative before it)
};

struct ContactTrial {
  int trial = 0;
  std::string scenario;
  double onset = -1;            // s from the reset to the first contact after it; -1: none
  bool contact_at_reset = false;  // already touching at the reset (no onset to time)
  double threshold_fired = -1;  // s from the reset to the threshold detector's first firing; -1: never
  double line_speed = 0, depth = 0;  // m/s; m past the grasp pose the line aims (negative: short of it)
  bool push = false, pull = false, back_out = false, off_centre = false;
  // The line began at the Grasp state's standoff tolerance, the arm still moving (drawn so, and the arm came
  // within the tolerance in 3 s; else it started from rest and this is false).
  bool moving_start = false;
  // What drove the arm to the standoff: attractor (from behind it), or a method's approach from home (mpc, rmpflow).
  std::string arrival = "attractor";
};

struct ContactDataset {
  std::vector<ContactSample> samples;
  std::vector<ContactTrial> trials;
};

struct ContactDatasetOptions {
  int samples = 20000;        // windows; the last trial is cut at this count
  std::uint64_t seed = 1;
  int window = 5;             // the paper's T
  double period_s = 0.01;     // between a window's samples
  int stride = 1;             // keep every stride-th window of a trial (more trials for the same count)
  // ... except the first windows after the detector's reset (the line's start, or the wait before it),
  // those starting within this of it, all kept (0: none): the start comes once per trial, and there a
  // detector must stay quiet. Tried at 0.1 (README).
  double line_start_s = 0;
  ForceThresholdConfig threshold;  // the detector compared against
  // Trials whose line starts as the Grasp state's does after an approach: the move begins when the hand
  // is in place and the line the moment the TCP is within the task's standoff tolerance (motion.task),
  // the arm still moving, no wait (the others start it from rest, after an optional wait).
  double moving_start = 0.5;
  // Of the moving-start trials, the fraction whose arm comes from the Panda's home as in an episode,
  // driven by a method's own approach (the MPC's or RMPflow's, half each) around the tracked hand and
  // the table: the MPC reaches the tolerance still turning its wrist (joint 7 at 0.2-0.4 rad/s in the
  // line's first 40 ms, measured), which the attractor, aligned from behind the standoff, never does.
  // Both are drawn after every other choice of a trial: at 0 the trials are those made without them.
  double method_arrival = 0.6;
  PipelineConfig motion;  // the methods' motion parameters and the task's standoff tolerance
  int jobs = 1;
};

// Deterministic for the options, whatever the number of jobs. `scenarios`: the pool the trials draw from
// (their rotations are left out: the trial chooses its grasp before the robot moves). `collision`: the
// arm's spheres, for the methods' approaches.
ContactDataset makeContactDataset(const ContactDatasetOptions& options, const KinematicChain& chain,
                                  const CollisionModel& collision, const std::vector<Scenario>& scenarios);

// CSV: trial,time,label,threshold,armed, then s0_dq1..s0_fz.. per step and signal.
std::string contactDatasetCsv(const ContactDataset& data);

}  // namespace handover
