#pragma once
// Writes a triangle mesh as OBJ, ASCII PLY or binary STL (by the file's extension), for the example
// objects and the tests; errors (an unknown extension, an unwritable path) are InputErrors.
#include <string>

#include "sim/mesh/triangle_mesh.h"

namespace handover {

// The file's text or bytes; `format` is obj, ply or stl.
std::string meshFileBytes(const TriangleMesh& mesh, const std::string& format);
void writeMeshFile(const TriangleMesh& mesh, const std::string& path);

}  // namespace handover
