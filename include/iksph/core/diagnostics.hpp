// Forwarding header (iksph 0.x): moved to iksph/base/diagnostics.hpp; kept for one minor version.
#pragma once

#include "iksph/base/diagnostics.hpp"
