// The discrimination slot (Config::discrimination): which damaged particles become water.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "iksph/base/neighbour_list.hpp"
#include "iksph/base/particles.hpp"
#include "iksph/base/state.hpp"
#include "iksph/base/types.hpp"

namespace iksph {

/// What a discrimination model is given: the particles (states as they are now: each `wet(j)`
/// is visible at once), the neighbour list, the discrimination radius (m; stepper_options::
/// discrimination_factor times the spacing) and the damaged particles to start from.
template <int Dim, class Scalar>
struct discrimination_view {
  const particle_set<Dim, Scalar>& ps;
  const neighbour_list& nl;
  Scalar radius;
  std::span<const index_type> seeds;  ///< newly failed particles
  bool all;                           ///< look at every damaged particle instead (the start)
};

/// A discrimination model decides which damaged particles become water.
///
/// Required, for `D d` and a `discrimination_view v`: `D::enabled` (constexpr bool) and
/// `d.flood(v, wet)`, which calls `wet(j)` (j an index_type) for each damaged particle that
/// becomes water, in a deterministic order; `wet` sets j's state to water at once and logs the
/// event. Optional (base/hooks.hpp): `validate()`, `fields(v)`.
template <class D>
concept Discrimination = requires {
  { D::enabled } -> std::convertible_to<bool>;
};

/// The paper's rule (Sect. 4.2): a damaged particle within the radius of a water particle
/// becomes water, repeated until nothing changes (a flood along connected damage): infinite
/// permeability, so a crack that touches water fills in the same step.
struct flood_discrimination {
  static constexpr bool enabled = true;

  template <int Dim, class Scalar, class Wet>
  void flood(const discrimination_view<Dim, Scalar>& v, Wet&& wet) const {
    const auto& ps = v.ps;
    const auto& nl = v.nl;
    const auto water = static_cast<std::uint8_t>(particle_state::water);
    const auto damaged = static_cast<std::uint8_t>(particle_state::damaged);
    const Scalar r2 = v.radius * v.radius;
    std::vector<index_type> queue;  // allocates only when something becomes water
    const auto touches_water = [&](index_type i) {
      for (const index_type j : nl(i))
        if (j < ps.n_real && ps.state[j] == water && (ps.x[j] - ps.x[i]).squaredNorm() < r2)
          return true;
      return false;
    };
    const auto take = [&](index_type i) {
      wet(i);
      queue.push_back(i);
    };
    if (v.all) {
      for (std::size_t i = 0; i < ps.n_real; ++i)
        if (ps.state[i] == damaged && touches_water(static_cast<index_type>(i)))
          take(static_cast<index_type>(i));
    } else {
      for (const index_type i : v.seeds)
        if (ps.state[i] == damaged && touches_water(i)) take(i);
    }
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const index_type w = queue[q];
      for (const index_type j : nl(w))
        if (j < ps.n_real && ps.state[j] == damaged && (ps.x[j] - ps.x[w]).squaredNorm() < r2)
          take(j);
    }
  }
};

/// No damaged particle ever becomes water (a dry fracture model); water particles marked at
/// set-up stay water.
struct no_discrimination {
  static constexpr bool enabled = false;
  template <int Dim, class Scalar, class Wet>
  void flood(const discrimination_view<Dim, Scalar>&, Wet&&) const noexcept {}
};

static_assert(Discrimination<flood_discrimination> && Discrimination<no_discrimination>);

/// Config::discrimination when the Config names one, else flood_discrimination (the paper's).
template <class C>
struct discrimination_of {
  using type = flood_discrimination;
};
template <class C>
  requires requires { typename C::discrimination; }
struct discrimination_of<C> {
  using type = typename C::discrimination;
};
template <class C>
using discrimination_t = typename discrimination_of<C>::type;

}  // namespace iksph
