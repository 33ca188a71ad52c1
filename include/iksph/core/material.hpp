// Forwarding header (iksph 0.x): moved to iksph/base/material.hpp; kept for one minor version.
#pragma once

#include "iksph/base/material.hpp"
