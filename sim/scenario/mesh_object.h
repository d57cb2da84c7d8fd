#pragma once
// An object file that names a mesh:
//   mesh: FILE            # relative to the object file; any format assimp reads (OBJ, PLY, STL, glTF, Collada)
//   scale: 1.0            # file units to metres (0.001 for millimetres)
//   mass: KG | density: KG_PER_M3   # exactly one; inertia from the mesh's volume at uniform density
//   decomposition: {voxels: 100000, min_resolution: 32, max_resolution: 160, max_pieces: 24, min_gap: 3}
//                         # convex_decomposition.h; all optional
// The surface becomes ObjectSpec::mesh, the convex pieces its kConvex parts. Decompositions are cached per
// process by the mesh file's bytes, the scale and the settings: a suite decomposes each mesh once.
#include "controller/common/yaml_reader.h"
#include "sim/scenario/object_spec.h"

namespace handover {

// How far a mesh object's holding contact may lie from the surface.
constexpr double kMaxContactOffSurface = 0.005;  // m

void readMeshObject(const YamlReader& r, ObjectSpec& spec);
// Every holding way's contact within kMaxContactOffSurface of the mesh surface (InputError otherwise).
void checkHoldingsOnSurface(const ObjectSpec& spec);

}  // namespace handover
