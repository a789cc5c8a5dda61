#pragma once
// The built-in world sources' registrations (scenario.h WorldSourceRegistration), one each: the
// generators of worlds/ (maze, building, warehouse, yard) and the world files (mesh, a posed
// mesh list, an SDF world).

#include "ooe/scenarios/scenario.h"

namespace ooe::scenarios {

WorldSourceRegistration mazeSource();
WorldSourceRegistration buildingSource();
WorldSourceRegistration warehouseSource();
WorldSourceRegistration yardSource();
WorldSourceRegistration meshSource();
WorldSourceRegistration meshesSource();
WorldSourceRegistration sdfSource();

}  // namespace ooe::scenarios
