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
  const size_t mask = capacity - 1;
  for (size_t s = 0; s < order_.size();) {
    const std::uint64_t k = keys[order_[s]];
    size_t e = s;
    while (e < order_.size() && keys[order_[e]] == k) ++e;
    size_t i = slot(k, mask);
    while (table_[i].key != ~0ull) i = (i + 1) & mask;
    table_[i] = Cell{k, static_cast<std::uint32_t>(s), static_cast<std::uint32_t>(e)};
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
  for (int dx = -reach; dx <= reach; ++dx)
    for (int dy = -reach; dy <= reach; ++dy)
      for (int dz = -reach; dz <= reach; ++dz) {
        size_t begin, end;
        if (!cellRange(key(cx + dx, cy + dy, cz + dz), begin, end)) continue;
        for (size_t k = begin; k < end; ++k)
          if (((*points_)[order_[k]] - p).squaredNorm() <= r2) return true;
      }
  return false;
}

int VoxelIndex::nearest(const Eigen::Vector3d& p, double max_distance, double* distance) const {
  int best = -1;
  double best2 = max_distance * max_distance;
  forEachWithin(p, max_distance, [&](int i) {
    const double d2 = ((*points_)[i] - p).squaredNorm();
    if (d2 < best2 || (d2 == best2 && best < 0)) {
      best2 = d2;
      best = i;
    }
  });
  if (distance && best >= 0) *distance = std::sqrt(best2);
  return best;
}

}  // namespace handover
