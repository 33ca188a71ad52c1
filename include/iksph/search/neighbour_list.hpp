// Forwarding header (iksph 0.x): moved to iksph/base/neighbour_list.hpp; kept for one minor
// version.
#pragma once

#include "iksph/base/neighbour_list.hpp"
