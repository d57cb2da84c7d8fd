#include "sim/mesh/example_meshes.h"

#include <cmath>
#include <utility>

#include "sim/mesh/mass_properties.h"

namespace handover {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Faces wound outward: a shell built either way is turned so that its volume is positive.
void orientOutward(TriangleMesh& shell) {
  if (massProperties(shell).volume < 0)
    for (Eigen::Vector3i& f : shell.faces) std::swap(f[1], f[2]);
}

void append(TriangleMesh& to, const TriangleMesh& shell) {
  const int base = static_cast<int>(to.vertices.size());
  to.vertices.insert(to.vertices.end(), shell.vertices.begin(), shell.vertices.end());
  for (const Eigen::Vector3i& f : shell.faces) to.faces.push_back(f + Eigen::Vector3i::Constant(base));
}

// A solid of revolution about z from a profile (radius, z) whose first and last points lie on the axis.
TriangleMesh revolve(const std::vector<Eigen::Vector2d>& profile, int segments) {
  TriangleMesh m;
  const int rings = static_cast<int>(profile.size()) - 2;  // off-axis profile points
  m.vertices.emplace_back(0, 0, profile.front().y());
  for (int i = 1; i <= rings; ++i)
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * kPi * s / segments;
      m.vertices.emplace_back(profile[i].x() * std::cos(a), profile[i].x() * std::sin(a), profile[i].y());
    }
  m.vertices.emplace_back(0, 0, profile.back().y());
  const int top = static_cast<int>(m.vertices.size()) - 1;
  auto at = [&](int ring, int s) { return 1 + ring * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) {
    m.faces.emplace_back(0, at(0, s + 1), at(0, s));
    for (int i = 0; i + 1 < rings; ++i) {
      m.faces.emplace_back(at(i, s), at(i, s + 1), at(i + 1, s + 1));
      m.faces.emplace_back(at(i, s), at(i + 1, s + 1), at(i + 1, s));
    }
    m.faces.emplace_back(top, at(rings - 1, s), at(rings - 1, s + 1));
  }
  orientOutward(m);
  return m;
}

// A tube of radius r along the arc of radius R (centre c, in the plane of unit vectors u, w) from angle
// a0 to a1; closed loop if a full turn, else capped at both ends.
TriangleMesh arcTube(const Eigen::Vector3d& c, const Eigen::Vector3d& u, const Eigen::Vector3d& w, double R, double r, double a0,
                     double a1, int segments, int sides) {
  const bool loop = std::abs(a1 - a0 - 2 * kPi) < 1e-12;
  const int rings = loop ? segments : segments + 1;
  const Eigen::Vector3d axis = u.cross(w);
  TriangleMesh m;
  for (int i = 0; i < rings; ++i) {
    const double a = a0 + (a1 - a0) * i / segments;
    const Eigen::Vector3d radial = std::cos(a) * u + std::sin(a) * w;
    for (int k = 0; k < sides; ++k) {
      const double b = 2 * kPi * k / sides;
      m.vertices.push_back(c + (R + r * std::cos(b)) * radial + r * std::sin(b) * axis);
    }
  }
  auto at = [&](int i, int k) { return (i % rings) * sides + (k % sides); };
  for (int i = 0; i < (loop ? rings : rings - 1); ++i)
    for (int k = 0; k < sides; ++k) {
      m.faces.emplace_back(at(i, k), at(i + 1, k), at(i + 1, k + 1));
      m.faces.emplace_back(at(i, k), at(i + 1, k + 1), at(i, k + 1));
    }
  if (!loop)
    for (int end : {0, rings - 1}) {  // a fan from the centre of each end
      const double a = end == 0 ? a0 : a1;
      m.vertices.push_back(c + R * (std::cos(a) * u + std::sin(a) * w));
      const int centre = static_cast<int>(m.vertices.size()) - 1;
      for (int k = 0; k < sides; ++k)
        if (end == 0) m.faces.emplace_back(centre, at(end, k), at(end, k + 1));
        else m.faces.emplace_back(centre, at(end, k + 1), at(end, k));
    }
  orientOutward(m);
  return m;
}

}  // namespace

TriangleMesh torusMesh(double R, double r, int segments, int sides) {
  return arcTube(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), R, r, 0, 2 * kPi, segments, sides);
}

TriangleMesh mugMesh(int segments) {
  const double R = 0.041, wall = 0.006, half = 0.0475;
  TriangleMesh mug = revolve({{0, -half}, {R, -half}, {R, half}, {R - wall, half}, {R - wall, -half + wall}, {0, -half + wall}}, segments);
  // The handle: a half ring in the xz plane from the top of the wall round +x to its bottom, its ends 3 mm
  // inside the wall.
  const double handle_R = 0.0275, handle_r = 0.006, reach = std::asin(0.003 / handle_R);
  append(mug, arcTube({R, 0, 0.0025}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), handle_R, handle_r,
                      -kPi / 2 - reach, kPi / 2 + reach, segments / 2, 16));
  return mug;
}

TriangleMesh toolMesh(int segments) {
  const double handle_r = 0.014, shaft_r = 0.004, half = 0.1;
  return revolve({{0, -half}, {handle_r - 0.004, -half}, {handle_r, -half + 0.004}, {handle_r, 0}, {shaft_r, 0.003},
                  {shaft_r, half - 0.003}, {0, half}},
                 segments);
}

}  // namespace handover
