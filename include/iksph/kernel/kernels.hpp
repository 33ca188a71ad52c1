// All SPH smoothing kernels of iksph and the Kernel concept they model.
#pragma once

#include "iksph/kernel/concept.hpp"
#include "iksph/kernel/cubic_spline.hpp"
#include "iksph/kernel/quintic_spline.hpp"
#include "iksph/kernel/wendland_c2.hpp"
