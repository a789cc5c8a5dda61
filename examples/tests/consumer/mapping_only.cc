// Links ooe::mapping alone: a map is made and queried.
#include <ooe/mapping/semantic_map.h>

#include <cstdio>

int main() {
  ooe::mapping::SemanticMap map(ooe::mapping::MapConfig{});
  double d = 0;
  std::printf("mapping_only voxel_size_m %.2f blocks %zu known %d\n", map.voxelSize(),
              map.numBlocks(), map.distance(Eigen::Vector3d::Zero(), &d) ? 1 : 0);
  return 0;
}
