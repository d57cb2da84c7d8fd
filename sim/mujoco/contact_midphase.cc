#include "sim/mujoco/contact_midphase.h"

#include <algorithm>
#include <cmath>
#include <mutex>

namespace handover {
namespace {

thread_local const mjModel* t_midphase_model = nullptr;

// MuJoCo 2.2.2's mj_contactFilter (engine_collision_driver.c), which the callback replaces.
bool builtInFilterSkips(const mjModel* m, int g1, int g2) {
  if (!(m->geom_contype[g1] & m->geom_conaffinity[g2]) && !(m->geom_contype[g2] & m->geom_conaffinity[g1])) return true;
  const int weld1 = m->body_weldid[m->geom_bodyid[g1]], weld2 = m->body_weldid[m->geom_bodyid[g2]];
  if (weld1 == weld2) return true;
  const int parent1 = m->body_weldid[m->body_parentid[weld1]], parent2 = m->body_weldid[m->body_parentid[weld2]];
  const bool filter_parent = !(m->opt.disableflags & mjDSBL_FILTERPARENT) && weld1 && weld2;
  return filter_parent && (weld1 == parent2 || weld2 == parent1);
}

// The other geom's bounding sphere, grown by the margin, misses the box.
bool sphereMissesBox(const mjModel* m, const mjData* d, int box, int other, mjtNum margin) {
  const mjtNum* R = d->geom_xmat + 9 * box;  // row-major, box axes in columns
  const mjtNum* c = d->geom_xpos + 3 * box;
  const mjtNum* o = d->geom_xpos + 3 * other;
  const mjtNum dx = o[0] - c[0], dy = o[1] - c[1], dz = o[2] - c[2];
  mjtNum outside2 = 0;
  for (int k = 0; k < 3; ++k) {
    const mjtNum along = R[k] * dx + R[3 + k] * dy + R[6 + k] * dz;
    const mjtNum beyond = std::abs(along) - m->geom_size[3 * box + k];
    if (beyond > 0) outside2 += beyond * beyond;
  }
  const mjtNum r = m->geom_rbound[other] + margin;
  return outside2 > r * r;
}

}  // namespace

int contactFilterWithBoxMidphase(const mjModel* m, mjData* d, int g1, int g2) {
  if (builtInFilterSkips(m, g1, g2)) return 1;
  if (m != t_midphase_model) return 0;
  const mjtNum margin = (m->opt.enableflags & mjENBL_OVERRIDE) ? m->opt.o_margin  // as mj_collideGeoms
                                                                : std::max(m->geom_margin[g1], m->geom_margin[g2]);
  if (m->geom_type[g1] == mjGEOM_BOX && m->geom_rbound[g2] > 0 && sphereMissesBox(m, d, g1, g2, margin)) return 1;
  if (m->geom_type[g2] == mjGEOM_BOX && m->geom_rbound[g1] > 0 && sphereMissesBox(m, d, g2, g1, margin)) return 1;
  return 0;
}

void enableContactMidphase(const mjModel* m) {
  static std::once_flag installed;
  std::call_once(installed, [] { mjcb_contactfilter = contactFilterWithBoxMidphase; });
  t_midphase_model = m;
}

}  // namespace handover
