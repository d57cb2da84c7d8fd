#include "sim/mesh/convex_hull.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <cstdio>
#include <limits>
#include <map>

#include "sim/mesh/mass_properties.h"
#include "sim/mesh/triangle_mesh.h"

namespace handover {
namespace {

// One qhull run; its messages go to a buffer that is dropped (a flat point set is an answer, not an error).
std::optional<ConvexHull> runQhull(const std::vector<Eigen::Vector3d>& points, const char* options) {
  std::vector<coordT> coords;
  coords.reserve(points.size() * 3);
  for (const Eigen::Vector3d& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  char* log_text = nullptr;
  size_t log_size = 0;
  FILE* log = open_memstream(&log_text, &log_size);
  if (!log) return std::nullopt;
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, log);
  std::string command = std::string("qhull ") + options;
  const int status = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False, command.data(), nullptr, log);
  std::optional<ConvexHull> hull;
  if (status == 0) {
    hull.emplace();
    std::map<int, int> index;  // qhull point id -> hull vertex
    facetT* facet;
    FORALLfacets {
      Eigen::Vector3i tri;
      int k = 0;
      vertexT *vertex, **vertexp;
      FOREACHvertex_(facet->vertices) {
        const int id = qh_pointid(qh, vertex->point);
        const auto [it, inserted] = index.try_emplace(id, static_cast<int>(hull->vertices.size()));
        if (inserted) hull->vertices.push_back(points[id]);
        if (k < 3) tri[k] = it->second;
        ++k;
      }
      if (k != 3) continue;  // 'Qt' triangulates every facet
      const Eigen::Vector3d n(facet->normal[0], facet->normal[1], facet->normal[2]);
      const Eigen::Vector3d &a = hull->vertices[tri[0]], &b = hull->vertices[tri[1]], &c = hull->vertices[tri[2]];
      if ((b - a).cross(c - a).dot(n) < 0) std::swap(tri[1], tri[2]);
      hull->faces.push_back(tri);
      hull->planes.emplace_back(n.x(), n.y(), n.z(), facet->offset);
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  std::fclose(log);
  std::free(log_text);
  if (!hull || hull->faces.size() < 4) return std::nullopt;
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : hull->vertices) box.extend(v);
  hull->centre = box.center();
  for (const Eigen::Vector3d& v : hull->vertices) hull->radius = std::max(hull->radius, (v - hull->centre).norm());
  TriangleMesh mesh{hull->vertices, hull->faces};
  hull->volume = massProperties(mesh).volume;
  if (!(hull->volume > 0)) return std::nullopt;
  return hull;
}

}  // namespace

std::optional<ConvexHull> convexHull(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) return std::nullopt;
  // Qt: triangulated output; QJ (joggled input) only if the exact run fails on a nearly flat set.
  if (auto hull = runQhull(points, "Qt")) return hull;
  return runQhull(points, "QJ");
}

bool ConvexHull::within(const Eigen::Vector3d& p, double d) const {
  if ((p - centre).norm() - radius >= d) return false;
  for (const Eigen::Vector4d& plane : planes)
    if (plane.head<3>().dot(p) + plane[3] >= d) return false;
  return signedDistance(p) < d;
}

double ConvexHull::rayEntry(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
  // Cyrus-Beck: the ray's parameter interval inside every face plane.
  double enter = 0, leave = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector4d& plane : planes) {
    const double along = plane.head<3>().dot(d), height = plane.head<3>().dot(o) + plane[3];
    if (std::abs(along) < 1e-15) {
      if (height > 0) return std::numeric_limits<double>::infinity();
      continue;
    }
    const double t = -height / along;
    if (along < 0) enter = std::max(enter, t);
    else leave = std::min(leave, t);
    if (enter > leave) return std::numeric_limits<double>::infinity();
  }
  return enter;
}

double ConvexHull::signedDistance(const Eigen::Vector3d& p) const {
  double inside = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector4d& plane : planes) inside = std::max(inside, plane.head<3>().dot(p) + plane[3]);
  if (inside <= 0) return inside;
  // Outside: the nearest point lies on a face that p is in front of.
  double best2 = std::numeric_limits<double>::infinity();
  for (size_t f = 0; f < faces.size(); ++f) {
    if (planes[f].head<3>().dot(p) + planes[f][3] <= 0) continue;
    const Eigen::Vector3d q = closestOnTriangle(p, vertices[faces[f][0]], vertices[faces[f][1]], vertices[faces[f][2]]);
    best2 = std::min(best2, (q - p).squaredNorm());
  }
  return std::sqrt(best2);
}

}  // namespace handover
