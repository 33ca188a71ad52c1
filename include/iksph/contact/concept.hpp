// The contact slot (Config::contact, optional): what a failed particle carries. Without it (the
// paper, `no_contact`) a failed particle is stress free and frozen, and enters its neighbours'
// sums as a ghost of the failed-neighbour rule (interaction/pair_rule.hpp). With a contact model
// a failed particle keeps its mass, moves, and carries a degraded law on its effective stress;
// it is then an ordinary neighbour of every particle.
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>

#include "iksph/base/state.hpp"
#include "iksph/base/types.hpp"

namespace iksph {

/// A contact model for failed particles (`Config::contact`).
///
/// Required, for `C c`, `const C cc`, an index `i`, `n` particles, an in-plane stress tensor
/// `s`, a scalar `zz` (sigma_zz of plane strain, 0 in 3D), a failure_mode `m` and a pressure `p`:
/// - `C::enabled` (constexpr bool): false for `no_contact` (failed particles are frozen ghosts);
/// - `c.setup(n)`: sizes the per-particle state for `n` real particles (called by the stepper's
///   constructor; keeps what was set before when the size matches);
/// - `c.on_failure(i, s, zz, m)`: particle i has just failed in mode m at the (total) stress s;
///   the model records the plane it failed on;
/// - `cc.plane_check(i, s, zz, p)` -> failure_mode: for an intact particle, whether a weak plane
///   it carries fails at effective stress s + p I (p: the pore pressure acting on the plane);
///   `cc.has_plane(i)` -> bool says whether it carries one;
/// - `cc.return_map(i, s, zz, p)` -> bool: projects the total stress (s, zz) of failed particle i,
///   with pore pressure p, onto the degraded law (in place); true when it changed them.
/// - open and closed: `cc.opens(i, s, zz, p)` -> bool: a closed failed particle at trial stress
///   (s, zz) with pore pressure p opens (its crack faces separate); `cc.is_open(i)` -> bool;
///   `c.set_open(i, open)` records a transition; `cc.can_close(i)` -> bool: whether an open one
///   may close (the stepper closes it when its two face partners are back to their separation
///   at opening). An open failed particle is today's failed particle: stress free, frozen, a
///   ghost of the failed-neighbour rule (the water load of a water particle); a closed one
///   carries the contact law and moves; `cc.normal(i)` -> vector: its crack normal.
/// Optional (base/hooks.hpp): `validate()`, `fields(v)`.
template <class C>
concept ContactModel = requires(C c, const C cc, std::size_t i,
                                tensor_t<typename C::scalar_type, C::dimension>& s,
                                typename C::scalar_type& zz, failure_mode m,
                                typename C::scalar_type p) {
  typename C::scalar_type;
  { C::dimension } -> std::convertible_to<int>;
  { C::enabled } -> std::convertible_to<bool>;
  c.setup(i);
  c.on_failure(i, s, zz, m);
  { cc.has_plane(i) } -> std::convertible_to<bool>;
  { cc.plane_check(i, s, zz, p) } -> std::same_as<failure_mode>;
  { cc.return_map(i, s, zz, p) } -> std::convertible_to<bool>;
  { cc.opens(i, s, zz, p) } -> std::convertible_to<bool>;
  { cc.is_open(i) } -> std::convertible_to<bool>;
  c.set_open(i, true);
  { cc.can_close(i) } -> std::convertible_to<bool>;
  { cc.normal(i) } -> std::convertible_to<vector_t<typename C::scalar_type, C::dimension>>;
};

/// No contact (the paper): failed particles are stress free and frozen (empty, compiled out).
template <int Dim = 2, std::floating_point Scalar = double>
struct no_contact {
  using scalar_type = Scalar;
  static constexpr int dimension = Dim;
  static constexpr bool enabled = false;
  constexpr void setup(std::size_t) noexcept {}
  template <class T>
  constexpr void on_failure(std::size_t, const T&, Scalar, failure_mode) noexcept {}
  [[nodiscard]] constexpr bool has_plane(std::size_t) const noexcept { return false; }
  template <class T>
  [[nodiscard]] constexpr failure_mode plane_check(std::size_t, const T&, Scalar,
                                                   Scalar) const noexcept {
    return failure_mode::none;
  }
  template <class T>
  constexpr bool return_map(std::size_t, T&, Scalar&, Scalar) const noexcept {
    return false;
  }
  template <class T>
  [[nodiscard]] constexpr bool opens(std::size_t, const T&, Scalar, Scalar) const noexcept {
    return true;
  }
  [[nodiscard]] constexpr bool is_open(std::size_t) const noexcept { return true; }
  constexpr void set_open(std::size_t, bool) noexcept {}
  [[nodiscard]] constexpr bool can_close(std::size_t) const noexcept { return false; }
  [[nodiscard]] vector_t<Scalar, Dim> normal(std::size_t) const {
    return vector_t<Scalar, Dim>::Zero();
  }
};

static_assert(ContactModel<no_contact<2, double>>);

/// Config::contact when the Config names one, else no_contact.
template <class C>
struct contact_of {
  using type = no_contact<C::dimension, typename C::scalar_type>;
};
template <class C>
  requires requires { typename C::contact; }
struct contact_of<C> {
  using type = typename C::contact;
};
template <class C>
using contact_t = typename contact_of<C>::type;

}  // namespace iksph
