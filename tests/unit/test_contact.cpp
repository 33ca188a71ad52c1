// coulomb_contact (contact/coulomb.hpp): the return map and the weak-plane check on single
// stress states, and the stepper's refusal of a failed particle without a plane.
#include <cmath>
#include <stdexcept>
#include <string>

#include <catch2/catch.hpp>

#include "iksph/base/material.hpp"
#include "iksph/contact/coulomb.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/presets/hydrofrac.hpp"
#include "iksph/scene/block.hpp"

namespace {
using T = iksph::tensor_t<double, 2>;
using V = iksph::vector_t<double, 2>;

T tensor(double xx, double yy, double xy) {
  T t;
  t << xx, xy, xy, yy;
  return t;
}
double max_principal(const T& s) {
  const double m = (s(0, 0) + s(1, 1)) / 2, d = (s(0, 0) - s(1, 1)) / 2;
  return m + std::sqrt(d * d + s(0, 1) * s(0, 1));
}
}  // namespace

TEST_CASE("coulomb_contact refuses bad parameters, naming them", "[contact]") {
  CHECK_THROWS_WITH(iksph::coulomb_contact<2>(95), Catch::Contains("residual_friction_angle"));
  iksph::coulomb_contact<2> c;
  CHECK_THROWS_WITH(c.set_weak_plane(4, 1, V(0, 1), -1, 0.6, 0), Catch::Contains("cohesion"));
  CHECK_THROWS_WITH(c.set_crack_plane(4, 7, V(0, 1)), Catch::Contains("not a real particle"));
  CHECK_THROWS_WITH(c.set_crack_plane(4, 1, V(0, 0)), Catch::Contains("normal"));
  CHECK_THROWS_WITH(c.setup(5), Catch::Contains("5 real particles"));
  // The crack-tip rule (core/tip_pass.hpp): off by default, K_Ic and E' finite and > 0.
  CHECK(c.tip_toughness() == 0);
  CHECK_THROWS_WITH(c.set_tip_toughness(0, 17e9), Catch::Contains("tip_toughness"));
  CHECK_THROWS_WITH(c.set_tip_toughness(-1e6, 17e9), Catch::Contains("tip_toughness"));
  CHECK_THROWS_WITH(c.set_tip_toughness(1.5e6, 0), Catch::Contains("plane_modulus"));
  CHECK_THROWS_WITH(c.set_tip_toughness(1.5e6, std::nan("")), Catch::Contains("plane_modulus"));
  c.set_tip_toughness(1.5e6, 17.3e9);
  CHECK(c.tip_toughness() == 1.5e6);
  CHECK(c.plane_modulus() == 17.3e9);
}

TEST_CASE("coulomb_contact's return map: no tension, friction on the plane", "[contact]") {
  iksph::coulomb_contact<2> c(30);  // mu = tan 30 deg = 0.5774
  c.set_crack_plane(3, 0, V(0, 1));
  c.set_crack_plane(3, 1, V(0, 1), 0.6);
  c.set_cavity(3, 2);
  const double mu0 = std::tan(30 * 3.14159265358979323846 / 180);
  CHECK(c.friction(0) == Approx(mu0));

  // A closed crack within friction is untouched, bit for bit.
  T s = tensor(-10e6, -20e6, 3e6);
  double zz = -4e6;
  const T s0 = s;
  CHECK(!c.return_map(0, s, zz, 0));
  CHECK(s == s0);
  CHECK(zz == -4e6);

  // Tension along the crack is cut: the principal stresses end at most 0.
  s = tensor(5e6, -10e6, 0), zz = 1e6;
  CHECK(c.return_map(0, s, zz, 0));
  CHECK(s(0, 0) == Approx(0).margin(1e-6));
  CHECK(s(1, 1) == Approx(-10e6));
  CHECK(zz == 0);

  // Shear on the plane limited to mu sigma_n, sigma_n and sigma_xx kept.
  s = tensor(-10e6, -10e6, 8e6), zz = -5e6;
  CHECK(c.return_map(1, s, zz, 0));
  CHECK(s(0, 1) == Approx(6e6));
  CHECK(s(1, 1) == Approx(-10e6));
  CHECK(s(0, 0) == Approx(-10e6));
  CHECK(max_principal(s) <= 1e-6);

  // An open water-filled crack carries -p I: effective stress diag(3, 2) MPa cut to 0.
  s = tensor(-2e6, -3e6, 0), zz = -1e6;
  CHECK(c.return_map(0, s, zz, 5e6));
  CHECK(s(0, 0) == Approx(-5e6));
  CHECK(s(1, 1) == Approx(-5e6));
  CHECK(s(0, 1) == Approx(0).margin(1e-6));
  CHECK(zz == -5e6);

  // A cavity carries no effective stress, squeezed or not.
  s = tensor(-30e6, -20e6, 4e6), zz = -9e6;
  CHECK(c.return_map(2, s, zz, 2e6));
  CHECK(s == -2e6 * T::Identity());
  CHECK(zz == -2e6);
}

TEST_CASE("coulomb_contact's weak plane fails by opening or slip, and keeps its plane",
          "[contact]") {
  iksph::coulomb_contact<2> c;
  c.set_weak_plane(2, 0, V(1, 0), 1e6, 0.6, 2e6);  // normal x: sigma_n = sigma_xx
  CHECK(c.has_weak_plane(0));
  CHECK(!c.has_plane(1));
  // Locked: sigma_n = -10, tau = 5 < 1 + 0.6 * 10.
  CHECK(c.plane_check(0, tensor(-10e6, -20e6, 5e6), 0, 0) == iksph::failure_mode::none);
  // Pore pressure 5 MPa: limit 1 + 0.6 * 5 = 4 < 5: slip.
  CHECK(c.plane_check(0, tensor(-10e6, -20e6, 5e6), 0, 5e6) == iksph::failure_mode::shear);
  // sigma'_n = -10 + 12.5 = 2.5 > T = 2: opening.
  CHECK(c.plane_check(0, tensor(-10e6, -20e6, 0), 0, 12.5e6) == iksph::failure_mode::tensile);
  CHECK(c.plane_check(0, tensor(-10e6, -20e6, 0), 0, 11.5e6) == iksph::failure_mode::none);
  // After failure the plane is a cohesionless crack with the NF's normal and friction.
  c.on_failure(0, tensor(-10e6, -20e6, 5e6), 0, iksph::failure_mode::shear);
  CHECK(c.kind(0) == iksph::coulomb_contact<2>::plane_kind::crack);
  CHECK(c.normal(0) == V(1, 0));
  CHECK(c.friction(0) == 0.6);
  // Rock that fails in tension cracks normal to its largest principal stress.
  c.on_failure(1, tensor(-20e6, 30e6, 0), 0, iksph::failure_mode::tensile);
  CHECK(std::abs(c.normal(1)[1]) == Approx(1));
}

TEST_CASE("the stepper refuses a failed particle without a contact plane", "[contact]") {
  using method = iksph::presets::hydrofrac<2>;
  const auto mat = iksph::elastic_material<>::from_young(17e9, 0.14, 2600);
  const double dx = 0.01;
  auto blk =
      iksph::scene::make_block<2>(iksph::scene::box<2>{V(0, 0), V(0.1, 0.1)}, dx, mat.density);
  blk.particles.state[5] = static_cast<std::uint8_t>(iksph::particle_state::damaged);
  const method::kernel kernel(1.3 * dx);
  iksph::stepper<method>::policies pol{kernel, method::eos({mat.density, mat.bulk_modulus()}),
                                       method::stress_model(mat.shear_modulus())};
  using S = iksph::stepper<method>;
  auto ps = blk.particles;
  CHECK_THROWS_WITH(S(ps, pol),
                    Catch::Contains("particle 5") && Catch::Contains("set_crack_plane"));
  pol.contact.set_crack_plane(ps.n_real, 5, V(0, 1));
  CHECK_NOTHROW(S(ps, pol));
}
