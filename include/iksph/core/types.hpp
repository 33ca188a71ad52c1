// Forwarding header (iksph 0.x): moved to iksph/base/types.hpp; kept for one minor version.
#pragma once

#include "iksph/base/types.hpp"
