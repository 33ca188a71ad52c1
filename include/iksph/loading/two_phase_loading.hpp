// 2P-IKSPH water loading (paper Eq. 6-9) with the paper's loading schedule (Sect. 5-6).
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <stdexcept>

#include "iksph/loading/concept.hpp"

namespace iksph {

/// The loading schedule of the paper: an in-situ stress balance of
/// `balance_steps` steps (default 3000) at p_l = 0, then p_l rises from
/// `initial_pressure` at `rate`, in Pa per step or Pa per second, and is held
/// once it reaches `max_pressure`.
template <std::floating_point Scalar = double>
struct loading_schedule {
  enum class unit { pascal_per_step, pascal_per_second };
  std::size_t balance_steps = 3000;
  Scalar rate = 100;  ///< Pa/step or Pa/s (see rate_unit), >= 0
  unit rate_unit = unit::pascal_per_step;
  Scalar initial_pressure = 0;  ///< Pa, at the end of the balance
  Scalar max_pressure = 1e12;   ///< Pa, hold from here on

  void validate() const {
    if (!(rate >= 0) || !std::isfinite(rate))
      throw std::invalid_argument("loading_schedule: 'rate' must be finite and >= 0");
    if (!(initial_pressure >= 0) || !std::isfinite(initial_pressure))
      throw std::invalid_argument(
          "loading_schedule: 'initial_pressure' must be finite and >= 0 Pa");
    if (!(max_pressure >= initial_pressure))
      throw std::invalid_argument("loading_schedule: 'max_pressure' must be >= 'initial_pressure'");
  }

  /// p_l at step n and time t; `balance_time` is the time at the end of the
  /// balance (used with Pa/s).
  [[nodiscard]] Scalar pressure(std::size_t n, Scalar t, Scalar balance_time) const noexcept {
    if (n < balance_steps) return 0;
    const Scalar ramp = rate_unit == unit::pascal_per_step
                            ? rate * Scalar(n - balance_steps)
                            : rate * std::max(Scalar(0), t - balance_time);
    return std::min(max_pressure, initial_pressure + ramp);
  }
};

/// Paper Eq. 6-9: every water particle carries the pressure p_l of the schedule (infinite
/// permeability, pressure control); how it loads its solid neighbours (the stress -p_l n n^T of
/// the paper, or the moving-ghost load) is the failed-neighbour rule's. `update` records the time
/// at the end of the balance (needed for Pa/s rates) and evaluates p_l for the step.
template <std::floating_point Scalar = double>
struct two_phase_loading {
  using scalar_type = Scalar;
  static constexpr bool enabled = true;

  loading_schedule<Scalar> schedule{};
  Scalar balance_time = -1;  ///< set when the balance ends, s

  /// p_l at step n and time t (a pure function of the schedule and the balance time).
  [[nodiscard]] Scalar pressure(std::size_t n, Scalar t) const noexcept {
    return schedule.pressure(n, t, balance_time < 0 ? t : balance_time);
  }
  void update(std::size_t n, Scalar t) noexcept {
    if (balance_time < 0 && n >= schedule.balance_steps) balance_time = t;
    p_l_ = pressure(n, t);
  }
  [[nodiscard]] Scalar pressure() const noexcept { return p_l_; }
  template <class Vector>
  [[nodiscard]] Scalar pressure_at(std::size_t, const Vector&) const noexcept {
    return p_l_;
  }
  void validate() const { schedule.validate(); }
  template <class V>
  void fields(V& v) {
    v("balance_time", balance_time), v("water_pressure", p_l_);
  }
  template <class V>
  void fields(V& v) const {
    v("balance_time", balance_time), v("water_pressure", p_l_);
  }

 private:
  Scalar p_l_ = 0;
};

static_assert(FluidLoading<two_phase_loading<double>>);

}  // namespace iksph
