// Scene composition: the default world compiles with the Panda's hardware; bad fragments give clear errors.
#include <gtest/gtest.h>

#include "controller/common/input_error.h"
#include "sim/mjcf/panda_hardware.h"
#include "sim/mjcf/scene_builder.h"
#include "sim/mujoco/scene_obstacles.h"
#include "sim/mujoco/world.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;

SceneConfig configWith(const std::string& fragment) {
  SceneConfig c;
  c.scenes_dir = kScenes;
  if (!fragment.empty()) c.extra_mjcf.push_back(fragment);
  return c;
}

void expectError(const std::function<void()>& f, const std::vector<std::string>& must_contain) {
  try {
    f();
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    for (const std::string& s : must_contain) EXPECT_NE(std::string(e.what()).find(s), std::string::npos) << e.what();
  }
}

TEST(SceneBuilder, DefaultSceneHasThePandaHardwareAt1kHz) {
  auto world = World::fromXml(buildSceneMjcf(configWith("")), "scene");
  const mjModel* m = world->model();
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.001);
  EXPECT_EQ(m->nu, 8);  // seven joint servos and the gripper
  EXPECT_GE(world->id(mjOBJ_CAMERA, "rgbd"), 0);
  EXPECT_GE(world->id(mjOBJ_SENSOR, "ft_force"), 0);
  EXPECT_GE(world->id(mjOBJ_SENSOR, "ft_torque"), 0);
  EXPECT_GE(world->id(mjOBJ_SITE, "tcp"), 0);
  EXPECT_EQ(m->vis.global.offwidth, 1280);
  // Joint ranges and effort limits come from the URDF.
  const int j4 = world->id(mjOBJ_JOINT, "panda_joint4");
  EXPECT_DOUBLE_EQ(m->jnt_range[2 * j4 + 1], -0.0698);
  const int servo5 = world->id(mjOBJ_ACTUATOR, "servo5");
  EXPECT_DOUBLE_EQ(m->actuator_forcerange[2 * servo5 + 1], 12.0);
  // The servo's velocity gain is the joint's damping, which Euler integrates implicitly.
  EXPECT_EQ(m->opt.integrator, mjINT_EULER);
  EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[world->id(mjOBJ_JOINT, "panda_joint5")]], PandaServoGains().kv[4]);
  EXPECT_DOUBLE_EQ(m->actuator_biasprm[servo5 * mjNBIAS + 2], 0.0);
}

TEST(SceneBuilder, ExtraFragmentsAreMerged) {
  auto world = World::fromXml(
      buildSceneMjcf(configWith("<mujoco><worldbody><body name='thing' pos='0.5 0 0.1'><freejoint/>"
                                "<geom type='sphere' size='0.03'/></body></worldbody></mujoco>")),
      "scene");
  EXPECT_GE(world->id(mjOBJ_BODY, "thing"), 0);
}

TEST(SceneBuilder, BadInputNamesTheSourceAndTheReason) {
  expectError([] { buildSceneMjcf(configWith("<mujoco><worldbody>")); }, {"extra MJCF #1", "line", "malformed XML"});
  expectError([] { buildSceneMjcf(configWith("<mujoco><option timestep='0.01'/></mujoco>")); },
              {"extra MJCF #1", "<option>", "cannot be merged"});
  expectError([] { buildSceneMjcf(configWith("<robot/>")); }, {"extra MJCF #1", "no <mujoco> root"});
  expectError(
      [] {
        World::fromXml(buildSceneMjcf(configWith("<mujoco><worldbody><geom type='sphere' sizee='1'/></worldbody></mujoco>")),
                       "my scene");
      },
      {"my scene", "MuJoCo rejected the model", "sizee"});
  expectError([] {
    SceneConfig c;
    c.scenes_dir = "/nonexistent";
    buildSceneMjcf(c);
  }, {"/nonexistent/world/world.xml", "cannot open"});
  expectError([] { lookAtXyAxes({0, 0, 1}, {0, 0, 0}); }, {"camera", "target"});
  auto world = World::fromXml(buildSceneMjcf(configWith("")), "scene");
  expectError([&] { world->id(mjOBJ_BODY, "no_such_body"); }, {"scene", "no_such_body", "not in the model"});
  expectError([&] { boxObstacleFromGeom(*world, "floor"); }, {"geom 'floor'", "is not a box"});
  const BoxObstacle table = boxObstacleFromGeom(*world, "table_top");
  EXPECT_NEAR(table.centre.z() + table.half_extents.z(), 0.0, 1e-12);  // the table top is the plane z = 0
}

}  // namespace
}  // namespace handover
