// The kernel-gradient-correction slot: renormalised gradients for the velocity gradient.
#pragma once

#include <concepts>

#include "iksph/base/types.hpp"

namespace iksph {

/// A kernel gradient correction turns the moment matrix
///   M_i = sum_j V_j grad_i W_ij (x) (x_j - x_i)   (dimensionless; = I in a full support)
/// into the matrix B_i that multiplies grad W in the velocity gradient:
/// L_i = sum_j V_j (v_j - v_i) (x) (B_i grad_i W_ij). Exact for linear fields
/// when B = M^-1 (Randles & Libersky 1996; Bonet & Lok 1999).
///
/// Required: `C::enabled` (constexpr bool; false compiles the moment sums
/// out), `c.correction_matrix(M)` -> tensor_t: B_i.
template <class C>
concept GradientCorrection = requires(const C c,
                                      const tensor_t<typename C::scalar_type, C::dimension> m) {
  typename C::scalar_type;
  { C::dimension } -> std::convertible_to<int>;
  { C::enabled } -> std::convertible_to<bool>;
  { c.correction_matrix(m) } -> std::same_as<tensor_t<typename C::scalar_type, C::dimension>>;
};

/// No correction: B = I (empty; compiled out).
template <int Dim, std::floating_point Scalar = double>
struct no_correction {
  using scalar_type = Scalar;
  static constexpr int dimension = Dim;
  static constexpr bool enabled = false;
  [[nodiscard]] tensor_t<Scalar, Dim> correction_matrix(const tensor_t<Scalar, Dim>&) const {
    return tensor_t<Scalar, Dim>::Identity();
  }
};

static_assert(GradientCorrection<no_correction<2>>);

}  // namespace iksph
