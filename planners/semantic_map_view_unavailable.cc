// Built while mapping/ has no SemanticMap implementation yet (see planners/CMakeLists.txt):
// planners then need PlannerInput::view.
#include "planners/semantic_map_view.h"

namespace ooe::planners {

std::unique_ptr<MapView> makeSemanticMapView(const mapping::SemanticMap&) { return nullptr; }

}  // namespace ooe::planners
