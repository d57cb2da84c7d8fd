// The scripted human holds every object, in every holding way, at each of the paper's three places:
// after the approach it holds still for 10 s simulated with the object within 5 mm of where the hand
// puts it, and never lets go by itself.
#include <cmath>

#include "tests/human_test_fixtures.h"

namespace handover {
namespace {

using testing_support::HandoverRig;
using testing_support::kScenes;
using testing_support::scenario;

// ASan/UBSan make physics ~8x slower; the sanitizer build holds 2 s instead of 10 s.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kHoldSeconds = 2.0;
#else
constexpr double kHoldSeconds = 10.0;
#endif

struct Drift {
  double max_from_hand = 0;   // object vs where the hand holds it, m
  double max_from_start = 0;  // object vs its pose when the hold started, m
  double max_angle = 0;       // rad, object vs the hand's hold
};

Drift holdStill(const std::string& object, const std::string& holding, const std::string& location) {
  HandoverRig rig(scenario("object: " + object + "\nholding: " + holding + "\nlocation: " + location +
                           "\ntremor_m: 0\napproach: {duration_s: 1.0}\n"));
  rig.run(1.0);
  const Eigen::Vector3d start = rig.handover->objectPose().translation();
  Drift d;
  const int n = static_cast<int>(std::lround(kHoldSeconds / rig.world().timestep()));
  for (int i = 0; i < n; ++i) {
    rig.step();
    if (i % 10 != 0) continue;
    const Pose T = rig.handover->objectPose(), T_held = rig.handover->human().heldObjectPose();
    d.max_from_hand = std::max(d.max_from_hand, (T.translation() - T_held.translation()).norm());
    d.max_from_start = std::max(d.max_from_start, (T.translation() - start).norm());
    d.max_angle = std::max(d.max_angle, Eigen::AngleAxisd(T.linear() * T_held.linear().transpose()).angle());
  }
  EXPECT_TRUE(rig.handover->human().holding()) << object << "/" << holding << " at " << location;
  EXPECT_TRUE(rig.handover->monitor().events().empty()) << object << "/" << holding << " at " << location;
  return d;
}

class HumanHold : public ::testing::TestWithParam<std::string> {};

TEST_P(HumanHold, EveryHoldingAtEveryLocationHoldsStill) {
  const ObjectSpec spec = loadObjectSpec(kScenes, GetParam());
  ASSERT_EQ(spec.holdings.size(), 3u);
  double worst = 0, worst_angle = 0;
  for (const HoldingWay& h : spec.holdings) {
    for (const char* location : {"left", "center", "right"}) {
      const Drift d = holdStill(spec.name, h.name, location);
      EXPECT_LT(d.max_from_hand, 0.005) << h.name << " at " << location;
      EXPECT_LT(d.max_from_start, 0.005) << h.name << " at " << location;
      EXPECT_LT(d.max_angle, 0.02) << h.name << " at " << location;
      worst = std::max({worst, d.max_from_hand, d.max_from_start});
      worst_angle = std::max(worst_angle, d.max_angle);
    }
  }
  std::printf("%s: 9 holds of %.0f s, worst drift %.4f mm, %.4f mrad\n", spec.name.c_str(), kHoldSeconds,
              1000 * worst, 1000 * worst_angle);
}

// The paper's three systematic-evaluation objects and the ten Household-A objects of the user study.
INSTANTIATE_TEST_SUITE_P(AllObjects, HumanHold,
                         ::testing::Values("banana", "cracker_box", "pepper_bottle", "box", "newspaper", "plate",
                                           "mug", "remote", "toothpaste", "scissors", "towel", "pen", "spoon"));

TEST(HumanHoldCatalog, ShipsExactlyTheThirteenObjects) {
  EXPECT_EQ(objectNames(kScenes),
            (std::vector<std::string>{"banana", "box", "cracker_box", "mug", "newspaper", "pen", "pepper_bottle",
                                      "plate", "remote", "scissors", "spoon", "toothpaste", "towel"}));
}

}  // namespace
}  // namespace handover
