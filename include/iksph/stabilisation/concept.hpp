// The artificial-stress slot: tensile-instability control added to the momentum pair term.
#pragma once

#include <concepts>
#include <stdexcept>
#include <vector>

#include "iksph/base/hooks.hpp"
#include "iksph/base/pair_term.hpp"
#include "iksph/base/types.hpp"

namespace iksph {

/// An artificial stress adds f_ij^n (R_i + R_j) to sigma_i/rho_i^2 + sigma_j/rho_j^2
/// (Monaghan 2000; Gray, Monaghan & Swift 2001).
///
/// Required expressions, for `const A a`, `tensor_t sigma` (Pa, tension
/// positive) and scalars of `A::scalar_type`:
/// - `A::enabled` (constexpr bool): false compiles the term out.
/// - `a.particle_term(sigma, rho)` -> tensor_t: R_i, units of sigma/rho^2.
/// - `a.pair_factor(w_ratio)` -> S: f^n, where w_ratio = W(r_ij)/W(dx) >= 0.
/// - `a.spacing(h)` -> S: the reference particle spacing dx of W(dx), m, given
///   the smoothing length h (m).
///
/// Optional (base/hooks.hpp): `a.active()` -> bool. A policy that can be switched off at run time
/// (the app's) returns false then, and the stepper's intact rows keep the sweep without the term.
template <class A>
concept ArtificialStress = requires(const A a,
                                    const tensor_t<typename A::scalar_type, A::dimension> t,
                                    typename A::scalar_type s) {
  typename A::scalar_type;
  { A::dimension } -> std::convertible_to<int>;
  { A::enabled } -> std::convertible_to<bool>;
  { a.particle_term(t, s) } -> std::same_as<tensor_t<typename A::scalar_type, A::dimension>>;
  { a.pair_factor(s) } -> std::same_as<typename A::scalar_type>;
  { a.spacing(s) } -> std::same_as<typename A::scalar_type>;
};

/// No artificial stress (empty; compiled out).
template <int Dim, std::floating_point Scalar = double>
struct no_artificial_stress {
  using scalar_type = Scalar;
  static constexpr int dimension = Dim;
  static constexpr bool enabled = false;
  [[nodiscard]] tensor_t<Scalar, Dim> particle_term(const tensor_t<Scalar, Dim>&, Scalar) const {
    return tensor_t<Scalar, Dim>::Zero();
  }
  [[nodiscard]] constexpr Scalar pair_factor(Scalar) const noexcept { return 0; }
  [[nodiscard]] constexpr Scalar spacing(Scalar h) const noexcept { return h; }
};

/// The pair term (base/pair_term.hpp) of an artificial-stress model A: it owns R_i per particle
/// (prepared from sigma_i, rho_i whenever the stresses change) and adds f^n (R_i + R_j),
/// f = W(r) / W(dx), to the pair stress. The stepper builds it from Config::artificial_stress.
template <ArtificialStress A, class Kernel>
struct artificial_stress_term {
  using scalar_type = typename A::scalar_type;
  using tensor_type = tensor_t<scalar_type, A::dimension>;
  static constexpr bool enabled = A::enabled;

  artificial_stress_term(const A& model, const Kernel& kernel) : model_(model), kernel_(kernel) {}
  void setup(const term_setup<Kernel, scalar_type>& s) {
    const scalar_type w_dx = kernel_.value(model_.spacing(s.h));
    if (!(w_dx > 0))
      throw std::invalid_argument(
          "stepper: 'artificial_stress.spacing(h)' must lie inside the kernel support");
    inv_w_dx_ = 1 / w_dx;
    r_.assign(s.n_all, tensor_type::Zero());
  }
  void prepare(std::size_t i, const tensor_type& sigma, scalar_type rho) {
    r_[i] = model_.particle_term(sigma, rho);
  }
  template <class Pair>
  [[nodiscard]] tensor_type stress(const Pair& p) const {
    return model_.pair_factor(kernel_.value(p.r) * inv_w_dx_) * (r_[p.i] + r_[p.j]);
  }
  [[nodiscard]] bool active() const { return policy_active(model_); }
  void validate() const { validate_policy(model_); }
  template <class V>
  void fields(V& v) {
    v("artificial_stress", r_);
  }
  template <class V>
  void fields(V& v) const {
    v("artificial_stress", r_);
  }
  [[nodiscard]] const A& model() const noexcept { return model_; }

 private:
  A model_;
  Kernel kernel_;
  std::vector<tensor_type> r_;  // R_i, units of sigma / rho^2
  scalar_type inv_w_dx_ = 0;
};

static_assert(ArtificialStress<no_artificial_stress<2>>);
static_assert(ArtificialStress<no_artificial_stress<3>>);

}  // namespace iksph
