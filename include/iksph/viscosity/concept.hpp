// The artificial-viscosity slot: the pair term Pi_ij of the momentum equation.
#pragma once

#include <concepts>

#include "iksph/base/hooks.hpp"
#include "iksph/base/pair_term.hpp"

namespace iksph {

/// An artificial viscosity adds -Pi_ij I to sigma_i/rho_i^2 + sigma_j/rho_j^2.
///
/// Required expressions, for `const A a` and scalars of `A::scalar_type`:
/// - `A::enabled` (constexpr bool): false for `no_viscosity`; the stepper then
///   compiles the term out.
/// - `a.pi(vr, r2, h, c, rho_bar)` -> S: Pi_ij in m^2/s^2 / (kg/m^3) units of
///   sigma/rho^2 (i.e. Pa m^6/kg^2), where vr = (v_i - v_j).(x_i - x_j)
///   (m^2/s), r2 = |x_i - x_j|^2 (m^2), h the smoothing length (m), c the
///   sound speed (m/s) and rho_bar = (rho_i + rho_j)/2 (kg/m^3). Must return 0
///   for separating pairs (vr >= 0) so that it only dissipates.
template <class A>
concept ArtificialViscosity = requires(const A a, typename A::scalar_type s) {
  typename A::scalar_type;
  { A::enabled } -> std::convertible_to<bool>;
  { a.pi(s, s, s, s, s) } -> std::same_as<typename A::scalar_type>;
};

/// The pair term (base/pair_term.hpp) of an artificial viscosity model V: force -Pi_ij grad W,
/// heating m_j Pi_ij v_ij . grad W, with the h and wave speed of the stepper. The stepper builds it
/// from Config::viscosity; the clean-row sweep evaluates the same Pi through `viscous_pi`.
/// Optional member of V: `validate()` (base/hooks.hpp).
template <ArtificialViscosity V>
struct viscosity_term {
  using scalar_type = typename V::scalar_type;
  static constexpr bool enabled = V::enabled;

  explicit viscosity_term(const V& model) : model_(model) {}
  template <class Kernel>
  void setup(const term_setup<Kernel, scalar_type>& s) {
    h_ = s.h;
    c_ = s.wave_speed;
  }
  void validate() const { validate_policy(model_); }

  [[nodiscard]] scalar_type viscous_pi(scalar_type vr, scalar_type r2,
                                       scalar_type rho_bar) const noexcept {
    return model_.pi(vr, r2, h_, c_, rho_bar);
  }
  template <class Pair, class Vector>
  void force(const Pair& p, Vector& f, scalar_type& heat) const {
    const Vector vij = p.ps.v[p.i] - p.ps.v[p.j];
    const scalar_type pi =
        model_.pi(vij.dot(p.dx), p.r2, h_, c_, scalar_type(0.5) * (p.ps.rho[p.i] + p.ps.rho[p.j]));
    f -= pi * p.gw;
    heat += p.ps.mass[p.j] * pi * vij.dot(p.gw);
  }
  [[nodiscard]] const V& model() const noexcept { return model_; }

 private:
  V model_;
  scalar_type h_ = 0, c_ = 0;
};

}  // namespace iksph
