// The fluid-loading slot: what pressure a water particle carries (the schedule of the paper, later
// a flow model). Who becomes water is the discrimination slot (loading/discrimination.hpp); how the
// water acts on a wall is the failed-neighbour rule's (interaction/pair_rule.hpp).
#pragma once

#include <concepts>
#include <cstddef>

#include "iksph/base/types.hpp"

namespace iksph {

/// A fluid-loading model gives the pressure of the water particles.
///
/// Required, for `L l`, `const L cl`, step number `n`, time `t` (s), a water particle's index `j`
/// and its position `x` (m):
/// - `L::enabled` (constexpr bool): false for `no_fluid_loading` (water acts as dry).
/// - `l.update(n, t)`: once at the start of the run (n = 0) and after every drift (n = the step
///   being taken, t its time): the model advances its own state (a schedule records when the
///   in-situ balance ended; a flow model would move fluid here).
/// - `cl.pressure()` -> S: the network pressure p_l of the current step, Pa (compression
///   positive magnitude): logged with the events and returned by `stepper::water_pressure()`;
///   also the pressure across a pair cut by a water-filled crack.
/// - `cl.pressure_at(j, x)` -> S: the pressure of water particle j at x, Pa; the load a water
///   neighbour exerts on a solid particle through the failed-neighbour rule.
/// Optional (base/hooks.hpp): `validate()`, `fields(v)` (state for checkpoints).
/// A user-written model: examples/user_policies.cpp (pressure falling with distance from the
/// well), docs/writing-a-policy.md.
template <class L>
concept FluidLoading = requires(L l, const L cl, std::size_t n, typename L::scalar_type t,
                                const vector_t<typename L::scalar_type, 2>& x) {
  typename L::scalar_type;
  { L::enabled } -> std::convertible_to<bool>;
  l.update(n, t);
  { cl.pressure() } -> std::same_as<typename L::scalar_type>;
  { cl.pressure_at(n, x) } -> std::convertible_to<typename L::scalar_type>;
};

/// No water pressure (empty). Water particles, if any, act as dry ones.
template <std::floating_point Scalar = double>
struct no_fluid_loading {
  using scalar_type = Scalar;
  static constexpr bool enabled = false;
  constexpr void update(std::size_t, Scalar) noexcept {}
  [[nodiscard]] constexpr Scalar pressure() const noexcept { return 0; }
  template <class Vector>
  [[nodiscard]] constexpr Scalar pressure_at(std::size_t, const Vector&) const noexcept {
    return 0;
  }
};

static_assert(FluidLoading<no_fluid_loading<double>>);

}  // namespace iksph
