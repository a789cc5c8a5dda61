// Implementation of sim/mesh.h: owned by the scenarios/mesh work (issue 2).
#include "sim/mesh.h"
