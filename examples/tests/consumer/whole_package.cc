// Every installed header compiles (in one translation unit) and the package links whole: one
// function from each object file that uses a third-party library is referenced, so the linker
// needs everything the exported targets declare (see CMakeLists.txt).
#include <cstdio>

#include "ooe_all_headers.h"  // Generated: #include <ooe/<module>/<file>.h> for every header.

int main() {
  const void* used[] = {
      reinterpret_cast<const void*>(&ooe::sim::Renderer::llvmpipeThreadsInUse),  // OSMesa.
      reinterpret_cast<const void*>(&ooe::sim::firstCollision),                  // Bullet.
      reinterpret_cast<const void*>(&ooe::sim::makeMinSnapTrajectory),           // Ceres.
      reinterpret_cast<const void*>(&ooe::sim::loadMesh),                        // assimp.
      reinterpret_cast<const void*>(&ooe::detection::fromBgr),                   // OpenCV.
      reinterpret_cast<const void*>(&ooe::scenarios::yamlio::joinKey),           // yaml-cpp.
      reinterpret_cast<const void*>(&ooe::analysis::tickLabel),                  // Cairo.
      reinterpret_cast<const void*>(&ooe::mapping::SemanticMap::load),           // zlib.
      reinterpret_cast<const void*>(&ooe::runner::checkpointName),               // nlohmann_json.
  };
  int n = 0;
  for (const void* p : used) n += p != nullptr;
  std::printf("whole_package %d functions, version %s\n", n, OOE_VERSION);
  return 0;
}
