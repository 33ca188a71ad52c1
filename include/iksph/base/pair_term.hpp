// The pair-term protocol: a term of the momentum sum (viscosity, artificial stress, hourglass
// control, or a user's own) that the stepper folds over in its general row loop.
#pragma once

#include <concepts>
#include <cstddef>
#include <tuple>

#include "iksph/base/hooks.hpp"
#include "iksph/base/particles.hpp"
#include "iksph/base/types.hpp"

namespace iksph {

/// What a pair term is told once, when the stepper is built.
template <class Kernel, class Scalar>
struct term_setup {
  const Kernel& kernel;  ///< the Config's kernel (value(r), gradient_over_r(r), support())
  Scalar h;              ///< smoothing length, m
  Scalar wave_speed;     ///< P-wave speed sqrt((K + 4G/3) / rho0), m/s
  Scalar bulk_modulus;   ///< K of the EOS, Pa
  Scalar shear_modulus;  ///< G of the stress model, Pa
  std::size_t n_all;     ///< particles, boundary ones included
  std::size_t n_real;    ///< integrated particles [0, n_real)
};

/// One pair i-j of the momentum sum of an intact real particle i, as the general row loop sees
/// it: j is intact (or a boundary particle) and the pair is not cut. Failed neighbours and cut
/// pairs are the failed-neighbour rule's (interaction/pair_rule.hpp) and never reach a term.
template <int Dim, class Scalar>
struct momentum_pair {
  using vector_type = vector_t<Scalar, Dim>;
  using tensor_type = tensor_t<Scalar, Dim>;
  const particle_set<Dim, Scalar>& ps;  ///< every field of i and j (x, v, rho, mass, x0, ...)
  std::size_t i, j;
  bool j_real;            ///< j < n_real (false: a boundary particle)
  const vector_type& dx;  ///< x_i - x_j, m
  Scalar r2, r;           ///< |dx|^2 and |dx|
  const vector_type& gw;  ///< grad_i W_ij (uncorrected), 1/m^(Dim+1)
  const tensor_type& si;  ///< i's stress as the momentum form stores it (sigma B / rho^2)
  const tensor_type& sj;  ///< j's likewise
  const tensor_type& bi;  ///< B_i (identity without correction or moving ghosts)
  Scalar vol_j;           ///< m_j / rho_j, m^Dim
};

/// A pair term adds to the momentum sum dv_i/dt = sum_j m_j (...) of every intact real particle
/// i, in the general row loop, in the order the terms are listed (core/stepper.hpp):
///   t = (the momentum form's pair stress) + sum_terms stress(pair);   f = t grad W;
///   for each term: force(pair, f, heat);                              a_i += m_j f.
///
/// Required, for `T t`, `const T ct` and a `momentum_pair p`:
/// - `T::enabled` (constexpr bool): false filters the term out at compile time (it costs
///   nothing and owns no storage in the stepper).
/// - `t.setup(const term_setup<K, S>&)`: once, when the stepper is built (allocate owned
///   per-particle fields, keep h, c, moduli; throw std::invalid_argument naming a bad field).
/// - at least one of:
///   - `ct.stress(p)` -> tensor_t: added to the pair stress before its product with grad W
///     (a stress-like term: units of sigma/rho^2, e.g. the artificial stress f^n (R_i + R_j));
///   - `ct.force(p, f, heat)`: adds to f (per unit m_j, m/s^2 per kg) and to `heat` the pair's
///     viscous heating sum so that de_i/dt gets heat / 2 (only read when the EOS uses energy).
/// Optional (declared here, called only when present):
/// - `t.prepare(i, sigma, rho)`: per particle (boundary ones too) whenever the stresses changed,
///   before the momentum pass (e.g. R_i from sigma_i);
/// - `t.advance(i, L, dt)`: per intact real particle, after its velocity gradient L (1/s) is
///   known, over dt (e.g. dF/dt = L F);
/// - `ct.viscous_pi(vr, r2, rho_bar)` -> S: the term is a scalar artificial viscosity, force
///   -Pi_ij grad W, heating m_j Pi_ij v_ij . grad W; the clean-row sweep then evaluates it inline
///   (vr = v_ij . x_ij, r2 = |x_ij|^2, rho_bar = (rho_i + rho_j) / 2);
/// - `ct.active()` -> bool (base/hooks.hpp): false at run time lets clean rows keep their sweep;
/// - `fields(v)` (base/hooks.hpp): owned state for checkpoints; `validate()`.
template <class T>
concept PairTerm = requires {
  { T::enabled } -> std::convertible_to<bool>;
};

/// Whether term T has each optional hook, for pair type P.
template <class T, class P>
concept HasPairStress = requires(const T t, const P& p) {
  t.stress(p);
};
template <class T, class P, class V, class S>
concept HasPairForce = requires(const T t, const P& p, V& f, S& heat) {
  t.force(p, f, heat);
};
template <class T, class S, class Tensor>
concept HasPrepare = requires(T t, std::size_t i, const Tensor& sigma, S rho) {
  t.prepare(i, sigma, rho);
};
template <class T, class S, class Tensor>
concept HasAdvance = requires(T t, std::size_t i, const Tensor& l, S dt) {
  t.advance(i, l, dt);
};
template <class T, class S>
concept ViscousTerm = requires(const T t, S s) {
  { t.viscous_pi(s, s, s) } -> std::convertible_to<S>;
};

/// The terms of a tuple whose `enabled` is true, as a tuple of references (disabled ones are
/// filtered out at compile time).
template <class... T>
[[nodiscard]] auto enabled_terms(T&... t) {
  const auto one = [](auto& term) {
    if constexpr (std::remove_reference_t<decltype(term)>::enabled)
      return std::tuple<decltype(term)>(term);
    else
      return std::tuple<>();
  };
  return std::tuple_cat(one(t)...);
}

}  // namespace iksph
