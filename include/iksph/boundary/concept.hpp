// The boundary slot: what sets the motion and stress of the boundary particles.
#pragma once

#include <concepts>
#include <cstddef>
#include <vector>

#include "iksph/base/types.hpp"

namespace iksph {

/// A boundary policy owns the boundary particles `[n_real, size())` of a
/// particle_set and sets their position, velocity, density and stress.
///
/// Required, for `B b`, a particle_set `ps`, the velocity gradients `l` of
/// the real particles (indexable by particle, 1/s), time `t` (s) and step
/// number `n`:
/// - `B::enabled` (constexpr bool): false for `no_boundary` (compiled out).
/// - `b.apply(ps, l, t, n)`: called after every drift and kick (and once at
///   the start); sets the velocity, density and stress of the boundary
///   particles for time t / step n. The stepper moves every particle,
///   boundary ones included, by x += dt v.
template <class B, class Particles>
concept Boundary =
    requires(B b, Particles& ps,
             const std::vector<tensor_t<typename Particles::scalar_type, Particles::dimension>>& l,
             typename Particles::scalar_type t, std::size_t n) {
  { B::enabled } -> std::convertible_to<bool>;
  b.apply(ps, l, t, n);
};

/// No boundary particles (empty; compiled out). Surfaces are then free
/// (traction free in the SPH sense); velocity constraints still apply.
struct no_boundary {
  static constexpr bool enabled = false;
  template <class Particles, class Gradients, class Scalar>
  void apply(Particles&, const Gradients&, Scalar, std::size_t) const noexcept {}
};

}  // namespace iksph
