#include "sim/mesh/convex_decomposition.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>

namespace handover {
namespace {

struct Grid {
  Eigen::Vector3d origin;
  double h = 0;
  Eigen::Vector3i n;
  int size() const { return n.x() * n.y() * n.z(); }
  int index(int i, int j, int k) const { return (k * n.y() + j) * n.x() + i; }
  Eigen::Vector3i cell(int v) const { return {v % n.x(), (v / n.x()) % n.y(), v / (n.x() * n.y())}; }
  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d q = (p - origin) / h;
    return {std::clamp(int(std::floor(q.x())), 0, n.x() - 1), std::clamp(int(std::floor(q.y())), 0, n.y() - 1),
            std::clamp(int(std::floor(q.z())), 0, n.z() - 1)};
  }
  Eigen::Vector3d centre(int v) const { return origin + (cell(v).cast<double>() + Eigen::Vector3d::Constant(0.5)) * h; }
};

// Per voxel, the surface samples farthest along -x, +x, -y, +y, -z, +z.
struct Extremes {
  std::array<Eigen::Vector3d, 6> p;
  void add(const Eigen::Vector3d& q, bool first) {
    for (int a = 0; a < 3; ++a) {
      if (first || q[a] < p[2 * a][a]) p[2 * a] = q;
      if (first || q[a] > p[2 * a + 1][a]) p[2 * a + 1] = q;
    }
  }
};

class Voxels {
 public:
  Voxels(const TriangleMesh& mesh, const DecompositionConfig& c) {
    const Eigen::AlignedBox3d box = mesh.bounds();
    const double longest = box.sizes().maxCoeff();
    grid_.h = std::clamp(std::cbrt(box.volume() / c.voxels), longest / c.max_resolution, longest / c.min_resolution);
    grid_.origin = box.min() - Eigen::Vector3d::Constant(grid_.h);
    for (int a = 0; a < 3; ++a) grid_.n[a] = static_cast<int>(std::ceil(box.sizes()[a] / grid_.h)) + 2;
    interior_.assign(grid_.size(), 0);
    extreme_.assign(grid_.size(), -1);
    fillInterior(mesh);
    sampleSurface(mesh);
  }
  const Grid& grid() const { return grid_; }
  bool solid(int v) const { return interior_[v] || extreme_[v] >= 0; }
  bool interior(int v) const { return interior_[v]; }
  const Extremes* extremes(int v) const { return extreme_[v] >= 0 ? &extremes_[extreme_[v]] : nullptr; }

 private:
  // Parity of crossings along +z through each column's centre (nudged off the grid lines so that no ray
  // meets an edge or a vertex of a mesh built on round numbers).
  void fillInterior(const TriangleMesh& mesh) {
    const double jx = 0.5 + 1.234567e-4, jy = 0.5 + 2.345678e-4;
    std::vector<std::vector<double>> hits(grid_.n.x() * grid_.n.y());
    for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
      const Eigen::Vector3d &a = mesh.corner(f, 0), &b = mesh.corner(f, 1), &c = mesh.corner(f, 2);
      const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
      if (std::abs(det) < 1e-18) continue;  // seen edge-on from below
      const int i0 = std::max(0, int(std::floor((std::min({a.x(), b.x(), c.x()}) - grid_.origin.x()) / grid_.h - jx)));
      const int i1 = std::min(grid_.n.x() - 1, int(std::ceil((std::max({a.x(), b.x(), c.x()}) - grid_.origin.x()) / grid_.h - jx)));
      const int j0 = std::max(0, int(std::floor((std::min({a.y(), b.y(), c.y()}) - grid_.origin.y()) / grid_.h - jy)));
      const int j1 = std::min(grid_.n.y() - 1, int(std::ceil((std::max({a.y(), b.y(), c.y()}) - grid_.origin.y()) / grid_.h - jy)));
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          const double x = grid_.origin.x() + (i + jx) * grid_.h, y = grid_.origin.y() + (j + jy) * grid_.h;
          const double u = ((x - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (y - a.y())) / det;
          const double v = ((b.x() - a.x()) * (y - a.y()) - (x - a.x()) * (b.y() - a.y())) / det;
          if (u < 0 || v < 0 || u + v > 1) continue;
          hits[j * grid_.n.x() + i].push_back(a.z() + u * (b.z() - a.z()) + v * (c.z() - a.z()));
        }
    }
    for (int j = 0; j < grid_.n.y(); ++j)
      for (int i = 0; i < grid_.n.x(); ++i) {
        std::vector<double>& z = hits[j * grid_.n.x() + i];
        std::sort(z.begin(), z.end());
        for (size_t p = 0; p + 1 < z.size(); p += 2)
          for (int k = 0; k < grid_.n.z(); ++k) {
            const double zc = grid_.origin.z() + (k + 0.5) * grid_.h;
            if (zc > z[p] && zc < z[p + 1]) interior_[grid_.index(i, j, k)] = 1;
          }
      }
  }
  // Samples on every triangle at most half a voxel apart: m x m / 2 points, m by the longest edge (a mesh
  // of long slivers costs m^2 per sliver: a known limit, not capped).
  void sampleSurface(const TriangleMesh& mesh) {
    for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
      const Eigen::Vector3d &a = mesh.corner(f, 0), &b = mesh.corner(f, 1), &c = mesh.corner(f, 2);
      const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
      const int m = std::max(1, static_cast<int>(std::ceil(longest / (0.5 * grid_.h))));
      for (int i = 0; i <= m; ++i)
        for (int j = 0; i + j <= m; ++j) {
          const Eigen::Vector3d q = a + (b - a) * (double(i) / m) + (c - a) * (double(j) / m);
          const Eigen::Vector3i cell = grid_.cellOf(q);
          const int v = grid_.index(cell.x(), cell.y(), cell.z());
          const bool first = extreme_[v] < 0;
          if (first) {
            extreme_[v] = static_cast<int>(extremes_.size());
            extremes_.emplace_back();
          }
          extremes_[extreme_[v]].add(q, first);
        }
    }
  }

  Grid grid_;
  std::vector<char> interior_;
  std::vector<int> extreme_;  // index into extremes_, -1 if no surface sample
  std::vector<Extremes> extremes_;
};

struct Piece {
  std::vector<int> voxels;
  std::optional<ConvexHull> hull;
  double concavity = 0;
};

class Decomposer {
 public:
  Decomposer(const TriangleMesh& mesh, const DecompositionConfig& c) : voxels_(mesh, c), config_(c) {
    const Grid& g = voxels_.grid();
    label_.assign(g.size(), -1);
    for (int v = 0; v < g.size(); ++v)
      if (voxels_.solid(v)) total_volume_ += volumeOf(v);
  }

  std::vector<ConvexHull> run() {
    std::vector<int> all;
    for (int v = 0; v < voxels_.grid().size(); ++v)
      if (voxels_.solid(v)) all.push_back(v);
    auto worse = [](const Piece& a, const Piece& b) { return a.concavity < b.concavity; };
    std::priority_queue<Piece, std::vector<Piece>, decltype(worse)> open(worse);
    std::vector<Piece> done;
    for (Piece& p : components(all)) open.push(std::move(p));
    while (!open.empty()) {
      Piece p = open.top();
      open.pop();
      const int pieces = static_cast<int>(open.size() + done.size()) + 1;
      const auto [gap, depth] = p.hull ? deepestGap(p) : std::pair<Eigen::Vector3i, int>{{}, 0};
      if (depth < config_.min_gap || pieces >= config_.max_pieces) {
        done.push_back(std::move(p));
        continue;
      }
      std::vector<Piece> parts;
      for (const std::vector<int>& half : cutThrough(p.voxels, gap))
        for (Piece& q : components(half)) parts.push_back(std::move(q));
      if (pieces - 1 + static_cast<int>(parts.size()) > config_.max_pieces || parts.size() < 2) {
        done.push_back(std::move(p));
        continue;
      }
      for (Piece& q : parts) open.push(std::move(q));
    }
    std::vector<ConvexHull> hulls;
    for (Piece& p : done)
      if (p.hull) hulls.push_back(std::move(*p.hull));
    return hulls;
  }

 private:
  double volumeOf(int v) const { return std::pow(voxels_.grid().h, 3) * (voxels_.interior(v) ? 1.0 : 0.5); }

  // The hull's points: surface extremes of the voxels, and the centres of interior voxels on the cut faces.
  std::vector<Eigen::Vector3d> points(const std::vector<int>& set) {
    mark(set, 1);
    const Grid& g = voxels_.grid();
    std::vector<Eigen::Vector3d> out;
    for (int v : set) {
      if (const Extremes* e = voxels_.extremes(v)) {
        out.insert(out.end(), e->p.begin(), e->p.end());
        continue;
      }
      const Eigen::Vector3i c = g.cell(v);
      bool cut = false;
      for (int a = 0; a < 3 && !cut; ++a)
        for (int s : {-1, 1}) {
          Eigen::Vector3i d = c;
          d[a] += s;
          if (d[a] < 0 || d[a] >= g.n[a]) continue;
          const int w = g.index(d.x(), d.y(), d.z());
          if (voxels_.solid(w) && label_[w] != 1) cut = true;
        }
      if (cut) out.push_back(g.centre(v));
    }
    mark(set, -1);
    return out;
  }
  void mark(const std::vector<int>& set, int value) {
    for (int v : set) label_[v] = value;
  }

  Piece makePiece(std::vector<int> set) {
    Piece p;
    p.voxels = std::move(set);
    p.hull = convexHull(points(p.voxels));
    double solid = 0;
    for (int v : p.voxels) solid += volumeOf(v);
    p.concavity = p.hull ? (p.hull->volume - solid) / total_volume_ : 0;
    return p;
  }

  // Connected parts (26-neighbours) of a voxel set.
  std::vector<Piece> components(const std::vector<int>& set) {
    const Grid& g = voxels_.grid();
    mark(set, 1);
    std::vector<std::vector<int>> parts;
    for (int seed : set) {
      if (label_[seed] != 1) continue;
      std::vector<int> part{seed};
      label_[seed] = 2;
      for (size_t q = 0; q < part.size(); ++q) {
        const Eigen::Vector3i c = g.cell(part[q]);
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const Eigen::Vector3i d = c + Eigen::Vector3i(dx, dy, dz);
              if ((d.array() < 0).any() || (d.array() >= g.n.array()).any()) continue;
              const int w = g.index(d.x(), d.y(), d.z());
              if (label_[w] == 1) label_[w] = 2, part.push_back(w);
            }
      }
      parts.push_back(std::move(part));
    }
    mark(set, -1);
    std::vector<Piece> out;
    for (std::vector<int>& part : parts) out.push_back(makePiece(std::move(part)));
    return out;
  }

  // The empty voxel inside the piece's hull farthest (city-block voxels) from the piece: the deepest point of
  // its concavity. Depth 0 if the hull holds no empty voxel.
  std::pair<Eigen::Vector3i, int> deepestGap(const Piece& p) {
    const Grid& g = voxels_.grid();
    Eigen::Vector3i lo = Eigen::Vector3i::Constant(std::numeric_limits<int>::max()), hi = -lo;
    for (int v : p.voxels) lo = lo.cwiseMin(g.cell(v)), hi = hi.cwiseMax(g.cell(v));
    const Eigen::Vector3i size = hi - lo + Eigen::Vector3i::Ones();
    auto local = [&](const Eigen::Vector3i& c) { return ((c.z() - lo.z()) * size.y() + (c.y() - lo.y())) * size.x() + (c.x() - lo.x()); };
    std::vector<int> dist(size.prod(), -1);
    std::vector<Eigen::Vector3i> queue;
    for (int v : p.voxels) dist[local(g.cell(v))] = 0, queue.push_back(g.cell(v));
    std::pair<Eigen::Vector3i, int> best{Eigen::Vector3i::Zero(), 0};
    for (size_t q = 0; q < queue.size(); ++q) {
      const Eigen::Vector3i c = queue[q];
      const int d = dist[local(c)];
      if (d > best.second && p.hull->signedDistance(g.centre(g.index(c.x(), c.y(), c.z()))) < 0) best = {c, d};
      for (int a = 0; a < 3; ++a)
        for (int s : {-1, 1}) {
          Eigen::Vector3i n = c;
          n[a] += s;
          if (n[a] < lo[a] || n[a] > hi[a] || dist[local(n)] >= 0) continue;
          dist[local(n)] = d + 1;
          queue.push_back(n);
        }
    }
    return best;
  }

  // The cut through the deepest point of the concavity, on the axis whose plane crosses the least of the
  // piece: a ring is cut across its tube, not into flat layers (cuts chosen by the children's hull volume
  // alone cannot tell them apart: both halves of a ring have the hull of the whole).
  std::array<std::vector<int>, 2> cutThrough(const std::vector<int>& set, const Eigen::Vector3i& gap) {
    const Grid& g = voxels_.grid();
    std::array<std::vector<int>, 2> chosen;
    size_t least = std::numeric_limits<size_t>::max();
    for (int a = 0; a < 3; ++a) {
      std::array<std::vector<int>, 2> side;
      size_t crossed = 0;
      for (int v : set) {
        const int c = g.cell(v)[a];
        side[c >= gap[a]].push_back(v);
        crossed += c == gap[a];
      }
      if (side[0].empty() || side[1].empty() || crossed >= least) continue;
      least = crossed;
      chosen = std::move(side);
    }
    return chosen;
  }

  Voxels voxels_;
  DecompositionConfig config_;
  std::vector<int> label_;
  double total_volume_ = 0;
};

}  // namespace

std::vector<ConvexHull> convexDecomposition(const TriangleMesh& mesh, const DecompositionConfig& config) {
  std::vector<ConvexHull> pieces = Decomposer(mesh, config).run();
  if (pieces.empty())
    if (auto hull = convexHull(mesh.vertices)) pieces.push_back(std::move(*hull));
  return pieces;
}

}  // namespace handover
