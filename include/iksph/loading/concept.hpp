// The fluid-loading slot: how water particles load their solid neighbours, and at what pressure.
#pragma once

#include <concepts>
#include <cstddef>

namespace iksph {

/// Fluid loading of the 2P-IKSPH kind: water particles act on each solid
/// neighbour with a pair stress built from the water pressure p_l.
///
/// Required, for `const L l`, step number `n` and time `t` (s):
/// - `L::enabled` (constexpr bool): false for `no_fluid_loading`.
/// - `l.pressure(n, t)` -> S: water pressure p_l, Pa, compression positive
///   magnitude (the pair stress is -p_l n n^T, tension positive).
template <class L>
concept FluidLoading = requires(const L l, std::size_t n, typename L::scalar_type t) {
  typename L::scalar_type;
  { L::enabled } -> std::convertible_to<bool>;
  { l.pressure(n, t) } -> std::same_as<typename L::scalar_type>;
};

/// No water pressure (empty). Water particles, if any, act as dry ones.
template <std::floating_point Scalar = double>
struct no_fluid_loading {
  using scalar_type = Scalar;
  static constexpr bool enabled = false;
  [[nodiscard]] constexpr Scalar pressure(std::size_t, Scalar) const noexcept { return 0; }
};

static_assert(FluidLoading<no_fluid_loading<double>>);

}  // namespace iksph
