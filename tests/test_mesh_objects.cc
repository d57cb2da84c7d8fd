// Objects from mesh files, written by the tests themselves (a ring as OBJ, a mug as PLY, a tool as STL):
// they load with convex pieces, inertia and oracle grasps; bad object files are refused by key; the
// camera renders them; the human holds them still; and they are handed over with oracle and with vision
// perception.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "benchmarks/harness/episode_json.h"
#include "benchmarks/harness/episode_runner.h"
#include "benchmarks/harness/perceive.h"
#include "benchmarks/harness/suite.h"
#include "controller/common/input_error.h"
#include "controller/kinematics/kinematic_chain.h"
#include "sim/mesh/mass_properties.h"
#include "sim/mjcf/scene_builder.h"
#include "sim/mujoco/handover_world.h"
#include "sim/mujoco/sim_robot.h"
#include "sim/oracle/antipodal_grasps.h"
#include "sim/scenario/example_objects.h"
#include "sim/scenario/shape_distance.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;

struct Example {
  std::string shape, format;
};
const Example kExamples[] = {{"ring", "obj"}, {"mug", "ply"}, {"tool", "stl"}};

// One folder per process: ctest runs these tests in parallel, each in its own process.
std::string exampleDir() {
  static const std::string dir = [] {
    const std::string d =
        (std::filesystem::temp_directory_path() / ("handover_test_mesh_objects_" + std::to_string(getpid()))).string();
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    for (const Example& e : kExamples) writeExampleObject(e.shape, e.format, d);
    struct RemovedAtExit {
      std::string path;
      ~RemovedAtExit() { std::filesystem::remove_all(path); }
    };
    static const RemovedAtExit cleanup{d};
    return d;
  }();
  return dir;
}

Scenario exampleScenario(const std::string& shape) {
  return loadScenario(exampleDir() + "/" + shape + "_handover.yaml", kScenes);
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(MeshObjects, LoadWithConvexPiecesInertiaAndGrasps) {
  for (const Example& e : kExamples) {
    const Scenario s = exampleScenario(e.shape);
    const ObjectSpec& o = s.object;
    ASSERT_TRUE(o.mesh) << e.shape;
    EXPECT_GE(o.parts.size(), e.shape == "tool" ? 2u : 8u) << e.shape;  // the ring and the mug need many
    for (const ObjectPart& p : o.parts) EXPECT_EQ(p.shape, ObjectPart::Shape::kConvex);
    EXPECT_GT(o.mass, 0.01);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(o.mesh->inertia).eigenvalues().minCoeff(), 0) << e.shape;
    // The centre of mass lies inside the ring's hole and the mug's cavity: from the mesh, not the pieces.
    if (e.shape != "tool") {
      EXPECT_GT(objectDistance(o, Pose::Identity(), o.mesh->centre_of_mass), 0.005) << e.shape;
    }
    const std::vector<ObjectGrasp> grasps = sampleAntipodalGrasps(o);
    EXPECT_GE(grasps.size(), 50u) << e.shape;
    const std::vector<ObjectGrasp> again = sampleAntipodalGrasps(o);
    ASSERT_EQ(again.size(), grasps.size());
    const GripperGeometry gripper;
    for (size_t i = 0; i < grasps.size(); ++i) {
      EXPECT_TRUE(grasps[i].T_object_tcp.isApprox(again[i].T_object_tcp, 0)) << "deterministic";
      // The pads' middle is inside the object, and the width fits the stroke.
      const Eigen::Vector3d mid = grasps[i].T_object_tcp * Eigen::Vector3d(0, 0, -gripper.padOffset());
      EXPECT_LT(objectDistance(o, Pose::Identity(), mid), 0) << e.shape << " grasp " << i;
      EXPECT_LE(grasps[i].width, gripper.max_width - 0.01);
    }
  }
}

TEST(MeshObjects, EveryHoldingWayOfTheExamplesIsAValidScenario) {
  for (const Example& e : kExamples) {
    const ExampleObjectFiles files = writeExampleObject(e.shape, e.format, exampleDir() + "/holdings");
    ASSERT_EQ(files.per_holding.size(), exampleHoldings(e.shape).size());
    for (size_t i = 0; i < files.per_holding.size(); ++i) {
      const Scenario s = loadScenario(files.per_holding[i], kScenes);  // throws if the hold or the pose is bad
      EXPECT_EQ(s.holding, exampleHoldings(e.shape)[i]);
      EXPECT_EQ(s.object.holdings[i].name, s.holding);
      checkScenarioClearOfRobot(s);
    }
  }
}

TEST(MeshObjects, TheFingerprintFollowsTheMeshBytes) {
  const std::string dir = exampleDir() + "/fingerprint";
  std::filesystem::create_directories(dir);
  writeExampleObject("tool", "obj", dir);
  const std::uint64_t before = exampleScenario("tool").object.fingerprint;
  const std::uint64_t same = loadScenario(dir + "/tool_handover.yaml", kScenes).object.fingerprint;
  EXPECT_NE(before, same);  // an STL and an OBJ of the same tool are different inputs
  std::ofstream(dir + "/tool.obj", std::ios::app) << "# one more line\n";
  EXPECT_NE(loadScenario(dir + "/tool_handover.yaml", kScenes).object.fingerprint, same);
}

// An object file derived from the example mug with `edit` applied; the error must name `key`.
void expectObjectRefused(const std::string& name, const std::function<std::string(std::string)>& edit, const std::string& key,
                         const std::string& reason) {
  const std::string path = exampleDir() + "/" + name + ".yaml";
  std::ofstream(path) << edit(readText(exampleDir() + "/mug.yaml"));
  try {
    loadObjectSpecFile(path);
    ADD_FAILURE() << name << " loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
  }
}

TEST(MeshObjects, BadObjectFilesAreRefusedByKey) {
  auto replace = [](const std::string& from, const std::string& to) {
    return [=](std::string text) { return std::regex_replace(text, std::regex(from), to); };
  };
  expectObjectRefused("off_surface", replace("contact: \\[0, 0, -0.0475\\]", "contact: [0, 0, -0.0600]"),
                      "holdings.below.contact", "from the surface");
  expectObjectRefused("missing_mesh", replace("mesh: mug.ply", "mesh: nothing.ply"), "mesh", "not found");
  expectObjectRefused("both_masses", replace("mass: 0.118", "mass: 0.118\ndensity: 500"), "density", "exactly one");
  expectObjectRefused("no_mass", replace("mass: 0.118\n", ""), "mass", "exactly one");
  expectObjectRefused("light", replace("mass: 0.118", "density: 5"), "density", "hand-held");  // 0.8 g
  expectObjectRefused("with_parts", replace("mass: 0.118", "mass: 0.118\nparts:\n  - {shape: sphere, radius: 0.01}"), "parts",
                      "either parts or mesh");
  expectObjectRefused("huge", replace("scale: 1.0", "scale: 100"), "mesh", "across");
  expectObjectRefused("bad_decomposition", replace("mass: 0.118", "mass: 0.118\ndecomposition: {pieces: 3}"),
                      "decomposition.pieces", "");
}

TEST(MeshObjects, TheCameraSeesThemAndTheHumanHoldsThemStill) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(kScenes + "/panda/panda.urdf");
  for (const Example& e : kExamples) {
    const Scenario s = exampleScenario(e.shape);
    const PerceiveResult seen = perceiveAt(s, EpisodeConfig{}, 640, 360, -1, false);
    EXPECT_GT(seen.segmented.segmentation.object_pixels, 60) << e.shape;
    EXPECT_GT(seen.object_iou, 0.8) << e.shape;  // the vision stack's object mask against the renderer's

    // The human brings the object to the handover pose and holds it there, the robot still at home.
    auto world = HandoverWorld::create(s);
    SimRobot robot(world->world(), chain);
    ASSERT_EQ(robot.configure(), ReturnType::kOk);
    ASSERT_EQ(robot.activate(), ReturnType::kOk);
    RobotState state;
    const double hold_from = world->human().motion().handoverPoseTime() + 0.2;
    double drift = 0, turn = 0;
    for (int k = 0; k * world->world().timestep() < hold_from + 1.0; ++k) {
      robot.read(state);
      ASSERT_EQ(robot.write(JointVelocities{}), ReturnType::kOk);
      world->world().step();
      if (k * world->world().timestep() < hold_from) continue;
      const Pose off = world->human().heldObjectPose().inverse() * world->objectPose();
      drift = std::max(drift, off.translation().norm());
      turn = std::max(turn, Eigen::AngleAxisd(off.linear()).angle());
    }
    EXPECT_TRUE(world->human().holding()) << e.shape;
    EXPECT_LT(drift, 0.001) << e.shape;
    EXPECT_LT(turn, 0.01) << e.shape;
  }
}

// The finger tiles exist in scenes with a mesh object only: other scenes (and the speed yardstick) are
// exactly as without mesh objects.
TEST(MeshObjects, OnlyScenesWithAMeshObjectHaveFingerTiles) {
  EXPECT_EQ(buildSceneMjcf({}).find("_tile"), std::string::npos);
  auto count = [](World& w) {
    int tiles = 0;
    for (int g = 0; g < w.model()->ngeom; ++g) {
      const char* name = mj_id2name(w.model(), mjOBJ_GEOM, g);
      tiles += name && std::string(name).find("_tile") != std::string::npos;
    }
    return tiles;
  };
  EXPECT_EQ(count(HandoverWorld::create(exampleScenario("mug"))->world()), 12);
  EXPECT_EQ(count(HandoverWorld::create(loadScenario(kScenes + "/scenarios/household_mug.yaml", kScenes))->world()), 0);
}

struct Handover {
  std::string shape, perception;
};
void PrintTo(const Handover& h, std::ostream* os) { *os << h.shape << " with " << h.perception << " perception"; }

class MeshHandover : public ::testing::TestWithParam<Handover> {};

TEST_P(MeshHandover, Succeeds) {
  EpisodeConfig config;
  config.perception = GetParam().perception;
  config.time_limit_s = 15;
  const EpisodeResult r = runEpisode(exampleScenario(GetParam().shape), "mpc", 1, config);
  EXPECT_TRUE(r.success) << summaryLine(r) << "\n" << r.task_log;
  EXPECT_TRUE(r.contacts.empty()) << summaryLine(r);
}

INSTANTIATE_TEST_SUITE_P(ExampleObjects, MeshHandover,
                         ::testing::Values(Handover{"ring", "oracle"}, Handover{"ring", "vision"}, Handover{"mug", "oracle"},
                                           Handover{"mug", "vision"}, Handover{"tool", "oracle"}, Handover{"tool", "vision"}),
                         [](const auto& info) { return info.param.shape + "_" + info.param.perception; });

}  // namespace
}  // namespace handover
