// The stress-model slot: the rate of the deviatoric stress from the velocity gradient.
#pragma once

#include <concepts>

#include "iksph/base/types.hpp"

namespace iksph {

/// Rate of the deviatoric stress: in-plane tensor and, in 2D plane strain, the
/// out-of-plane component (zero in 3D). Pa/s.
template <class Scalar, int Dim>
struct deviatoric_rate {
  tensor_t<Scalar, Dim> in_plane;
  Scalar zz = 0;
};

/// A stress model advances the deviatoric stress tau.
///
/// Required expressions, for `const M m`, `tensor_t L` (velocity gradient
/// L_ab = dv_a/dx_b, 1/s), `tensor_t tau` (Pa), `S tau_zz` (Pa, 2D only):
/// - `typename M::scalar_type`, `M::dimension` (2 or 3).
/// - `m.rate(L, tau, tau_zz)` -> `deviatoric_rate<S, dimension>`: objective
///   stress rate, Pa/s. The stepper integrates tau += dt * rate.
/// - `m.shear_modulus()` -> S: G, Pa, for the P-wave speed of the time step.
template <class M>
concept StressModel = requires(const M m, const tensor_t<typename M::scalar_type, M::dimension> t,
                               typename M::scalar_type s) {
  typename M::scalar_type;
  { M::dimension } -> std::convertible_to<int>;
  { m.rate(t, t, s) } -> std::same_as<deviatoric_rate<typename M::scalar_type, M::dimension>>;
  { m.shear_modulus() } -> std::same_as<typename M::scalar_type>;
};

}  // namespace iksph
