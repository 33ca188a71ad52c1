// Forwarding header (iksph 0.x): moved to iksph/drive/guard.hpp; kept for one minor version.
#pragma once

#include "iksph/drive/guard.hpp"
