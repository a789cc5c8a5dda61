#pragma once
// MapView over the real map: forwards to mapping::SemanticMap's declared queries (the planners'
// only dependency on mapping).

#include <memory>

#include "ooe/planners/map_view.h"

namespace ooe::planners {

// The view keeps a reference: `map` must outlive it.
std::unique_ptr<MapView> makeSemanticMapView(const mapping::SemanticMap& map);

}  // namespace ooe::planners
