// The fracture-criterion slot: when an intact particle fails, and in which mode.
#pragma once

#include <concepts>
#include <cstddef>

#include "iksph/base/neighbour_list.hpp"
#include "iksph/base/particles.hpp"
#include "iksph/base/state.hpp"

namespace iksph {

/// A fracture criterion reads the principal stresses of a particle,
/// s1 >= s2 >= s3 (Pa, TENSION POSITIVE; in 2D plane strain the three are the
/// two in-plane values and sigma_zz, sorted), and says whether it fails.
///
/// Required, for `const F f` and scalars `s1, s2, s3` of `F::scalar_type`:
/// - `F::enabled` (constexpr bool): false for `no_fracture` (compiled out).
/// - `f.evaluate(s1, s2, s3)` -> failure_mode: none, tensile or shear.
///
/// Write your own (e.g. Drucker-Prager, Hoek-Brown): see
/// examples/custom_criterion/ (its README.md lists what the stepper passes and expects; the type
/// must also be default constructible, as stepper<Config>::policies default-initialises the slot).
template <class F>
concept FractureCriterion = requires(const F f, typename F::scalar_type s) {
  typename F::scalar_type;
  { F::enabled } -> std::convertible_to<bool>;
  { f.evaluate(s, s, s) } -> std::same_as<failure_mode>;
};

/// What a field criterion may read at a failure check: the particles (stresses, states,
/// positions; indices below `ps.n_real` are real), the neighbour list (rows of real particles;
/// it holds every particle within `support` plus the search skin), the kernel support radius
/// and the lattice spacing (both in m).
template <int Dim, class Scalar>
struct criterion_view {
  const particle_set<Dim, Scalar>& ps;
  const neighbour_list& nl;
  Scalar support;
  Scalar spacing;
};

/// Optional, for a criterion that reads more than one particle's own principal stresses (a
/// stress averaged over a material length, a stress extrapolated to a free surface): it is a
/// FractureCriterion that also has
/// - `f.prepare(view)`: called once per failure check, before any particle is evaluated, on the
///   non-const criterion (it may fill caches); serial;
/// - `f.evaluate_particle(view, i)` -> failure_mode, const and thread safe: the verdict for the
///   intact real particle i (called in parallel).
/// The stepper then calls these instead of `evaluate(s1, s2, s3)` on the particle's own stress.
template <class F, int Dim>
concept FieldCriterion = FractureCriterion<F> &&
    requires(F f, const F cf, const criterion_view<Dim, typename F::scalar_type>& v,
             std::size_t i) {
  f.prepare(v);
  { cf.evaluate_particle(v, i) } -> std::same_as<failure_mode>;
};

/// No fracture (empty; particles never fail, state arrays are not read).
template <std::floating_point Scalar = double>
struct no_fracture {
  using scalar_type = Scalar;
  static constexpr bool enabled = false;
  [[nodiscard]] constexpr failure_mode evaluate(Scalar, Scalar, Scalar) const noexcept {
    return failure_mode::none;
  }
};

static_assert(FractureCriterion<no_fracture<double>>);

}  // namespace iksph
