// The hourglass-control slot: a pair force against zero-energy (zig-zag) modes.
#pragma once

#include <concepts>
#include <vector>

#include "iksph/base/hooks.hpp"
#include "iksph/base/pair_term.hpp"
#include "iksph/base/types.hpp"

namespace iksph {

/// Hourglass control after Ganzenmueller, CMAME 286 (2015) 87: every pair
/// i-j of real particles is pulled towards the separation predicted by the
/// mean deformation gradient, x_ij -> F_bar X_ij (X the reference
/// separation, F integrated per particle by dF/dt = L F). The force on i is
///   a_i += -k sum_j V_j W(r_ij) / (rho_i r_ij^2) (F_bar X_ij - x_ij),
/// antisymmetric in i-j (momentum exact) and zero for any homogeneous
/// deformation (so it does not stiffen smooth fields beyond O(dx^2)).
///
/// Required, for `const H hg` and Young's modulus `E` (Pa, from the EOS's K
/// and the stress model's G): `H::enabled` (constexpr bool; false compiles
/// the term and the per-particle F out) and `hg.stiffness(E)` -> S, k in Pa.
template <class H>
concept HourglassControl = requires(const H hg, typename H::scalar_type e) {
  typename H::scalar_type;
  { H::enabled } -> std::convertible_to<bool>;
  { hg.stiffness(e) } -> std::same_as<typename H::scalar_type>;
};

/// No hourglass control (empty; compiled out).
template <std::floating_point Scalar = double>
struct no_hourglass_control {
  using scalar_type = Scalar;
  static constexpr bool enabled = false;
  [[nodiscard]] constexpr Scalar stiffness(Scalar) const noexcept { return 0; }
};

static_assert(HourglassControl<no_hourglass_control<double>>);

/// The pair term (base/pair_term.hpp) of an hourglass-control model H: it owns the deformation
/// gradient F_i of every real particle (F = I at the start, dF/dt = L F after each velocity
/// gradient) and adds -k V_j W(r) / (rho_i r^2) (F_bar X_ij - x_ij) / m_j for pairs of real
/// particles, with k = H::stiffness(E), E = 9 K G / (3 K + G). The stepper builds it from
/// Config::hourglass. F comes from the velocity gradient: use it with a gradient correction
/// (docs/status.md, open problem 3).
template <HourglassControl H, class Kernel, int Dim>
struct hourglass_term {
  using scalar_type = typename H::scalar_type;
  using tensor_type = tensor_t<scalar_type, Dim>;
  using vector_type = vector_t<scalar_type, Dim>;
  static constexpr bool enabled = H::enabled;

  hourglass_term(const H& model, const Kernel& kernel) : model_(model), kernel_(kernel) {}
  void setup(const term_setup<Kernel, scalar_type>& s) {
    const scalar_type k = s.bulk_modulus, g = s.shear_modulus;
    k_ = model_.stiffness(9 * k * g / (3 * k + g));
    f_.assign(s.n_real, tensor_type::Identity());
  }
  void advance(std::size_t i, const tensor_type& l, scalar_type dt) { f_[i] += dt * l * f_[i]; }
  void validate() const { validate_policy(model_); }
  template <class Pair>
  void force(const Pair& p, vector_type& f, scalar_type&) const {
    if (!p.j_real) return;
    const vector_type err =
        scalar_type(0.5) * (f_[p.i] + f_[p.j]) * (p.ps.x0[p.j] - p.ps.x0[p.i]) + p.dx;
    // m_j * k W e / (rho_i rho_j r^2) = k V_j W e / (rho_i r^2)
    f -= k_ * kernel_.value(p.r) / (p.ps.rho[p.i] * p.ps.rho[p.j] * p.r2) * err;
  }
  template <class V>
  void fields(V& v) {
    v("deformation_gradient", f_);
  }
  template <class V>
  void fields(V& v) const {
    v("deformation_gradient", f_);
  }
  /// F of real particle i.
  [[nodiscard]] const tensor_type& deformation_gradient(std::size_t i) const { return f_[i]; }

 private:
  H model_;
  Kernel kernel_;
  std::vector<tensor_type> f_;
  scalar_type k_ = 0;
};

}  // namespace iksph
