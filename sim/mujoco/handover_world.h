#pragma once
// A scenario's whole simulated world: the scene (table, Panda, camera), the object and the scripted human
// holding it at rest, the monitor and the human's script, wired to the same World. The robot driver
// (SimRobot) is made by the caller, as a real-robot program would open its own.
#include <memory>

#include "sim/mujoco/handover_monitor.h"
#include "sim/scenario/scenario.h"
#include "sim/mjcf/scene_builder.h"
#include "sim/mujoco/scripted_human.h"

namespace handover {

class HandoverWorld {
 public:
  // The scenario is copied. Throws InputError if the scene cannot be built.
  static std::unique_ptr<HandoverWorld> create(const Scenario& scenario, const SceneConfig& scene = {});

  World& world() { return *world_; }
  const Scenario& scenario() const { return scenario_; }
  HandoverMonitor& monitor() { return *monitor_; }
  ScriptedHuman& human() { return *human_; }
  // The object's pose now (simulator truth).
  Pose objectPose() const;

 private:
  HandoverWorld() = default;
  Scenario scenario_;
  std::unique_ptr<World> world_;
  std::unique_ptr<HandoverMonitor> monitor_;
  std::unique_ptr<ScriptedHuman> human_;
  int object_body_ = -1;
};

}  // namespace handover
