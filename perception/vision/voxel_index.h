#pragma once
// Points sorted into cubic cells for neighbourhood queries (radius search, nearest point), built once
// per cloud: points sorted by cell, each occupied cell's run found through an open-addressing hash
// table. No allocation per query.
#include <cmath>
#include <cstdint>
#include <vector>

#include "controller/common/types.h"

namespace handover {

class VoxelIndex {
 public:
  explicit VoxelIndex(double cell = 0.01) : cell_(cell) {}
  void build(const std::vector<Eigen::Vector3d>& points);
  double cell() const { return cell_; }
  bool empty() const { return points_ == nullptr || points_->empty(); }

  // Calls f(index) for every point within `radius` of p (radius <= cell: the 27 cells around p).
  template <typename F>
  void forEachWithin(const Eigen::Vector3d& p, double radius, F f) const {
    if (empty()) return;
    const double r2 = radius * radius;
    const int reach = radius <= cell_ ? 1 : static_cast<int>(std::ceil(radius / cell_));
    const int cx = coord(p.x()), cy = coord(p.y()), cz = coord(p.z());
    for (int dx = -reach; dx <= reach; ++dx)
      for (int dy = -reach; dy <= reach; ++dy)
        for (int dz = -reach; dz <= reach; ++dz) {
          size_t begin, end;
          if (!cellRange(key(cx + dx, cy + dy, cz + dz), begin, end)) continue;
          for (size_t k = begin; k < end; ++k) {
            const int i = order_[k];
            if (((*points_)[i] - p).squaredNorm() <= r2) f(i);
          }
        }
  }
  // For every occupied cell: f(members, around), the indices of its points and of every point in it and
  // the 26 cells around it (a superset of each member's neighbours within one cell). Per-point queries
  // over a whole cloud cost a 27-cell look-up per cell, not per point.
  template <typename F>
  void forEachCell(F f) const {
    std::vector<int> members, around;
    for (const Cell& c : cells_) {
      members.assign(order_.begin() + c.begin, order_.begin() + c.end);
      around.clear();
      const int cx = keyCoord(c.key, 42), cy = keyCoord(c.key, 21), cz = keyCoord(c.key, 0);
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            size_t begin, end;
            if (cellRange(key(cx + dx, cy + dy, cz + dz), begin, end)) around.insert(around.end(), order_.begin() + begin, order_.begin() + end);
          }
      f(members, around);
    }
  }
  // Whether any point lies within `radius` of p (stops at the first).
  bool anyWithin(const Eigen::Vector3d& p, double radius) const;
  // The nearest point within max_distance, or -1.
  int nearest(const Eigen::Vector3d& p, double max_distance, double* distance = nullptr) const;

 private:
  int coord(double x) const { return static_cast<int>(std::floor(x / cell_)); }
  static std::uint64_t key(int x, int y, int z) {
    auto u = [](int v) { return static_cast<std::uint64_t>(static_cast<std::uint32_t>(v + (1 << 20))) & 0x1FFFFF; };
    return (u(x) << 42) | (u(y) << 21) | u(z);
  }
  // One cell coordinate back from a key (shift 42: x, 21: y, 0: z).
  static int keyCoord(std::uint64_t key, int shift) { return static_cast<int>((key >> shift) & 0x1FFFFF) - (1 << 20); }
  bool cellRange(std::uint64_t k, size_t& begin, size_t& end) const;
  static size_t slot(std::uint64_t k, size_t mask) { return static_cast<size_t>((k * 0x9E3779B97F4A7C15ull) >> 20) & mask; }

  struct Cell {
    std::uint64_t key = ~0ull;  // ~0: empty slot
    std::uint32_t begin = 0, end = 0;
  };
  double cell_;
  const std::vector<Eigen::Vector3d>* points_ = nullptr;
  std::vector<int> order_;   // point indices, sorted by cell
  std::vector<Cell> table_;  // power-of-two size, at most half full
  std::vector<Cell> cells_;  // the occupied cells, in key order
};

}  // namespace handover
