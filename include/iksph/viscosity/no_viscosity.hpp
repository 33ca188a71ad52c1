// The "off" artificial viscosity: compiles the term away.
#pragma once

#include <concepts>

#include "iksph/viscosity/concept.hpp"

namespace iksph {

/// No artificial viscosity (empty; the stepper skips the term with if constexpr).
template <std::floating_point Scalar = double>
struct no_viscosity {
  using scalar_type = Scalar;
  static constexpr bool enabled = false;
  [[nodiscard]] constexpr Scalar pi(Scalar, Scalar, Scalar, Scalar, Scalar) const noexcept {
    return 0;
  }
};

static_assert(ArtificialViscosity<no_viscosity<double>>);

}  // namespace iksph
