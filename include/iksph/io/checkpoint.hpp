// Forwarding header (iksph 0.x): moved to iksph/drive/checkpoint.hpp; kept for one minor version.
#pragma once

#include "iksph/drive/checkpoint.hpp"
