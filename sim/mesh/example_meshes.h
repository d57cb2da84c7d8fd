#pragma once
// Closed meshes the project builds itself (no downloaded assets), for the tests and the README's example:
// a ring, a mug with a handle, a thin long tool. Object frames: the ring lying flat (z up) round the
// origin; the mug standing, centred on the origin, the handle on +x; the tool along z, centred.
#include "sim/mesh/triangle_mesh.h"

namespace handover {

// Ring: tube of radius r round a circle of radius R in the xy plane.
TriangleMesh torusMesh(double R = 0.05, double r = 0.015, int segments = 48, int sides = 20);
// Mug: 82 mm across, 95 mm tall, 6 mm wall and base, a C handle of 6 mm radius on +x (a second shell
// reaching 3 mm into the wall).
TriangleMesh mugMesh(int segments = 48);
// Tool (a screwdriver): a 14 mm radius, 100 mm handle and a 4 mm radius, 100 mm shaft along z.
TriangleMesh toolMesh(int segments = 32);

}  // namespace handover
