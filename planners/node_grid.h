#pragma once
// Nearest-node queries for the planning trees: a uniform hash grid of node ids (dynamic insert and
// remove, as the trees grow, lose branches and re-root; a static k-d tree would need rebuilding).

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace ooe::planners {

class NodeGrid {
 public:
  explicit NodeGrid(double cell_m = 1.0) : cell_(cell_m) {}
  void clear() {
    cells_.clear();
    size_ = 0;
    lo_ = Eigen::Vector3i::Constant(1 << 20);
    hi_ = Eigen::Vector3i::Constant(-(1 << 20));
  }
  void insert(int id, const Eigen::Vector3d& p);
  void remove(int id, const Eigen::Vector3d& p);
  size_t size() const { return size_; }
  // Nearest id (-1 when empty) and its squared distance. `points` maps id -> position.
  int nearest(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& points,
              double* dist2 = nullptr) const;
  // Up to max_count ids within radius, nearest first.
  std::vector<int> within(const Eigen::Vector3d& p, double radius,
                          const std::vector<Eigen::Vector3d>& points, int max_count) const;

 private:
  using Key = int64_t;
  Key keyOf(const Eigen::Vector3i& c) const {
    return (static_cast<int64_t>(c.x() + (1 << 20)) << 42) |
           (static_cast<int64_t>(c.y() + (1 << 20)) << 21) |
           static_cast<int64_t>(c.z() + (1 << 20));
  }
  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const;
  double cell_;
  size_t size_ = 0;
  std::unordered_map<Key, std::vector<int>> cells_;
  Eigen::Vector3i lo_ = Eigen::Vector3i::Constant(1 << 20),
                  hi_ = Eigen::Vector3i::Constant(-(1 << 20));
};

}  // namespace ooe::planners
