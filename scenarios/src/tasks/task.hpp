// The tasks' interface is public (the Python module calls it too).
#pragma once

#include "dexcube/scenarios/tasks.hpp"
