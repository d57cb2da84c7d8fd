#include "sim/mesh/mesh_writers.h"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "controller/common/input_error.h"
#include "controller/common/write_file.h"

namespace handover {
namespace {

void putFloat(std::string& out, float v) {
  char b[4];
  std::memcpy(b, &v, 4);
  out.append(b, 4);
}

}  // namespace

std::string meshFileBytes(const TriangleMesh& mesh, const std::string& format) {
  std::ostringstream x;
  x.precision(9);
  if (format == "obj") {
    x << "# written by handover\n";
    for (const Eigen::Vector3d& v : mesh.vertices) x << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
    for (const Eigen::Vector3i& f : mesh.faces) x << "f " << f.x() + 1 << ' ' << f.y() + 1 << ' ' << f.z() + 1 << '\n';
    return x.str();
  }
  if (format == "ply") {
    x << "ply\nformat ascii 1.0\ncomment written by handover\nelement vertex " << mesh.vertices.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << mesh.faces.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const Eigen::Vector3d& v : mesh.vertices) x << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
    for (const Eigen::Vector3i& f : mesh.faces) x << "3 " << f.x() << ' ' << f.y() << ' ' << f.z() << '\n';
    return x.str();
  }
  if (format == "stl") {  // binary: an 80-byte header, the count, then normal, corners and 2 bytes per triangle
    std::string out(80, ' ');
    out.replace(0, 19, "written by handover");
    const std::uint32_t n = static_cast<std::uint32_t>(mesh.faces.size());
    char count[4];
    std::memcpy(count, &n, 4);
    out.append(count, 4);
    for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
      const Eigen::Vector3d normal = mesh.faceNormal(f);
      for (int a = 0; a < 3; ++a) putFloat(out, static_cast<float>(normal[a]));
      for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 3; ++a) putFloat(out, static_cast<float>(mesh.corner(f, k)[a]));
      out.append(2, '\0');
    }
    return out;
  }
  throw InputError("mesh format", format, "expected obj, ply or stl");
}

void writeMeshFile(const TriangleMesh& mesh, const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty()) ext.erase(0, 1);
  writeWhole(path, meshFileBytes(mesh, ext));
}

}  // namespace handover
