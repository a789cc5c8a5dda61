#pragma once
// MapView over the real map: forwards to mapping::SemanticMap's declared queries (the planners'
// only dependency on mapping).

#include <memory>

#include "planners/map_view.h"

namespace ooe::planners {

// nullptr when this build has no SemanticMap implementation to link against.
std::unique_ptr<MapView> makeSemanticMapView(const mapping::SemanticMap& map);

}  // namespace ooe::planners
