// surface_extrapolated<Inner> (fracture/surface_extrapolated.hpp): a wall particle is judged on
// the stress extrapolated half a spacing to the wall it faces; exact for a linear field; no
// change off the wall or at depth 0; bad depth refused.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include <catch2/catch.hpp>

#include "iksph/base/neighbour_list.hpp"
#include "iksph/base/particles.hpp"
#include "iksph/base/state.hpp"
#include "iksph/fracture/concept.hpp"
#include "iksph/fracture/mohr_coulomb.hpp"
#include "iksph/fracture/surface_extrapolated.hpp"
#include "iksph/search/cell_list.hpp"

#include "support/throws.hpp"

namespace {

using vec = iksph::vector_t<double, 2>;
using crit = iksph::surface_extrapolated<iksph::rankine<>>;
static_assert(iksph::FieldCriterion<crit, 2>);
static_assert(iksph::FieldCriterion<iksph::surface_extrapolated<iksph::mohr_coulomb<>>, 2>);

/// A 12 x 12 lattice (dx = 1 cm, sites at (k + 1/2) dx), the columns x < 3 dx failed (water),
/// every particle at sigma_xx = s0 + g x, sigma_yy = -1 MPa, sigma_xy = 0, sigma_zz = 0.
struct plate {
  iksph::particle_set<2, double> ps;
  iksph::neighbour_list nl;
  double dx = 0.01, support = 0.026;
  double s0 = 20e6, g = -50e6 / 0.12;  // the tension rises toward the wall (x = 3 dx)
  plate() {
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 12; ++i) {
        const vec x((i + 0.5) * dx, (j + 0.5) * dx);
        ps.add(x, 2600 * dx * dx, 2600);
        if (i < 3) ps.state.back() = static_cast<std::uint8_t>(iksph::particle_state::water);
        // stress = tau - p I: p = 0, tau carries the whole (here non-deviatoric) tensor.
        ps.tau.back()(0, 0) = s0 + g * x[0];
        ps.tau.back()(1, 1) = -1e6;
      }
    iksph::cell_list<2>{}.build(std::span<const vec>(ps.x), ps.n_real, support * 1.1, nl);
  }
  [[nodiscard]] iksph::criterion_view<2, double> view() const { return {ps, nl, support, dx}; }
  [[nodiscard]] std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(12 * j + i);
  }
};

}  // namespace

TEST_CASE("surface_extrapolated: the wall row is judged at the wall, exactly for a linear field",
          "[fracture][surface]") {
  const plate p;
  // First intact column at x = 3.5 dx: sigma_xx = s0 + g 3.5 dx; at the wall (x = 3 dx) it is
  // larger by -g dx / 2 = 2.08 MPa. Put the strength between the two.
  const double at_row = p.s0 + p.g * 3.5 * p.dx, at_wall = p.s0 + p.g * 3.0 * p.dx;
  REQUIRE(at_wall > at_row);
  const double strength = (at_row + at_wall) / 2;
  const crit c{iksph::rankine<>(strength)};
  const auto v = p.view();
  for (int j = 2; j < 10; ++j) {
    // The wall row fails with the wrapper, not with the inner criterion on its own stress.
    CHECK(c.evaluate_particle(v, p.index(3, j)) == iksph::failure_mode::tensile);
    CHECK(c.inner().evaluate(at_row, -1e6, 0) == iksph::failure_mode::none);
    // Column 6 is 4 dx from the last failed column (beyond the 2.6 dx support): judged on its
    // own stress, which is below the strength.
    CHECK(c.evaluate_particle(v, p.index(6, j)) == iksph::failure_mode::none);
  }
  // The extrapolated value itself: the criterion fails exactly above sigma_wall.
  const crit just_below(iksph::rankine<>(at_wall * (1 - 1e-9)));
  const crit just_above(iksph::rankine<>(at_wall * (1 + 1e-9)));
  CHECK(just_below.evaluate_particle(v, p.index(3, 5)) == iksph::failure_mode::tensile);
  CHECK(just_above.evaluate_particle(v, p.index(3, 5)) == iksph::failure_mode::none);
  // Depth 0: the inner criterion on the particle's own stress.
  const crit off{iksph::rankine<>(strength), 0.0};
  CHECK(off.evaluate_particle(v, p.index(3, 5)) == iksph::failure_mode::none);
}

TEST_CASE("surface_extrapolated: bad depth is refused", "[fracture][surface]") {
  iksph::testing::require_throws_naming([] { crit(iksph::rankine<>(1e6), -0.1); },
                                        "'depth' must lie in [0, 2]");
  iksph::testing::require_throws_naming([] { crit(iksph::rankine<>(1e6), std::nan("")); },
                                        "'depth'");
}
