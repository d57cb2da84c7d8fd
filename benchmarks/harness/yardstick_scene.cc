#include "benchmarks/harness/yardstick_scene.h"

#include <chrono>

#include "controller/common/scenes_dir.h"
#include "sim/mjcf/scene_builder.h"

namespace handover {

YardstickScene::YardstickScene() {
  world_ = World::fromXml(buildSceneMjcf({}), "default scene");
  world_->setContactMidphase(false);
  mjOption& opt = world_->model()->opt;  // the options the unit was defined with (December 2026)
  opt.timestep = 0.001;
  opt.integrator = mjINT_IMPLICIT;
  opt.cone = mjCONE_ELLIPTIC;
  opt.solver = mjSOL_NEWTON;
  opt.iterations = 100;
  opt.tolerance = 1e-8;
  opt.noslip_iterations = 4;
  chain_ = std::make_unique<KinematicChain>(KinematicChain::fromUrdfFile(pandaUrdfPath(scenesDir())));
  robot_ = std::make_unique<SimRobot>(*world_, *chain_);
  robot_->configure();
  robot_->activate();
}

void YardstickScene::step() {
  robot_->read(state_);
  robot_->write(command_);
  world_->step();
}

double measureYardstickStep(double min_seconds) {
  using Clock = std::chrono::steady_clock;
  YardstickScene scene;
  for (int i = 0; i < 200; ++i) scene.step();  // warm
  long steps = 0;
  const auto start = Clock::now();
  double elapsed = 0;
  while (elapsed < min_seconds) {
    for (int i = 0; i < 100; ++i) scene.step();
    steps += 100;
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  }
  return elapsed / static_cast<double>(steps);
}

}  // namespace handover
