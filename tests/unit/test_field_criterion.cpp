// The FieldCriterion hook of the fracture slot (fracture/concept.hpp): a criterion that reads the
// particle set and the neighbour list, prepared once per failure check, decides the failures
// instead of the particle's own principal stresses.
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <utility>

#include <catch2/catch.hpp>

#include "iksph/base/material.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/fracture/concept.hpp"
#include "iksph/fracture/mohr_coulomb.hpp"
#include "iksph/presets/two_phase_iksph.hpp"
#include "iksph/scene/block.hpp"

namespace {

/// Rankine on sigma_xx averaged (unweighted) over the real particles within the kernel support:
/// a stand-in for a non-local criterion. Counts its prepare calls and records the view.
struct row_mean_rankine {
  using scalar_type = double;
  static constexpr bool enabled = true;
  double strength = 25.5e6;
  int prepared = 0;
  double support = 0, spacing = 0;

  [[nodiscard]] iksph::failure_mode evaluate(double s1, double, double) const {
    return s1 > strength ? iksph::failure_mode::tensile : iksph::failure_mode::none;
  }
  void prepare(const iksph::criterion_view<2, double>& v) {
    ++prepared;
    support = v.support;
    spacing = v.spacing;
  }
  [[nodiscard]] iksph::failure_mode evaluate_particle(const iksph::criterion_view<2, double>& v,
                                                      std::size_t i) const {
    double sum = v.ps.stress(i)(0, 0);
    int n = 1;
    for (const auto j : v.nl(static_cast<iksph::index_type>(i))) {
      if (j >= v.ps.n_real || (v.ps.x[j] - v.ps.x[i]).norm() >= v.support) continue;
      sum += v.ps.stress(j)(0, 0);
      ++n;
    }
    return evaluate(sum / n, 0, 0);
  }
};
static_assert(iksph::FieldCriterion<row_mean_rankine, 2>);
static_assert(!iksph::FieldCriterion<iksph::rankine<double>, 2>);

template <class Criterion>
struct field_config : iksph::presets::two_phase_iksph<2> {
  using fracture = Criterion;
  using boundary = iksph::no_boundary;
};

/// A 16 x 16 free block of the paper's rock at sigma_xx = 20 MPa, one particle near the centre at
/// 30 MPa (above the 25.5 MPa tensile strength by 18%); `steps` steps with criterion `f`.
template <class Config>
auto run_block(const typename Config::fracture& f, int steps) {
  using st = iksph::stepper<Config>;
  const auto mat = iksph::elastic_material<>::from_young(17e9, 0.14, 2600);
  const double dx = 0.01;
  auto b = iksph::scene::make_block<2>({{0.0, 0.0}, {16 * dx, 16 * dx}}, dx, mat.density);
  typename st::policies pol{
      typename Config::kernel(1.3 * dx), typename Config::eos({mat.density, mat.bulk_modulus()}),
      typename Config::stress_model(mat.shear_modulus()), typename Config::integrator()};
  pol.fracture = f;
  iksph::tensor_t<double, 2> sigma = iksph::tensor_t<double, 2>::Zero();
  sigma(0, 0) = 20e6;
  iksph::scene::set_uniform_stress(b.particles, pol.eos, sigma, 0.14 * 20e6);
  std::size_t hot = 0;
  for (std::size_t i = 0; i < b.particles.n_real; ++i)
    if ((b.particles.x[i] - iksph::vector_t<double, 2>(0.075, 0.075)).norm() <
        (b.particles.x[hot] - iksph::vector_t<double, 2>(0.075, 0.075)).norm())
      hot = i;
  // sigma_xx + 10 MPa through the deviatoric part (the pressure follows the density).
  b.particles.tau[hot](0, 0) += 10e6;
  st run(std::move(b.particles), pol);
  for (int k = 0; k < steps; ++k) run.step();
  return std::pair{std::move(run), hot};
}

}  // namespace

TEST_CASE("fracture: a field criterion is prepared once per check and decides the failures",
          "[fracture][field]") {
  using local = field_config<iksph::rankine<double>>;
  using field = field_config<row_mean_rankine>;
  auto [lr, hot] = run_block<local>(iksph::rankine<double>(25.5e6), 1);
  // The local criterion fails the 30 MPa particle at the first check, and only it.
  REQUIRE(lr.events().size() >= 1);
  CHECK(lr.events()[0].particle == hot);
  CHECK(lr.events()[0].kind == iksph::event_kind::tensile_failure);

  auto [fr, fhot] = run_block<field>(row_mean_rankine{}, 3);
  const auto& crit = fr.policy().fracture;
  std::printf(
      "field criterion: %zu events after 3 steps, %d prepares, support %.4g m, "
      "spacing %.4g m\n",
      fr.events().size(), crit.prepared, crit.support, crit.spacing);
  // The mean over its ~21 neighbours is about 20.5 MPa: nobody fails.
  CHECK(fr.events().empty());
  CHECK(crit.prepared == 3);
  CHECK(crit.support == Approx(2 * 1.3 * 0.01).epsilon(1e-12));
  CHECK(crit.spacing == Approx(0.01).epsilon(1e-9));
  (void)fhot;
}
