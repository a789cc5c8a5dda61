#include "ooe/planners/node_grid.h"

#include <algorithm>
#include <cmath>

namespace ooe::planners {

Eigen::Vector3i NodeGrid::cellOf(const Eigen::Vector3d& p) const {
  return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / cell_)),
                         static_cast<int>(std::floor(p.y() / cell_)),
                         static_cast<int>(std::floor(p.z() / cell_)));
}

void NodeGrid::insert(int id, const Eigen::Vector3d& p) {
  const Eigen::Vector3i c = cellOf(p);
  cells_[keyOf(c)].push_back(id);
  lo_ = lo_.cwiseMin(c);
  hi_ = hi_.cwiseMax(c);
  ++size_;
}

void NodeGrid::remove(int id, const Eigen::Vector3d& p) {
  auto it = cells_.find(keyOf(cellOf(p)));
  if (it == cells_.end()) return;
  auto& v = it->second;
  auto f = std::find(v.begin(), v.end(), id);
  if (f == v.end()) return;
  *f = v.back();
  v.pop_back();
  --size_;
  if (v.empty()) cells_.erase(it);
}

int NodeGrid::nearest(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& points,
                      double* dist2) const {
  if (size_ == 0) return -1;
  const Eigen::Vector3i c = cellOf(p);
  // Shells of cells around c; stop once the shell's inner distance exceeds the best found.
  const int max_k =
      std::max({std::abs(c.x() - lo_.x()), std::abs(c.x() - hi_.x()), std::abs(c.y() - lo_.y()),
                std::abs(c.y() - hi_.y()), std::abs(c.z() - lo_.z()), std::abs(c.z() - hi_.z())});
  int best = -1;
  double best_d2 = 0.0;
  auto consider = [&](const std::vector<int>& ids) {
    for (int id : ids) {
      const double d2 = (points[id] - p).squaredNorm();
      if (best < 0 || d2 < best_d2 || (d2 == best_d2 && id < best)) {
        best = id;
        best_d2 = d2;
      }
    }
  };
  for (int k = 0; k <= max_k; ++k) {
    // Far from every node the shells cost more than scanning all occupied cells: scan instead.
    const double shell_cells = std::pow(2.0 * k + 1.0, 3);
    if (shell_cells > 4.0 * static_cast<double>(cells_.size())) {
      best = -1;
      for (const auto& [key, ids] : cells_) consider(ids);
      break;
    }
    if (best >= 0) {
      const double inner = (k - 1) * cell_;
      if (inner > 0 && inner * inner > best_d2) break;
    }
    for (int dz = -k; dz <= k; ++dz)
      for (int dy = -k; dy <= k; ++dy)
        for (int dx = -k; dx <= k; ++dx) {
          if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != k) continue;
          auto it = cells_.find(keyOf(c + Eigen::Vector3i(dx, dy, dz)));
          if (it != cells_.end()) consider(it->second);
        }
  }
  if (dist2 != nullptr) *dist2 = best_d2;
  return best;
}

std::vector<int> NodeGrid::within(const Eigen::Vector3d& p, double radius,
                                  const std::vector<Eigen::Vector3d>& points, int max_count) const {
  std::vector<std::pair<double, int>> found;
  const Eigen::Vector3i a = cellOf(p - Eigen::Vector3d::Constant(radius));
  const Eigen::Vector3i b = cellOf(p + Eigen::Vector3d::Constant(radius));
  const double r2 = radius * radius;
  for (int z = a.z(); z <= b.z(); ++z)
    for (int y = a.y(); y <= b.y(); ++y)
      for (int x = a.x(); x <= b.x(); ++x) {
        auto it = cells_.find(keyOf(Eigen::Vector3i(x, y, z)));
        if (it == cells_.end()) continue;
        for (int id : it->second) {
          const double d2 = (points[id] - p).squaredNorm();
          if (d2 <= r2) found.emplace_back(d2, id);
        }
      }
  std::sort(found.begin(), found.end());  // Ties broken by id: deterministic.
  if (static_cast<int>(found.size()) > max_count) found.resize(max_count);
  std::vector<int> ids;
  ids.reserve(found.size());
  for (const auto& f : found) ids.push_back(f.second);
  return ids;
}

}  // namespace ooe::planners
