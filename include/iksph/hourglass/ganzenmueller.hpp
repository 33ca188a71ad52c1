// Pairwise hourglass stiffness (Ganzenmueller 2015), with k = alpha E.
#pragma once

#include <cmath>
#include <concepts>
#include <stdexcept>

#include "iksph/hourglass/concept.hpp"

namespace iksph {

/// k = alpha * E, E Young's modulus of the material (Pa), alpha a
/// dimensionless coefficient (>= 0, default 1; see docs/theory.md for the
/// measured effect on the oscillating plate).
template <std::floating_point Scalar = double>
struct ganzenmueller_hourglass {
  using scalar_type = Scalar;
  static constexpr bool enabled = true;

  explicit ganzenmueller_hourglass(Scalar alpha = 1) : alpha_(alpha) {
    if (!(alpha >= 0) || !std::isfinite(alpha))
      throw std::invalid_argument("ganzenmueller_hourglass: 'alpha' must be finite and >= 0");
  }
  [[nodiscard]] Scalar stiffness(Scalar young) const noexcept { return alpha_ * young; }
  [[nodiscard]] Scalar alpha() const noexcept { return alpha_; }

 private:
  Scalar alpha_;
};

static_assert(HourglassControl<ganzenmueller_hourglass<double>>);

}  // namespace iksph
