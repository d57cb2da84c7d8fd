#pragma once
// A MuJoCo world: one mjModel and one mjData, stepped at the model's timestep.
#include <mujoco/mujoco.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace handover {

class World {
 public:
  // Compiles MJCF text; `source_name` names it in errors. Throws InputError with MuJoCo's message.
  static std::unique_ptr<World> fromXml(const std::string& mjcf, const std::string& source_name);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const mjModel* model() const { return m_; }
  mjModel* model() { return m_; }
  const mjData* data() const { return d_; }
  mjData* data() { return d_; }
  double time() const { return d_->time; }
  double timestep() const { return m_->opt.timestep; }

  // Hooks run every step after positions and velocities are computed and before actuation: the place
  // where robot firmware sets controls and applied forces for this step.
  void addControlHook(std::function<void()> hook) { hooks_.push_back(std::move(hook)); }
  // Observers run after each step, when contacts and their forces are consistent (monitors, recorders).
  void addObserver(std::function<void()> observer) { observers_.push_back(std::move(observer)); }
  void step();
  void forward();
  // The box midphase (contact_midphase.h), on by default: the same contacts, found faster. The yardstick
  // scene turns it off so that its unit stays the one measured before it.
  void setContactMidphase(bool on) { midphase_ = on; }

  // Id of a named element; throws InputError if there is none.
  int id(mjtObj type, const std::string& name) const;

 private:
  World(mjModel* m, std::string source);
  mjModel* m_;
  mjData* d_;
  std::string source_;
  bool midphase_ = true;
  std::vector<std::function<void()>> hooks_, observers_;
};

}  // namespace handover
