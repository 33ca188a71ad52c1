// The app's fracture criterion: a criterion of the table judged at the particle (the paper), on
// the stress averaged over l_c ([method] criterion_length, fracture/regularised.hpp), or on the
// stress extrapolated to the wall a particle faces ([method] criterion_at = "wall",
// fracture/surface_extrapolated.hpp). Both choices are made at run time, so one compiled
// configuration serves all three; with l_c = 0 and criterion_at = "particle" the verdicts are
// the inner criterion's, bit for bit.
#pragma once

#include <cstddef>
#include <utility>

#include "iksph/base/hooks.hpp"
#include "iksph/base/state.hpp"
#include "iksph/fracture/concept.hpp"
#include "iksph/fracture/regularised.hpp"
#include "iksph/fracture/surface_extrapolated.hpp"

namespace iksph_app {

template <class Inner>
struct app_criterion {
  using scalar_type = typename Inner::scalar_type;
  static constexpr bool enabled = Inner::enabled;

  app_criterion() = default;
  /// `inner` averaged over `length` (m; 0 = local), or judged at the wall (`at_wall`; then
  /// `length` must be 0: read_scene refuses the combination).
  app_criterion(Inner inner, scalar_type length, bool at_wall)
      : averaged_(inner, length), wall_(std::move(inner)), at_wall_(at_wall) {}

  void validate() const { averaged_.validate(); }

  [[nodiscard]] iksph::failure_mode evaluate(scalar_type s1, scalar_type s2, scalar_type s3) const {
    return averaged_.evaluate(s1, s2, s3);
  }
  template <int Dim>
  void prepare(const iksph::criterion_view<Dim, scalar_type>& v) {
    if (!at_wall_) averaged_.prepare(v);
  }
  template <int Dim>
  [[nodiscard]] iksph::failure_mode evaluate_particle(
      const iksph::criterion_view<Dim, scalar_type>& v, std::size_t i) const {
    return at_wall_ ? wall_.evaluate_particle(v, i) : averaged_.evaluate_particle(v, i);
  }

 private:
  iksph::regularised<Inner> averaged_{};
  iksph::surface_extrapolated<Inner> wall_{};
  bool at_wall_ = false;
};

}  // namespace iksph_app
