#include "sim/mesh/mass_properties.h"

#include <array>

namespace handover {
namespace {

struct Sub {
  double f1, f2, f3, g0, g1, g2;
};

Sub subexpressions(double w0, double w1, double w2) {
  Sub s;
  const double t0 = w0 + w1, t1 = w0 * w0, t2 = t1 + w1 * t0;
  s.f1 = t0 + w2;
  s.f2 = t2 + w2 * s.f1;
  s.f3 = w0 * t1 + w1 * t2 + w2 * s.f2;
  s.g0 = s.f2 + w0 * (s.f1 + w0);
  s.g1 = s.f2 + w1 * (s.f1 + w1);
  s.g2 = s.f2 + w2 * (s.f1 + w2);
  return s;
}

}  // namespace

MassProperties massProperties(const TriangleMesh& mesh) {
  // Integrals of 1, x, y, z, x^2, y^2, z^2, xy, yz, zx over the solid.
  std::array<double, 10> in{};
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
    const Eigen::Vector3d &p0 = mesh.corner(f, 0), &p1 = mesh.corner(f, 1), &p2 = mesh.corner(f, 2);
    const Eigen::Vector3d d = (p1 - p0).cross(p2 - p0);
    const Sub x = subexpressions(p0.x(), p1.x(), p2.x());
    const Sub y = subexpressions(p0.y(), p1.y(), p2.y());
    const Sub z = subexpressions(p0.z(), p1.z(), p2.z());
    in[0] += d.x() * x.f1;
    in[1] += d.x() * x.f2;
    in[2] += d.y() * y.f2;
    in[3] += d.z() * z.f2;
    in[4] += d.x() * x.f3;
    in[5] += d.y() * y.f3;
    in[6] += d.z() * z.f3;
    in[7] += d.x() * (p0.y() * x.g0 + p1.y() * x.g1 + p2.y() * x.g2);
    in[8] += d.y() * (p0.z() * y.g0 + p1.z() * y.g1 + p2.z() * y.g2);
    in[9] += d.z() * (p0.x() * z.g0 + p1.x() * z.g1 + p2.x() * z.g2);
  }
  const std::array<double, 10> scale{1.0 / 6, 1.0 / 24, 1.0 / 24, 1.0 / 24, 1.0 / 60, 1.0 / 60, 1.0 / 60, 1.0 / 120, 1.0 / 120, 1.0 / 120};
  for (int i = 0; i < 10; ++i) in[i] *= scale[i];
  MassProperties m;
  m.volume = in[0];
  if (m.volume == 0) return m;
  const Eigen::Vector3d c = Eigen::Vector3d(in[1], in[2], in[3]) / m.volume;
  m.centroid = c;
  Eigen::Matrix3d& I = m.inertia;
  I(0, 0) = in[5] + in[6] - m.volume * (c.y() * c.y() + c.z() * c.z());
  I(1, 1) = in[4] + in[6] - m.volume * (c.z() * c.z() + c.x() * c.x());
  I(2, 2) = in[4] + in[5] - m.volume * (c.x() * c.x() + c.y() * c.y());
  I(0, 1) = I(1, 0) = -(in[7] - m.volume * c.x() * c.y());
  I(1, 2) = I(2, 1) = -(in[8] - m.volume * c.y() * c.z());
  I(0, 2) = I(2, 0) = -(in[9] - m.volume * c.z() * c.x());
  return m;
}

}  // namespace handover
