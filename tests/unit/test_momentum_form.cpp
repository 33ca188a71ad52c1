// The momentum slot (momentum/forms.hpp): what the difference form buys (no force from a uniform
// stress on an irregular particle set, against the default symmetric sum) and the precondition
// it brings (no free surface).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <catch2/catch.hpp>

#include "iksph/base/material.hpp"
#include "iksph/boundary/stress_layer.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/correction/randles_libersky.hpp"
#include "iksph/hourglass/ganzenmueller.hpp"
#include "iksph/momentum/forms.hpp"
#include "iksph/presets/elastic_solid.hpp"
#include "iksph/presets/two_phase_iksph.hpp"
#include "iksph/scene/block.hpp"

namespace {

struct symmetric : iksph::presets::elastic_solid<2> {
  using boundary = iksph::stress_layer<2>;
};
struct difference : symmetric {
  using momentum = iksph::difference_momentum;
};
struct consistent : difference {
  using correction = iksph::randles_libersky<2>;
  using hourglass = iksph::ganzenmueller_hourglass<double>;
};
struct free_difference : iksph::presets::elastic_solid<2> {
  using momentum = iksph::difference_momentum;
};

static_assert(std::is_same_v<iksph::momentum_form_t<iksph::presets::elastic_solid<2>>,
                             iksph::symmetric_momentum>);
static_assert(std::is_same_v<iksph::momentum_form_t<iksph::presets::two_phase_iksph<2>>,
                             iksph::symmetric_momentum>,
              "the 2P-IKSPH preset keeps the paper's (symmetric) momentum sum");
static_assert(iksph::stepper<consistent>::momentum_type::difference);
static_assert(!iksph::stepper<symmetric>::momentum_type::difference);

const auto rock = iksph::elastic_material<double>::from_young(17e9, 0.14, 2600.0);
constexpr double dx = 0.01, h = 1.3 * dx;

/// A 20 x 20 block with every particle moved randomly by up to `perturbation` dx.
iksph::scene::lattice_block<2> perturbed_block(double perturbation) {
  auto blk = iksph::scene::make_block<2>({{0.0, 0.0}, {0.2, 0.2}}, dx, rock.density);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-perturbation * dx, perturbation * dx);
  for (auto& x : blk.particles.x)
    for (int d = 0; d < 2; ++d) x[d] += u(gen);
  blk.particles.x0 = blk.particles.x;
  return blk;
}

template <class Config>
typename iksph::stepper<Config>::policies policies_of() {
  return {typename Config::kernel(h), typename Config::eos(rock.bulk_modulus(), rock.density),
          typename Config::stress_model(rock.shear_modulus())};
}

/// Largest |a_i| over the real particles of the perturbed block at the uniform stress
/// -10 / -5 MPa with 2 MPa shear, held by a stress layer that carries the same stress, after
/// the stepper's initial force computation.
template <class Config>
double largest_acceleration(double perturbation) {
  auto blk = perturbed_block(perturbation);
  iksph::tensor_t<double, 2> s;
  s << -10e6, 2e6, 2e6, -5e6;
  auto pol = policies_of<Config>();
  pol.boundary = iksph::scene::add_stress_layer(blk, iksph::scene::all_sides, 3, s);
  iksph::scene::set_uniform_stress(blk.particles, pol.eos, s);
  const iksph::stepper<Config> st(std::move(blk.particles), pol);
  double worst = 0;
  for (const auto& a : st.accelerations()) worst = std::max(worst, a.norm());
  return worst;
}

}  // namespace

TEST_CASE("difference momentum: a uniform stress exerts no force on an irregular set",
          "[momentum][stepper]") {
  // Scale: sigma / (rho dx) = 10 MPa / (2600 kg/m^3 * 1 cm) = 3.8e5 m/s^2.
  const double scale = 10e6 / (rock.density * dx);
  const double lattice = largest_acceleration<symmetric>(0.0);
  const double sym = largest_acceleration<symmetric>(0.1);
  const double dif = largest_acceleration<difference>(0.1);
  const double con = largest_acceleration<consistent>(0.1);
  std::printf(
      "max |a| / (sigma / rho dx): symmetric lattice %.3e, 10%% perturbed: symmetric "
      "%.3e, difference %.3e, difference + correction + hourglass %.3e\n",
      lattice / scale, sym / scale, dif / scale, con / scale);
  // Symmetric: 2 sigma/rho^2 sum_j m_j grad W_ij, zero on the lattice by symmetry (to
  // round-off), O(perturbation / h) on the perturbed set.
  CHECK(lattice < 1e-9 * scale);
  CHECK(sym > 1e-2 * scale);
  // Difference: sigma_j - sigma_i = 0 for every pair (the layer carries the same stress); only
  // the rounding of sigma = tau - p I is left.
  CHECK(dif < 1e-9 * scale);
  CHECK(con < 1e-9 * scale);
}

TEST_CASE("difference momentum: a particle set with a free surface is refused",
          "[momentum][stepper][preconditions]") {
  // The difference sum has no traction-free surface (a free block's energy grows 14 to
  // 5e5-fold within 100 steps: docs/stability.md), so the stepper requires a full support at every
  // real particle.
  const auto blk = perturbed_block(0.0);
  try {
    const iksph::stepper<free_difference> st(blk.particles, policies_of<free_difference>());
    FAIL("a free block was accepted");
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(what.find("difference_momentum") != std::string::npos);
    CHECK(what.find("Shepard") != std::string::npos);
    CHECK(what.find(">= 0.8") != std::string::npos);
  }
}
