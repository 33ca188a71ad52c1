// Forwarding header (iksph 0.x): moved to iksph/analysis/characteristic_loads.hpp; kept for one
// minor version.
#pragma once

#include "iksph/analysis/characteristic_loads.hpp"
