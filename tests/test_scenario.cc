// Scenario files: the shipped suites load, and malformed ones fail naming the file, the key and the reason.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "controller/common/input_error.h"
#include "sim/scenario/holding_contact.h"
#include "sim/scenario/scenario.h"
#include "sim/scenario/shape_distance.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;

Scenario text(const std::string& yaml) { return loadScenarioText(yaml, "bad.yaml", kScenes); }

// The InputError's key and reason for a scenario that must not load.
std::pair<std::string, std::string> errorOf(const std::string& yaml) {
  try {
    text(yaml);
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "bad.yaml");
    return {e.key(), e.reason()};
  }
  ADD_FAILURE() << "loaded:\n" << yaml;
  return {};
}

TEST(Scenario, DefaultsComeFromTheObjectAndTheHumanFiles) {
  const Scenario s = text("object: cracker_box\nlocation: center\n");
  EXPECT_EQ(s.holding, "bottom");  // the object's first holding way
  EXPECT_TRUE(s.hand_position.isApprox(Eigen::Vector3d(0.60, 0.0, 0.30)));
  EXPECT_TRUE(s.R_world_palm.isApprox(s.holdingWay().R_world_palm()));
  EXPECT_NEAR(s.rest_position.z(), s.hand_position.z(), 1e-12);  // a level approach
  EXPECT_GT((s.rest_position - Eigen::Vector3d(0, 0, 0.333)).norm(), 0.855);  // outside the Panda's reach
  EXPECT_EQ(s.rotate_deg, 0);
  EXPECT_FALSE(s.withdraw_at_s.has_value());
  // Standing on the palm: the box's bottom face lies on the palmar surface, 2 mm above it.
  const Pose T = s.T_world_object();
  EXPECT_NEAR(s.object.lowestZ(T), 0.30 + 0.002, 1e-9);
  EXPECT_NEAR(T.translation().x(), 0.60, 1e-9);
}

TEST(Scenario, ReadsEveryKey) {
  const Scenario s = text(
      "description: all keys\nobject: mug\nholding: handle\nhand_position: [0.6, 0.1, 0.35]\n"
      "hand_rpy_deg: [0, 0, 10]\nrest_position: [1.0, -0.2, 0.3]\nrotate_deg: 45\nrotate_duration_s: 0.8\n"
      "approach: {start_s: 0.5, duration_s: 2.0}\ntremor_m: 0.003\npush: {distance_m: 0.02, duration_s: 0.4}\n"
      "withdraw: {at_s: 4.0, duration_s: 1.5}\nretreat: {delay_s: 0.2, duration_s: 0.7, aside_m: 0.03}\nlet_go_at_s: 9\nseed: 7\n");
  EXPECT_EQ(s.description, "all keys");
  EXPECT_EQ(s.holding, "handle");
  EXPECT_TRUE(s.location.empty());
  EXPECT_TRUE(s.R_world_palm.isApprox(Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
  EXPECT_TRUE(s.rest_position.isApprox(Eigen::Vector3d(1.0, -0.2, 0.3)));
  EXPECT_EQ(s.rotate_deg, 45);
  EXPECT_EQ(s.rotate_duration_s, 0.8);
  EXPECT_EQ(s.approach_start_s, 0.5);
  EXPECT_EQ(s.approach_duration_s, 2.0);
  EXPECT_EQ(s.tremor_m, 0.003);
  EXPECT_EQ(s.push_distance_m, 0.02);
  EXPECT_EQ(s.push_duration_s, 0.4);
  ASSERT_TRUE(s.withdraw_at_s.has_value());
  EXPECT_EQ(*s.withdraw_at_s, 4.0);
  EXPECT_EQ(s.withdraw_duration_s, 1.5);
  EXPECT_EQ(s.retreat_delay_s, 0.2);
  EXPECT_EQ(s.retreat_duration_s, 0.7);
  EXPECT_EQ(s.retreat_aside_m, 0.03);
  ASSERT_TRUE(s.let_go_at_s.has_value());
  EXPECT_EQ(*s.let_go_at_s, 9.0);
  EXPECT_EQ(s.seed, 7u);
}

TEST(Scenario, MalformedFilesNameTheKeyAndTheReason) {
  using P = std::pair<std::string, std::string>;
  EXPECT_EQ(errorOf("object: banana\nlocation: center\nspeed: 3\n"), P("speed", "unknown key"));
  EXPECT_EQ(errorOf("location: center\n"), P("object", "missing"));
  auto [k1, r1] = errorOf("object: anvil\nlocation: center\n");
  EXPECT_EQ(k1, "object");
  EXPECT_NE(r1.find("unknown object 'anvil'"), std::string::npos) << r1;
  EXPECT_NE(r1.find("pepper_bottle"), std::string::npos) << "lists the known objects: " << r1;
  auto [k2, r2] = errorOf("object: banana\nholding: tail\nlocation: center\n");
  EXPECT_EQ(k2, "holding");
  EXPECT_NE(r2.find("no holding way 'tail' (known: middle, end, below)"), std::string::npos) << r2;
  auto [k3, r3] = errorOf("object: banana\nlocation: behind\n");
  EXPECT_EQ(k3, "location");
  EXPECT_NE(r3.find("unknown location 'behind'"), std::string::npos) << r3;
  auto [k4, r4] = errorOf("object: banana\nhand_position: [0.2, 0.0, 0.3]\n");
  EXPECT_EQ(k4, "hand_position");
  EXPECT_NE(r4.find("out of the human's reach"), std::string::npos) << r4;
  auto [k5, r5] = errorOf("object: banana\n");
  EXPECT_EQ(k5, "location");
  EXPECT_NE(r5.find("exactly one of location and hand_position"), std::string::npos) << r5;
  EXPECT_EQ(errorOf("object: banana\nlocation: center\nhand_position: [0.6, 0, 0.3]\n").first, "hand_position");
  auto [k6, r6] = errorOf("object: cracker_box\nholding: top\nhand_position: [0.6, 0.0, 0.15]\n");
  EXPECT_EQ(k6, "hand_position");
  EXPECT_NE(r6.find("into the table top"), std::string::npos) << r6;
  EXPECT_EQ(errorOf("object: banana\nlocation: center\nrotate_deg: 400\n").first, "rotate_deg");
  EXPECT_EQ(errorOf("object: banana\nlocation: center\nrotate_deg: .nan\n").second, "expected a finite number, found '.nan'");
  EXPECT_EQ(errorOf("object: banana\nlocation: center\napproach: {duration: 2}\n").first, "approach.duration");
  EXPECT_EQ(errorOf("object: banana\nlocation: center\nwithdraw: {duration_s: 1}\n"), P("withdraw.at_s", "missing"));
  EXPECT_EQ(errorOf("object: banana\nlocation: center\nretreat: {aside_m: -0.1}\n").first, "retreat.aside_m");
  EXPECT_EQ(errorOf("object: banana\nlocation: center\nhand_rpy_deg: [0, 0]\n").first, "hand_rpy_deg");
  EXPECT_EQ(errorOf("object: banana\nlocation: [center\n").first, "line 3");
  // A repeated key is refused, not read as its first value.
  EXPECT_EQ(errorOf("object: banana\nlocation: center\nseed: 1\nseed: 2\n"), P("seed (line 4)", "duplicated key"));
  EXPECT_EQ(errorOf("object: banana\nobject: mug\nlocation: center\n"), P("object (line 2)", "duplicated key"));
  EXPECT_EQ(errorOf("object: banana\nlocation: center\nrest_position: [1.0, 0.1, 0.0]\n"),
            P("rest_position", "the hand must be above the table top"));
}

TEST(Scenario, MissingFileIsAnInputError) {
  EXPECT_THROW(loadScenario("/nonexistent/scenario.yaml", kScenes), InputError);
}

// The paper's protocol as files: 3 objects x 3 locations x 3 holding ways, and the 45 degree rotations.
TEST(Scenario, ShippedSuitesLoad) {
  int location = 0, rotation = 0, other = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kScenes + "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    const Scenario s = loadScenario(entry.path().string(), kScenes);
    const std::string stem = entry.path().stem().string();
    if (stem.rfind("location_", 0) == 0) {
      ++location;
      EXPECT_EQ(stem, "location_" + s.object.name + "_" + s.location + "_" + s.holding);
      EXPECT_EQ(s.rotate_deg, 0);
    } else if (stem.rfind("rotation_", 0) == 0) {
      ++rotation;
      EXPECT_EQ(s.rotate_deg, 45) << stem;
    } else {
      ++other;
    }
  }
  EXPECT_EQ(location, 27);
  EXPECT_EQ(rotation, 3);
  std::printf("%d location, %d rotation and %d other scenarios\n", location, rotation, other);
}

TEST(HoldingWays, EveryShippedHoldingTouchesItsObjectWithThePalmOutsideIt) {
  const HandModel hand = loadHandModel(kScenes + "/human/hand.yaml");
  double widest = -1;
  for (const std::string& name : objectNames(kScenes)) {
    const ObjectSpec object = loadObjectSpec(kScenes, name);
    EXPECT_NO_THROW(checkHoldingsOnObject(hand, object)) << name;
    for (const HoldingWay& h : object.holdings) widest = std::max(widest, holdingContact(hand, object, h).nearest_gap_m);
  }
  EXPECT_LT(widest, kMaxHoldingGap);
  std::printf("widest gap between a shipped holding's hand and its object: %.4f m\n", widest);
}

TEST(HoldingWays, AHandBesideItsObjectOrWithThePalmInsideItIsRefused) {
  const HandModel hand = loadHandModel(kScenes + "/human/hand.yaml");
  const std::string banana = "mass: 0.066\nparts:\n  - {shape: capsule, from: [-0.09, 0, 0], to: [0.09, 0, 0], radius: 0.018}\n"
                             "holdings:\n  - {name: below, grip: support, contact: CONTACT, palm_normal: [0, 0, 1], "
                             "fingers: [0, 1, 0], standoff: STANDOFF}\n";
  auto errorOf = [&](const std::string& contact, const std::string& standoff) -> std::string {
    std::string text = banana;
    text.replace(text.find("CONTACT"), 7, contact);
    text.replace(text.find("STANDOFF"), 8, standoff);
    try {
      checkHoldingsOnObject(hand, loadObjectSpecText(text, "objects/bad.yaml"));
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), "objects/bad.yaml");
      EXPECT_EQ(e.key(), "holdings.below");
      return e.reason();
    }
    return "";
  };
  EXPECT_EQ(errorOf("[0, 0, 0]", "0.02"), "");                     // lying on the palm
  EXPECT_NE(errorOf("[0.37, 0, 0]", "0.02").find("the hand does not touch the object: 0.2"), std::string::npos)
      << errorOf("[0.37, 0, 0]", "0.02");  // 0.37 m along the banana: 0.28 m beyond its end
  EXPECT_NE(errorOf("[0, 0, 0.3]", "0.02").find("does not touch"), std::string::npos);  // the palm 0.3 m below
  EXPECT_NE(errorOf("[0, 0, 0]", "0.0").find("the palm's centre is 0.01"), std::string::npos);  // in the banana
}

TEST(PosedHand, WithinAgreesWithTheExactDistanceEverywhere) {
  const HandModel hand = loadHandModel(kScenes + "/human/hand.yaml");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.25, 0.25);
  for (const std::string grip : {"wrap", "pinch", "support"}) {
    const PosedHand shape(hand.posed(grip));
    int near = 0;
    for (int i = 0; i < 20000; ++i) {
      const Eigen::Vector3d p(u(rng), u(rng), u(rng));
      for (double d : {0.0, 0.015, 0.05}) {
        const bool exact = handDistance(shape.primitives(), Pose::Identity(), p) < d;
        ASSERT_EQ(shape.within(p, d), exact) << grip << " at " << p.transpose() << ", d " << d;
        near += exact;
      }
    }
    EXPECT_GT(near, 500) << "the points reach the hand";
  }
}

// The oracle's per-grasp shortcut: for points inside a ball, the primitives near() leaves out change no
// answer, and a ball near() clears entirely holds no point within d.
TEST(PosedHand, BallMaskChangesNoAnswerForPointsInTheBall) {
  const HandModel hand = loadHandModel(kScenes + "/human/hand.yaml");
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.3, 0.3), unit(-1, 1), radius(0.02, 0.12);
  for (const std::string grip : {"wrap", "pinch", "support"}) {
    const PosedHand shape(hand.posed(grip));
    int cleared = 0, partial = 0;
    for (int b = 0; b < 2000; ++b) {
      const Eigen::Vector3d c(u(rng), u(rng), u(rng));
      const double r = radius(rng), d = b % 2 ? 0.015 : 0.05;
      const uint64_t mask = shape.near(c, r, d);
      cleared += mask == 0;
      partial += mask != 0 && mask != (uint64_t{1} << shape.primitives().size()) - 1;
      for (int i = 0; i < 20; ++i) {
        Eigen::Vector3d v(unit(rng), unit(rng), unit(rng));
        if (v.norm() > 1) v /= v.norm();
        const Eigen::Vector3d p = c + r * v;
        ASSERT_EQ(shape.within(p, d, mask), shape.within(p, d)) << grip << " ball " << c.transpose() << " r " << r;
      }
    }
    EXPECT_GT(cleared, 100) << grip;
    EXPECT_GT(partial, 100) << grip << ": the mask leaves primitives out";
  }
}

TEST(ObjectSpec, MalformedObjectFilesAreRejected) {
  const std::string dir = ::testing::TempDir() + "/objects_test";
  std::filesystem::create_directories(dir + "/objects");
  auto load = [&](const std::string& yaml) {
    std::ofstream(dir + "/objects/thing.yaml") << yaml;
    return loadObjectSpec(dir, "thing");
  };
  const std::string holding = "holdings:\n  - {name: a, grip: flat, contact: [0,0,0], palm_normal: [0,0,1], fingers: [1,0,0]}\n";
  EXPECT_NO_THROW(load("mass: 0.1\nparts:\n  - {shape: sphere, radius: 0.03}\n" + holding));
  try {
    load("mass: 0.1\nparts:\n  - {shape: cone, radius: 0.03}\n" + holding);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "parts[0].shape");
  }
  try {
    load("mass: 0.1\nparts:\n  - {shape: box, half_extents: [0.1, 0.1]}\n" + holding);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "parts[0].half_extents");
  }
  try {
    load("mass: 0.1\nparts:\n  - {shape: sphere, radius: 0.03}\nholdings:\n  - {name: a, grip: flat, contact: [0,0,0], "
         "palm_normal: [0,0,1], fingers: [0,0,2]}\n");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "holdings[0].fingers");
  }
  try {
    load("parts:\n  - {shape: sphere, radius: 0.03}\n" + holding);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "mass");
  }
  EXPECT_THROW(loadObjectSpec(dir, "nothing"), InputError);
}

// Scripted times after the episode's limit would be scored as the robot's timeout: refused.
TEST(Scenario, ScriptedTimesMustComeBeforeTheEpisodesLimit) {
  const auto key = [](const std::string& yaml) {
    try {
      text("object: banana\nlocation: center\n" + yaml).checkTimesWithin(25);
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string();
  };
  EXPECT_EQ(key("approach: {start_s: 30, duration_s: 1}\n"), "approach");
  EXPECT_EQ(key("withdraw: {at_s: 26}\n"), "withdraw.at_s");
  EXPECT_EQ(key("let_go_at_s: 40\n"), "let_go_at_s");
  EXPECT_EQ(key("approach: {start_s: 2, duration_s: 1}\nwithdraw: {at_s: 9}\n"), "");
}

// Published and documented sizes: what the gripper (80 mm stroke) can take and what the scale says.
TEST(ObjectSpec, SystematicObjectsHaveThePublishedFigures) {
  const ObjectSpec box = loadObjectSpec(kScenes, "cracker_box");
  EXPECT_DOUBLE_EQ(box.mass, 0.411);
  EXPECT_TRUE(box.parts[0].size.isApprox(Eigen::Vector3d(0.030, 0.079, 0.105)));
  const ObjectSpec banana = loadObjectSpec(kScenes, "banana");
  EXPECT_DOUBLE_EQ(banana.mass, 0.066);
  double xmin = 1, xmax = -1;
  for (const ObjectPart& p : banana.parts) {
    const Eigen::Vector3d axis = p.T_object_part.linear().col(2) * p.size.y();
    for (const Eigen::Vector3d& e : {Eigen::Vector3d(p.T_object_part.translation() + axis), Eigen::Vector3d(p.T_object_part.translation() - axis)}) {
      xmin = std::min(xmin, e.x() - p.size.x());
      xmax = std::max(xmax, e.x() + p.size.x());
    }
  }
  EXPECT_NEAR(xmax - xmin, 0.20, 0.012);  // about 190 mm along the curve
  for (const std::string& name : objectNames(kScenes)) {
    const ObjectSpec s = loadObjectSpec(kScenes, name);
    EXPECT_EQ(s.holdings.size(), 3u) << name;
    EXPECT_GT(s.mass, 0.005) << name;
    EXPECT_LT(s.boundingRadius(), 0.2) << name;
  }
}

}  // namespace
}  // namespace handover
