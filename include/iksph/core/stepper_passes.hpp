// Forwarding header (iksph 0.x): the pair passes now live in iksph/core/passes.hpp, on the engine
// of core/engine.hpp; kept for one minor version.
#pragma once

#include "iksph/core/stepper.hpp"
