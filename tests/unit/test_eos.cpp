// Equations of state: linear p = K eta and its inverse, Mie-Grueneisen branches, energy term,
// flags, and the constructor checks.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <catch2/catch.hpp>

#include "iksph/eos/linear.hpp"
#include "iksph/eos/mie_grueneisen.hpp"

#include "support/throws.hpp"

namespace {

/// Rock-like constants (the paper's rock: K = 7.870 GPa, rho0 = 2600 kg/m^3) and a soft one.
constexpr double k_rock = 7.870e9, rho_rock = 2600.0;
constexpr double k_soft = 2.0e6 / (3 * (1 - 2 * 0.3975)), rho_soft = 1000.0;

/// Relative error |a - b| / |b|.
double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

using iksph::testing::require_throws_naming;

}  // namespace

TEST_CASE("linear_eos: p = K eta and density_at is its inverse", "[eos]") {
  for (const auto& [k, rho0] : {std::pair{k_rock, rho_rock}, std::pair{k_soft, rho_soft}}) {
    const iksph::linear_eos<double> eos(k, rho0);
    CHECK(eos.bulk_modulus() == k);
    CHECK(eos.reference_density() == rho0);
    // Zero at the reference density up to rounding: (K/rho0) rho0 is K within two roundings,
    // so p(rho0) is at most 2 ulp of K.
    CHECK(std::abs(eos.pressure(rho0, 0.0)) <= 2 * std::numeric_limits<double>::epsilon() * k);
    double worst = 0;
    for (const double eta : {-1e-2, -1e-4, -1e-6, 1e-6, 1e-4, 1e-2, 0.2}) {
      const double rho = rho0 * (1 + eta);
      const double eta_exact = rho / rho0 - 1;  // the eta the EOS sees after rounding rho
      const double p = eos.pressure(rho, 123.0);
      // p = K rho/rho0 - K cancels to K eta: the absolute rounding error is a few ulp of K, so
      // the relative error is about 4 eps / |eta| (4e-10 at eta = 1e-6); allow 8 eps / |eta|.
      const double e = rel(p, k * eta_exact);
      worst = std::max(worst, e * std::abs(eta));
      CHECK(e <= 8 * std::numeric_limits<double>::epsilon() / std::abs(eta));
      // The energy argument is ignored.
      CHECK(eos.pressure(rho, 0.0) == p);
      // Inverse: density_at(p(rho)) recovers rho to a few ulp of rho (1e-14 relative).
      CHECK(rel(eos.density_at(p), rho) <= 1e-14);
    }
    std::printf(
        "linear_eos K = %.4g Pa: max |p - K eta| * |eta| / |K eta| = %.3g (eps units %.2f)\n", k,
        worst, worst / std::numeric_limits<double>::epsilon());
    // density_at(p) then pressure: p back to a few ulp of K.
    for (const double p : {-5e6, -1e3, 1e3, 25.5e6}) {
      const double rho = eos.density_at(p);
      CHECK(std::abs(eos.pressure(rho, 0.0) - p) <= 8 * std::numeric_limits<double>::epsilon() * k);
    }
  }
  STATIC_REQUIRE_FALSE(iksph::linear_eos<double>::uses_energy);
}

TEST_CASE("linear_eos: constructor rejects bad fields, naming them", "[eos]") {
  require_throws_naming([] { iksph::linear_eos<double>(0.0, 1000.0); }, "'K'");
  require_throws_naming([] { iksph::linear_eos<double>(-1.0, 1000.0); }, "'K'");
  require_throws_naming([] { iksph::linear_eos<double>(std::nan(""), 1000.0); }, "'K'");
  require_throws_naming([] { iksph::linear_eos<double>(1e9, 0.0); }, "'rho0'");
  require_throws_naming([] { iksph::linear_eos<double>(1e9, -2.0); }, "'rho0'");
  require_throws_naming([] { iksph::linear_eos<double>(1e9, HUGE_VAL); }, "'rho0'");
}

TEST_CASE("mie_grueneisen: reduces to the linear EOS when b0 = c0 = gamma = 0", "[eos]") {
  const iksph::mie_grueneisen<double> mg({.rho0 = rho_rock, .a0 = k_rock});
  const iksph::linear_eos<double> lin(k_rock, rho_rock);
  CHECK(mg.bulk_modulus() == k_rock);
  CHECK(mg.reference_density() == rho_rock);
  for (const double eta : {-0.05, -1e-3, -1e-7, 0.0, 1e-7, 1e-3, 0.05}) {
    const double rho = rho_rock * (1 + eta);
    const double eta_exact = rho / rho_rock - 1;
    // MG computes a0 (rho/rho0 - 1), the linear EOS K/rho0 rho - K: both are K eta to a few ulp
    // of K, so they agree to 8 eps K absolutely. With gamma = 0 the energy term vanishes for
    // any e.
    CHECK(std::abs(mg.pressure(rho, 1e6) - lin.pressure(rho, 0.0)) <=
          8 * std::numeric_limits<double>::epsilon() * k_rock);
    CHECK(std::abs(mg.pressure(rho, 0.0) - k_rock * eta_exact) <=
          4 * std::numeric_limits<double>::epsilon() * k_rock);
  }
}

TEST_CASE("mie_grueneisen: tension uses a0 eta only, compression the cubic Hugoniot", "[eos]") {
  // Hugoniot coefficients of the order of a rock's (b0 ~ 2 a0, c0 ~ a0), Gamma = 1.5.
  const double a0 = k_rock, b0 = 1.7e10, c0 = 9.0e9, gamma = 1.5;
  const iksph::mie_grueneisen<double> mg(
      {.rho0 = rho_rock, .a0 = a0, .b0 = b0, .c0 = c0, .gamma = gamma});
  const iksph::mie_grueneisen<double> mg_a0_only(
      {.rho0 = rho_rock, .a0 = a0, .b0 = 0, .c0 = 0, .gamma = gamma});
  CHECK(mg.params().b0 == b0);
  CHECK(mg.params().c0 == c0);
  CHECK(mg.params().gamma == gamma);

  // Tension (eta <= 0): b0 and c0 must not enter; p = (1 - Gamma eta/2) a0 eta at e = 0.
  for (const double eta : {-0.1, -0.01, -1e-5}) {
    const double rho = rho_rock * (1 + eta);
    const double eta_x = rho / rho_rock - 1;
    const double p = mg.pressure(rho, 0.0);
    CHECK(p == mg_a0_only.pressure(rho, 0.0));
    // Same expression, different association: a few ulp (1e-14 relative) agreement.
    CHECK(rel(p, (1 - gamma * eta_x / 2) * a0 * eta_x) <= 1e-14);
    CHECK(p < 0);  // tension: negative pressure
  }
  // Compression (eta > 0): the cubic, with the (1 - Gamma eta / 2) factor.
  double max_cubic_gain = 0;
  for (const double eta : {1e-5, 0.01, 0.1, 0.3}) {
    const double rho = rho_rock * (1 + eta);
    const double eta_x = rho / rho_rock - 1;
    const double ph = a0 * eta_x + b0 * eta_x * eta_x + c0 * eta_x * eta_x * eta_x;
    const double p = mg.pressure(rho, 0.0);
    CHECK(rel(p, (1 - gamma * eta_x / 2) * ph) <= 1e-14);
    // The quadratic and cubic terms stiffen compression relative to a0 alone.
    CHECK(p > mg_a0_only.pressure(rho, 0.0));
    max_cubic_gain = std::max(max_cubic_gain, p / mg_a0_only.pressure(rho, 0.0) - 1);
  }
  std::printf("mie_grueneisen: p/p(a0 only) - 1 at eta = 0.3: %.4f (expected %.4f)\n",
              max_cubic_gain, (b0 * 0.3 + c0 * 0.09) / a0);
  // Continuity at eta = 0 (both branches give 0 at rho0, e = 0).
  CHECK(std::abs(mg.pressure(rho_rock, 0.0)) <= 4 * std::numeric_limits<double>::epsilon() * a0);
}

TEST_CASE("mie_grueneisen: the energy term is Gamma rho e", "[eos]") {
  const double gamma = 2.0;
  const iksph::mie_grueneisen<double> mg(
      {.rho0 = rho_rock, .a0 = k_rock, .b0 = 1e10, .c0 = 5e9, .gamma = gamma});
  for (const double eta : {-0.01, 0.0, 0.02}) {
    const double rho = rho_rock * (1 + eta);
    for (const double e : {1.0, 1e3, 1e6}) {
      const double dp = mg.pressure(rho, e) - mg.pressure(rho, 0.0);
      // dp = Gamma rho e exactly in real numbers; the subtraction loses the ulp of p(rho, 0)
      // (|p| <= 2e8 Pa here, ulp ~ 3e-8 Pa), so compare with an absolute 1e-6 Pa plus 1e-12
      // relative.
      CHECK(std::abs(dp - gamma * rho * e) <= 1e-6 + 1e-12 * gamma * rho * e);
    }
  }
  STATIC_REQUIRE(iksph::mie_grueneisen<double>::uses_energy);
  STATIC_REQUIRE(iksph::EquationOfState<iksph::mie_grueneisen<double>>);
  STATIC_REQUIRE(iksph::EquationOfState<iksph::linear_eos<double>>);
}

TEST_CASE("mie_grueneisen: constructor rejects bad fields, naming them", "[eos]") {
  using mg = iksph::mie_grueneisen<double>;
  require_throws_naming([] { mg({.rho0 = 0.0, .a0 = 1e9}); }, "'rho0'");
  require_throws_naming([] { mg({.rho0 = -1.0, .a0 = 1e9}); }, "'rho0'");
  require_throws_naming([] { mg({.rho0 = 1000.0, .a0 = 0.0}); }, "'a0'");
  require_throws_naming([] { mg({.rho0 = 1000.0, .a0 = -1e9}); }, "'a0'");
  require_throws_naming([] { mg({.rho0 = 1000.0, .a0 = 1e9, .gamma = -0.1}); }, "'gamma'");
  require_throws_naming([] { mg({.rho0 = 1000.0, .a0 = 1e9, .b0 = std::nan("")}); }, "'b0'");
  require_throws_naming([] { mg({.rho0 = 1000.0, .a0 = 1e9, .c0 = HUGE_VAL}); }, "'c0'");
}
