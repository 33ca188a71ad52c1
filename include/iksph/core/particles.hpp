// Forwarding header (iksph 0.x): moved to iksph/base/particles.hpp; kept for one minor version.
#pragma once

#include "iksph/base/particles.hpp"
