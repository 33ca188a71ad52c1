// Forwarding header (iksph 0.x): moved to iksph/interaction/pair_rule.hpp; kept for one minor
// version.
#pragma once

#include "iksph/interaction/pair_rule.hpp"
