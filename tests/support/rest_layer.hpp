// Test helper: the stress layer with its boundary particles at rest (layer_velocity::at_rest, the
// energy-conserving layer: docs/stability.md), built from the layer scene::add_stress_layer (or
// a case) returns, so it can stand in a Config's boundary slot.
#pragma once

#include "iksph/boundary/stress_layer.hpp"

namespace iksph::testing {

struct rest_layer : iksph::stress_layer<2> {
  rest_layer() = default;
  rest_layer(const iksph::stress_layer<2>& b) : iksph::stress_layer<2>(b) {  // NOLINT: implicit
    velocity = iksph::layer_velocity::at_rest;
  }
};

}  // namespace iksph::testing
