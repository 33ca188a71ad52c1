// A user-written fluid-loading model (the `fluid_loading` slot, iksph/loading/concept.hpp): the
// water pressure falls linearly with the distance from the well along a fracture, from the paper's
// schedule at the well to zero at `reach`. Nothing in the library knows this type.
#pragma once

#include <algorithm>
#include <cstddef>
#include <stdexcept>

#include "iksph/base/types.hpp"
#include "iksph/loading/concept.hpp"
#include "iksph/loading/two_phase_loading.hpp"

namespace user {

/// p(j) = p_well(n, t) * max(0, 1 - |x_j - well| / reach): a crude stand-in for the pressure
/// drop of a viscous fluid along a straight fracture from the well (for a straight fracture that
/// starts at the well, the distance from the well is the distance along it). p_well follows
/// the paper's schedule (iksph::loading_schedule).
template <int Dim, class Scalar = double>
struct distance_decline_loading {
  using scalar_type = Scalar;
  using vector_type = iksph::vector_t<Scalar, Dim>;
  static constexpr bool enabled = true;

  iksph::loading_schedule<Scalar> schedule{};  ///< the pressure at the well
  vector_type well = vector_type::Zero();      ///< centre of the well, m
  Scalar reach = 1;                            ///< distance at which p reaches 0, m (> 0)

  /// Throws std::invalid_argument naming the field (called by the stepper, base/hooks.hpp).
  void validate() const {
    schedule.validate();
    if (!(reach > 0))
      throw std::invalid_argument("distance_decline_loading: 'reach' must be > 0 m");
  }
  /// The stepper calls this at the start of the run and after every drift.
  void update(std::size_t n, Scalar t) noexcept {
    if (balance_time_ < 0 && n >= schedule.balance_steps) balance_time_ = t;
    p_well_ = schedule.pressure(n, t, balance_time_ < 0 ? t : balance_time_);
  }
  /// The network pressure: the pressure at the well, Pa.
  [[nodiscard]] Scalar pressure() const noexcept { return p_well_; }
  /// The pressure of water particle j at x, Pa.
  template <class Vector>
  [[nodiscard]] Scalar pressure_at(std::size_t, const Vector& x) const {
    return p_well_ * std::max(Scalar(0), 1 - (x - well).norm() / reach);
  }
  /// State for checkpoints (base/hooks.hpp): what `update` recorded.
  template <class V>
  void fields(V& v) {
    v("balance_time", balance_time_), v("well_pressure", p_well_);
  }
  template <class V>
  void fields(V& v) const {
    v("balance_time", balance_time_), v("well_pressure", p_well_);
  }

 private:
  Scalar balance_time_ = -1, p_well_ = 0;
};

static_assert(iksph::FluidLoading<distance_decline_loading<2>>);

}  // namespace user
