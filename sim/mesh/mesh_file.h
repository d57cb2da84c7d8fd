#pragma once
// A mesh file as an object's surface: read through assimp (OBJ, PLY, STL, glTF, Collada and the other
// formats assimp reads), every mesh of the file in its file frame, scaled to metres, repaired as
// mesh_repair.h documents and checked as a solid of hand-held size.
#include <cstdint>
#include <string>

#include "sim/mesh/mesh_repair.h"
#include "sim/mesh/triangle_mesh.h"

namespace handover {

struct LoadedMesh {
  TriangleMesh mesh;
  MeshRepairs repairs;
  std::uint64_t fingerprint = 0;  // of the bytes of every file the import read (a glTF's buffers too)
};

constexpr double kMinObjectSize = 0.01, kMaxObjectSize = 1.0;  // m, the bounding box's diagonal
constexpr double kMinVolume = 1e-8;  // m^3 (10 mm^3) the mesh must enclose

// Errors are InputError(source, key, reason): `source` and `key` name the entry that named the file (an
// object file's `mesh`), the reason names the mesh file.
LoadedMesh loadMeshFile(const std::string& path, double scale, const std::string& source, const std::string& key);

}  // namespace handover
