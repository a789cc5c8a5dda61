#pragma once
// People placed in a scenario's world (worlds/placement.h: on the floor, clear of the world,
// reachable, closing no passage), as scenario objects.

#include <vector>

#include "ooe/scenarios/scenario.h"
#include "ooe/worlds/placement.h"

namespace ooe::scenarios {

using worlds::PlacementConfig;

// The scenario's objects replaced by config.people people (class `person`, 1.75 m tall, the
// default figure or config.mesh, ids person_1 ...), deterministic in (scenario, config). People
// stand on the floor of describeWorld (the bounds' floor, or z = 0 within them), over the world's
// solid. Throws InputError when fewer fit, saying how many did, or when the scenario's classes
// have no `person`.
std::vector<ObjectSpec> placePeople(const Scenario& scenario, const PlacementConfig& config);

}  // namespace ooe::scenarios
