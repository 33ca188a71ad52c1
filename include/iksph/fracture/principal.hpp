// Forwarding header (iksph 0.x): moved to iksph/base/principal.hpp; kept for one minor version.
#pragma once

#include "iksph/base/principal.hpp"
