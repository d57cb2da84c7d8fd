#pragma once
// A midphase for MuJoCo 2.2's collision detection: a geom pair is skipped when one is a box and the other's
// bounding sphere (plus margin) lies outside it. MuJoCo's own filter compares two bounding spheres, and a
// flat box's sphere is huge: the table top's (0.78 m) covers the whole arm, so every step ran the
// capsule-box test for each link (a fifth of a handover step). The test only skips pairs that cannot be
// in contact, so contacts are the same. It replaces the built-in contype/conaffinity/weld/parent filter
// (mjcb_contactfilter is MuJoCo's one process-wide hook), which it reproduces as 2.2.2 has it.
#include <mujoco/mujoco.h>

namespace handover {

// The callback: 1 skips the pair. Installed once by enableContactMidphase().
int contactFilterWithBoxMidphase(const mjModel* m, mjData* d, int g1, int g2);

// Installs the callback (once per process) and, for this thread, applies the box test to `m` alone until
// the next call; other models get the built-in filter only. World::step calls it before each step.
void enableContactMidphase(const mjModel* m);

}  // namespace handover
