#include "perception/vision/voxel_index.h"

#include <algorithm>
#include <numeric>

namespace handover {

void VoxelIndex::build(const std::vector<Eigen::Vector3d>& points) {
  points_ = &points;
  std::vector<std::uint64_t> keys(points.size());
  for (size_t i = 0; i < points.size(); ++i) keys[i] = key(coord(points[i].x()), coord(points[i].y()), coord(points[i].z()));
  order_.resize(points.size());
  std::iota(order_.begin(), order_.end(), 0);
  std::sort(order_.begin(), order_.end(), [&](int a, int b) { return keys[a] != keys[b] ? keys[a] < keys[b] : a < b; });
  size_t capacity = 16;
  while (capacity < 2 * points.size()) capacity *= 2;
  table_.assign(capacity, Cell{});
  cells_.clear();
  const size_t mask = capacity - 1;
  for (size_t s = 0; s < order_.size();) {
    const std::uint64_t k = keys[order_[s]];
    size_t e = s;
    while (e < order_.size() && keys[order_[e]] == k) ++e;
    size_t i = slot(k, mask);
    while (table_[i].key != ~0ull) i = (i + 1) & mask;
    table_[i] = Cell{k, static_cast<std::uint32_t>(s), static_cast<std::uint32_t>(e)};
    cells_.push_back(table_[i]);
    s = e;
  }
}

bool VoxelIndex::cellRange(std::uint64_t k, size_t& begin, size_t& end) const {
  const size_t mask = table_.size() - 1;
  for (size_t i = slot(k, mask);; i = (i + 1) & mask) {
    const Cell& c = table_[i];
    if (c.key == ~0ull) return false;
    if (c.key == k) {
      begin = c.begin;
      end = c.end;
      return true;
    }
  }
}

bool VoxelIndex::anyWithin(const Eigen::Vector3d& p, double radius) const {
  if (empty()) return false;
  const double r2 = radius * radius;
  const int reach = radius <= cell_ ? 1 : static_cast<int>(std::ceil(radius / cell_));
  const int cx = coord(p.x()), cy = coord(p.y()), cz = coord(p.z());
  auto anyIn = [&](int x, int y, int z) {
    size_t begin, end;
    if (!cellRange(key(x, y, z), begin, end)) return false;
    for (size_t k = begin; k < end; ++k)
      if (((*points_)[order_[k]] - p).squaredNorm() <= r2) return true;
    return false;
  };
  if (anyIn(cx, cy, cz)) return true;  // most hits are in the point's own cell
  for (int dx = -reach; dx <= reach; ++dx)
    for (int dy = -reach; dy <= reach; ++dy)
      for (int dz = -reach; dz <= reach; ++dz)
        if ((dx || dy || dz) && anyIn(cx + dx, cy + dy, cz + dz)) return true;
  return false;
}

int VoxelIndex::nearest(const Eigen::Vector3d& p, double max_distance, double* distance) const {
  if (empty()) return -1;
  int best = -1;
  double best2 = max_distance * max_distance;
  const int cx = coord(p.x()), cy = coord(p.y()), cz = coord(p.z());
  auto scan = [&](int x, int y, int z) {
    size_t begin, end;
    if (!cellRange(key(x, y, z), begin, end)) return;
    for (size_t k = begin; k < end; ++k) {
      const int i = order_[k];
      const double d2 = ((*points_)[i] - p).squaredNorm();
      if (d2 < best2 || (d2 == best2 && (best < 0 || i < best))) {
        best2 = d2;
        best = i;
      }
    }
  };
  // The point's own cell first: a neighbour found there closer than the cell's nearest face is the
  // nearest of all.
  scan(cx, cy, cz);
  const Eigen::Vector3d lo(cx * cell_, cy * cell_, cz * cell_);
  const double face = std::min({p.x() - lo.x(), lo.x() + cell_ - p.x(), p.y() - lo.y(), lo.y() + cell_ - p.y(), p.z() - lo.z(),
                                lo.z() + cell_ - p.z()});
  if (best < 0 || best2 >= face * face) {
    const int reach = max_distance <= cell_ ? 1 : static_cast<int>(std::ceil(max_distance / cell_));
    for (int dx = -reach; dx <= reach; ++dx)
      for (int dy = -reach; dy <= reach; ++dy)
        for (int dz = -reach; dz <= reach; ++dz)
          if (dx || dy || dz) scan(cx + dx, cy + dy, cz + dz);
  }
  if (distance && best >= 0) *distance = std::sqrt(best2);
  return best;
}

}  // namespace handover
