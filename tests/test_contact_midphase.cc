// The box midphase (contact_midphase.h) skips only pairs that cannot touch: a handover in which the arm
// sweeps down through the human's hand and the object into the table runs bit for bit as without it.
#include <cmath>
#include <cstring>

#include "sim/mjcf/human_names.h"
#include "tests/human_test_fixtures.h"

namespace handover {
namespace {

using testing_support::HandoverRig;
using testing_support::scenario;

constexpr double kPi = 3.14159265358979323846;

// The shoulder forward, the elbow folding (the TCP from 0.49 m above the table to below it): a smooth bump in joint velocity, zero at both ends.
JointVelocities sweepDown(double t) {
  JointVelocities cmd;
  const double T = 3.0;
  if (t > 0 && t < T) {
    const double s = (1 - std::cos(2 * kPi * t / T)) / 2;
    cmd.dq[1] = 1.0 * s;
    cmd.dq[3] = -0.2 * s;
  }
  return cmd;
}

TEST(ContactMidphase, SameContactsAndTrajectoryAsMuJoCosOwnFilter) {
  const Scenario s = scenario("object: cracker_box\nholding: side\nhand_position: [0.50, 0.12, 0.30]\ntremor_m: 0\n"
                              "approach: {duration_s: 0}\n");
  HandoverRig with(s), without(s);
  without.world().setContactMidphase(false);
  const mjModel* m = with.world().model();
  const int table = mj_name2id(m, mjOBJ_BODY, human::kTableBody);
  int steps_in_contact = 0, table_contacts = 0, max_ncon = 0;
  for (int i = 0; i < 4000; ++i) {
    const double t = with.world().time();
    with.robot->read(with.state);
    without.robot->read(without.state);
    with.robot->write(sweepDown(t));
    without.robot->write(sweepDown(t));
    with.world().step();
    without.world().step();
    const mjData* a = with.world().data();
    const mjData* b = without.world().data();
    ASSERT_EQ(a->ncon, b->ncon) << "at " << t << " s";
    ASSERT_EQ(std::memcmp(a->qpos, b->qpos, sizeof(mjtNum) * m->nq), 0) << "at " << t << " s";
    ASSERT_EQ(std::memcmp(a->qvel, b->qvel, sizeof(mjtNum) * m->nv), 0) << "at " << t << " s";
    steps_in_contact += a->ncon > 0;
    max_ncon = std::max(max_ncon, a->ncon);
    for (int c = 0; c < a->ncon; ++c) {
      const int b1 = m->geom_bodyid[a->contact[c].geom1], b2 = m->geom_bodyid[a->contact[c].geom2];
      table_contacts += (b1 == table) != (b2 == table) && b1 != 0 && b2 != 0;
    }
  }
  EXPECT_GT(steps_in_contact, 500) << "the sweep makes contacts";
  EXPECT_GT(table_contacts, 0) << "the sweep reaches the table";
  std::printf("%d steps in contact, up to %d contacts, %d robot/object-table contacts\n", steps_in_contact, max_ncon,
              table_contacts);
}

}  // namespace
}  // namespace handover
