#include "sim/mesh/mesh_repair.h"

#include <cmath>
#include <map>
#include <tuple>

namespace handover {

MeshRepairs weldAndDropCollapsed(TriangleMesh& mesh) {
  MeshRepairs r;
  for (const Eigen::Vector3d& v : mesh.vertices)
    if (!v.allFinite()) return r;  // NaN has no order to weld by: solidProblem refuses the mesh
  std::map<std::tuple<double, double, double>, int> index;
  std::vector<int> remap(mesh.vertices.size());
  std::vector<Eigen::Vector3d> kept;
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& v = mesh.vertices[i];
    const auto [it, inserted] = index.try_emplace({v.x(), v.y(), v.z()}, static_cast<int>(kept.size()));
    if (inserted) kept.push_back(v);
    remap[i] = it->second;
  }
  r.welded_vertices = static_cast<int>(mesh.vertices.size() - kept.size());
  std::vector<Eigen::Vector3i> faces;
  for (const Eigen::Vector3i& f : mesh.faces) {
    const Eigen::Vector3i g(remap[f[0]], remap[f[1]], remap[f[2]]);
    if (g[0] == g[1] || g[1] == g[2] || g[0] == g[2]) {
      ++r.dropped_faces;
      continue;
    }
    faces.push_back(g);
  }
  mesh.vertices.swap(kept);
  mesh.faces.swap(faces);
  return r;
}

std::string solidProblem(const TriangleMesh& mesh) {
  if (mesh.faces.empty()) return "no triangles";
  for (const Eigen::Vector3d& v : mesh.vertices)
    if (!v.allFinite()) return "a vertex has a non-finite coordinate";
  const double size = mesh.bounds().diagonal().norm();
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f)
    if (mesh.faceArea(f) <= 1e-12 * size * size)
      return "triangle " + std::to_string(f) + " is degenerate (its corners are collinear)";
  // Each directed edge once, and its reverse once: closed, manifold and consistently wound.
  std::map<std::pair<int, int>, int> directed;
  for (const Eigen::Vector3i& f : mesh.faces)
    for (int k = 0; k < 3; ++k) ++directed[{f[k], f[(k + 1) % 3]}];
  int holes = 0, crowded = 0, flipped = 0;
  for (const auto& [edge, n] : directed) {
    const auto back = directed.find({edge.second, edge.first});
    const int m = back == directed.end() ? 0 : back->second;
    if (n + m > 2) ++crowded;
    else if (n == 2) ++flipped;
    else if (m == 0) ++holes;
  }
  if (crowded > 0) return "not manifold: " + std::to_string(crowded) + " edges are shared by more than two triangles";
  if (holes > 0) return "not closed: " + std::to_string(holes) + " edges border only one triangle (the mesh has holes)";
  if (flipped > 0) return "inconsistently wound: " + std::to_string(flipped / 2) + " edges join triangles facing opposite ways";
  return "";
}

}  // namespace handover
