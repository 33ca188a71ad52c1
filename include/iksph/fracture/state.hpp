// Forwarding header (iksph 0.x): moved to iksph/base/state.hpp; kept for one minor version.
#pragma once

#include "iksph/base/state.hpp"
