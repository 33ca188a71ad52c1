// Numerical stabilisation policies: Monaghan viscosity, Gray-Monaghan-Swift artificial stress,
// and the Randles-Libersky gradient correction (alone and inside a stepper on a holed block).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <catch2/catch.hpp>

#include "iksph/base/material.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/correction/randles_libersky.hpp"
#include "iksph/presets/elastic_solid.hpp"
#include "iksph/scene/block.hpp"
#include "iksph/stabilisation/gray_monaghan_swift.hpp"
#include "iksph/viscosity/monaghan.hpp"
#include "iksph/viscosity/no_viscosity.hpp"

#include "support/throws.hpp"

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

template <int D>
using tens = iksph::tensor_t<double, D>;

using iksph::testing::require_throws_naming;

}  // namespace

// ---- Monaghan artificial viscosity
// ---------------------------------------------------------------

TEST_CASE("monaghan_viscosity: zero for separating pairs, the formula for approaching ones",
          "[viscosity]") {
  const iksph::monaghan_viscosity<double> visc{};  // alpha = beta = 1, eta^2 = 0.01
  CHECK(visc.alpha == 1.0);
  CHECK(visc.beta == 1.0);
  CHECK(visc.eta2 == 0.01);
  visc.validate();
  const double h = 0.013, c = 2617.0, rho = 2600.0, r2 = 0.01 * 0.01;
  // Separating (vr > 0) and tangential (vr = 0) pairs: exactly zero, no dissipation.
  for (const double vr : {0.0, 1e-9, 1e-3, 5.0}) CHECK(visc.pi(vr, r2, h, c, rho) == 0.0);

  const iksph::monaghan_viscosity<double> tuned{.alpha = 0.5, .beta = 2.0, .eta2 = 0.04};
  for (const auto& v : {visc, tuned}) {
    for (const double vr : {-1e-6, -1e-3, -0.1}) {
      const double pi = v.pi(vr, r2, h, c, rho);
      const double mu = h * vr / (r2 + v.eta2 * h * h);
      const double expected = (-v.alpha * c * mu + v.beta * mu * mu) / rho;
      CHECK(pi > 0);
      // Same expression in the same order: within 4 ulp.
      CHECK(std::abs(pi - expected) <= 4 * eps * expected);
    }
  }
  // Linear in alpha c for slow approach (the beta term is second order): doubling alpha
  // doubles Pi to 1e-6 relative when |mu| / c ~ 1e-9.
  const iksph::monaghan_viscosity<double> double_alpha{.alpha = 2.0};
  const double vr = -1e-6;
  const double ratio = double_alpha.pi(vr, r2, h, c, rho) / visc.pi(vr, r2, h, c, rho);
  std::printf("monaghan: Pi(alpha = 2) / Pi(alpha = 1) at vr = -1e-6 m^2/s: %.9f\n", ratio);
  CHECK(ratio == Approx(2.0).epsilon(1e-6));
}

TEST_CASE("monaghan_viscosity: validate names the bad field; no_viscosity is empty",
          "[viscosity]") {
  require_throws_naming([] { iksph::monaghan_viscosity<double>{.alpha = -1}.validate(); },
                        "'alpha'");
  require_throws_naming([] { iksph::monaghan_viscosity<double>{.beta = std::nan("")}.validate(); },
                        "'beta'");
  require_throws_naming([] { iksph::monaghan_viscosity<double>{.eta2 = 0}.validate(); }, "'eta2'");
  STATIC_REQUIRE(std::is_empty_v<iksph::no_viscosity<double>>);
  STATIC_REQUIRE_FALSE(iksph::no_viscosity<double>::enabled);
  STATIC_REQUIRE(iksph::monaghan_viscosity<double>::enabled);
  STATIC_REQUIRE(iksph::no_viscosity<double>{}.pi(-1, 1, 1, 1, 1) == 0.0);
}

// ---- Gray, Monaghan & Swift artificial stress
// ----------------------------------------------------

TEST_CASE("gray_monaghan_swift: zero in compression, -eps sigma / rho^2 on tensile axes only",
          "[artificial_stress]") {
  const double rho = 2600.0, s = 12e6, c = 30e6;
  const iksph::gray_monaghan_swift<2> as;  // the paper's epsilon = 0.3, n = 4; dx = h / 1.3
  CHECK(as.epsilon() == 0.3);
  CHECK(as.exponent() == 4);
  CHECK(as.spacing(0.013) == Approx(0.01).epsilon(1e-15));
  const double k = -as.epsilon() / (rho * rho);
  // The 2x2 eigen solver (computeDirect) is accurate to a few ulp of |sigma|: compare at
  // 1e-13 |k| |sigma| (500 ulp).
  const double tol = 1e-13 * std::abs(k) * c;

  // Compressive (and zero) stress states: no artificial stress.
  tens<2> comp;
  comp << -5e6, 1e6, 1e6, -2e6;
  CHECK(as.particle_term(comp, rho).norm() == 0.0);
  CHECK(as.particle_term(tens<2>::Zero(), rho).norm() == 0.0);
  CHECK(as.particle_term(-c * tens<2>::Identity(), rho).norm() == 0.0);

  // Uniaxial tension along x: R = diag(k s, 0).
  tens<2> uni = tens<2>::Zero();
  uni(0, 0) = s;
  tens<2> r_uni = tens<2>::Zero();
  r_uni(0, 0) = k * s;
  CHECK((as.particle_term(uni, rho) - r_uni).norm() <= tol);
  // Tension along x and compression along y: only the tensile axis gets a term.
  tens<2> mixed = uni;
  mixed(1, 1) = -c;
  CHECK((as.particle_term(mixed, rho) - r_uni).norm() <= tol);

  // Rotated: sigma = Q diag(s, -c) Q^T gives R = Q diag(k s, 0) Q^T, for several angles.
  double worst = 0;
  for (const double th : {0.1, 0.7, std::numbers::pi / 4, 2.0, 3.0}) {
    const tens<2> q = Eigen::Rotation2Dd(th).toRotationMatrix();
    const tens<2> r = as.particle_term(q * mixed * q.transpose(), rho);
    const tens<2> expected = q * r_uni * q.transpose();
    worst = std::max(worst, (r - expected).norm() / (std::abs(k) * s));
    CHECK((r - expected).norm() <= tol);
  }
  std::printf("gray_monaghan_swift 2D: max |R - Q R' Q^T| / |eps s / rho^2| over angles = %.2e\n",
              worst);

  // 3D: sigma = Q diag(s, s/2, -c) Q^T -> R = Q diag(k s, k s / 2, 0) Q^T.
  const iksph::gray_monaghan_swift<3> as3(0.2);
  const double k3 = -0.2 / (rho * rho);
  const tens<3> q3 = Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, 1, -0.3).normalized()).matrix();
  const tens<3> d3 = Eigen::Vector3d(s, s / 2, -c).asDiagonal();
  const tens<3> r3 = Eigen::Vector3d(k3 * s, k3 * s / 2, 0).asDiagonal();
  const tens<3> got3 = as3.particle_term(q3 * d3 * q3.transpose(), rho);
  const double err3 = (got3 - q3 * r3 * q3.transpose()).norm() / (std::abs(k3) * s);
  std::printf("gray_monaghan_swift 3D: |R - Q R' Q^T| / |eps s / rho^2| = %.2e\n", err3);
  // The closed-form 3x3 eigen solver (trigonometric root formula) can lose several digits for
  // close eigenvalues: 1e-9 relative is still far below any physical effect (measured ~1e-15).
  CHECK(err3 <= 1e-9);
  CHECK(as3.particle_term(tens<3>(Eigen::Vector3d(-1, -2, -3).asDiagonal()), rho).norm() == 0.0);
}

TEST_CASE("gray_monaghan_swift: pair_factor(w) = w^n; constructor checks", "[artificial_stress]") {
  for (const int n : {1, 2, 4, 7}) {
    const iksph::gray_monaghan_swift<2> as(0.3, n);
    for (const double w : {0.0, 0.25, 0.5, 1.0, 1.7}) {
      // Repeated multiplication vs pow: n roundings at most, so n ulp.
      CHECK(std::abs(as.pair_factor(w) - std::pow(w, n)) <= n * eps * std::pow(w, n));
    }
    CHECK(as.pair_factor(1.0) == 1.0);  // f = 1 at r = dx exactly
  }
  CHECK(iksph::gray_monaghan_swift<2>(0.3, 4, 0.5).spacing(0.02) == 0.01);
  require_throws_naming([] { iksph::gray_monaghan_swift<2>(-0.1); }, "'epsilon'");
  require_throws_naming([] { iksph::gray_monaghan_swift<2>(std::nan("")); }, "'epsilon'");
  require_throws_naming([] { iksph::gray_monaghan_swift<2>(0.3, 0); }, "'n'");
  require_throws_naming([] { iksph::gray_monaghan_swift<3>(0.3, 17); }, "'n'");
  require_throws_naming([] { iksph::gray_monaghan_swift<2>(0.3, 4, 0.0); }, "'dx_over_h'");
  require_throws_naming([] { iksph::gray_monaghan_swift<2>(0.3, 4, -1.0); }, "'dx_over_h'");
  STATIC_REQUIRE(std::is_empty_v<iksph::no_artificial_stress<2>>);
  STATIC_REQUIRE(std::is_empty_v<iksph::no_artificial_stress<3>>);
  STATIC_REQUIRE_FALSE(iksph::no_artificial_stress<2>::enabled);
}

// ---- Randles-Libersky gradient correction
// --------------------------------------------------------

TEST_CASE("randles_libersky: inverse of a well-conditioned M, bounded for singular M",
          "[correction]") {
  const iksph::randles_libersky<2> rl2;
  CHECK(rl2.min_singular() == 0.25);
  // Moment matrices as at a free surface: singular values between 0.4 and 1.3, not symmetric.
  tens<2> m2;
  m2 << 0.9, 0.15, -0.05, 0.55;
  const tens<2> b2 = rl2.correction_matrix(m2);
  // JacobiSVD then V S^-1 U^T: a few ulp times cond(M) ~ 2: 1e-14.
  CHECK((b2 * m2 - tens<2>::Identity()).norm() <= 1e-14);
  CHECK((b2 - m2.inverse()).norm() <= 1e-14 * m2.inverse().norm());

  const iksph::randles_libersky<3> rl3(0.1);
  tens<3> m3;
  m3 << 1.1, 0.2, -0.1, 0.05, 0.7, 0.3, -0.2, 0.1, 0.6;
  CHECK((rl3.correction_matrix(m3) - m3.inverse()).norm() <= 1e-13 * m3.inverse().norm());

  // Singular and nearly singular M: |B|_2 <= 1 / min_singular (the clamp), and B stays finite.
  for (const double smin : {0.25, 0.5, 1.0}) {
    const iksph::randles_libersky<2> rl(smin);
    tens<2> rank1, tiny;
    rank1 << 0.6, 0.3, 0.2, 0.1;  // det = 0
    tiny = 1e-12 * tens<2>::Identity();
    for (const tens<2>& m : {rank1, tiny, tens<2>::Zero().eval()}) {
      const tens<2> b = rl.correction_matrix(m);
      const double norm2 = Eigen::JacobiSVD<tens<2>>(b).singularValues()[0];
      CHECK(b.allFinite());
      CHECK(norm2 <= (1 + 1e-14) / smin);
    }
    // Zero M: every singular value clamped, B = I / smin up to the SVD's arbitrary rotation.
    const tens<2> b0 = rl.correction_matrix(tens<2>::Zero());
    const auto sv = Eigen::JacobiSVD<tens<2>>(b0).singularValues();
    CHECK(sv[1] == Approx(1 / smin).epsilon(1e-14));
  }
  // Non-finite M: identity (the particle keeps the uncorrected gradient).
  tens<2> bad = tens<2>::Identity();
  bad(0, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK(rl2.correction_matrix(bad) == tens<2>::Identity());
  bad(0, 1) = HUGE_VAL;
  CHECK(rl2.correction_matrix(bad) == tens<2>::Identity());

  require_throws_naming([] { iksph::randles_libersky<2>(0.0); }, "'min_singular'");
  require_throws_naming([] { iksph::randles_libersky<2>(1.5); }, "'min_singular'");
  STATIC_REQUIRE(std::is_empty_v<iksph::no_correction<2>>);
  STATIC_REQUIRE(std::is_empty_v<iksph::no_correction<3>>);
}

namespace {

struct corrected_solid : iksph::presets::elastic_solid<2> {
  using correction = iksph::randles_libersky<2>;
};

/// Velocity gradients a stepper of `Config` computes for v = G x on `ps`; `correction` is the
/// policy object of the correction slot.
template <class Config>
std::vector<tens<2>> gradients_of(const iksph::particle_set<2>& ps, const tens<2>& g, double h,
                                  const iksph::elastic_material<double>& mat,
                                  typename Config::correction correction = {}) {
  iksph::particle_set<2> p = ps;
  for (std::size_t i = 0; i < p.size(); ++i) p.v[i] = g * p.x[i];
  using stepper_t = iksph::stepper<Config>;
  typename stepper_t::policies pol{
      .kernel = typename Config::kernel(h),
      .eos = typename Config::eos(mat.bulk_modulus(), mat.density),
      .stress = typename Config::stress_model(mat.shear_modulus()),
      .correction = correction,
  };
  stepper_t s(std::move(p), std::move(pol));
  s.update_material(1e-12);  // the velocity-gradient pass (and a negligible material update)
  const auto l = s.velocity_gradients();
  return {l.begin(), l.end()};
}

}  // namespace

TEST_CASE("randles_libersky in a stepper: linear velocity fields are differentiated exactly",
          "[correction][stepper]") {
  // A 0.3 m x 0.3 m block, dx = 1 cm (900 sites), a hole of radius 5 cm at the centre,
  // h = 1.3 dx with the preset's kernel, the paper's rock.
  const double dx = 0.01, h = 1.3 * dx;
  const auto mat = iksph::elastic_material<double>::from_young(17e9, 0.14, 2600.0);
  iksph::scene::box<2> domain{{0.0, 0.0}, {0.3, 0.3}};
  const std::vector<iksph::scene::circular_hole<2>> holes{{{0.15, 0.15}, 0.05}};
  const auto block = iksph::scene::make_block<2>(domain, dx, mat.density, holes);
  const auto& ps = block.particles;

  tens<2> g;  // a general (non-symmetric) velocity gradient, 1/s
  g << 1e-3, 2e-3, -5e-4, 3e-4;
  const iksph::randles_libersky<2> rl, rl_strict(0.5);
  const auto l_corr = gradients_of<corrected_solid>(ps, g, h, mat, rl);
  const auto l_clamp = gradients_of<corrected_solid>(ps, g, h, mat, rl_strict);
  const auto l_raw = gradients_of<iksph::presets::elastic_solid<2>>(ps, g, h, mat);

  // Classify each particle: full neighbourhood (every lattice site within the support exists)
  // or truncated, and rebuild its moment matrix M = sum_j V_j grad_i W_ij (x_j - x_i)^T by
  // brute force over the lattice. For v = G x the stepper's sum is exactly G M^T, corrected to
  // G M^T B^T with B = correction_matrix(M).
  const corrected_solid::kernel kern(h);
  const int reach = static_cast<int>(std::ceil(kern.support() / dx));
  double err_full_corr = 0, err_surf_corr = 0, err_full_raw = 0, err_surf_raw = 0;
  double err_clamped = 0, err_model = 0, min_sv = 1e9;
  std::size_t n_full = 0, n_surf = 0, n_clamped = 0;
  for (std::int64_t kx = 0; kx < block.cells[0]; ++kx) {
    for (std::int64_t ky = 0; ky < block.cells[1]; ++ky) {
      const std::int64_t i = block.site[static_cast<std::size_t>(block.site_index({kx, ky}))];
      if (i < 0) continue;
      bool full = true;
      tens<2> m = tens<2>::Zero();
      for (int a = -reach; a <= reach; ++a) {
        for (int b = -reach; b <= reach; ++b) {
          if ((a == 0 && b == 0) || std::hypot(a * dx, b * dx) >= kern.support()) continue;
          const std::int64_t jx = kx + a, jy = ky + b;
          const bool in_box = jx >= 0 && jy >= 0 && jx < block.cells[0] && jy < block.cells[1];
          const std::int64_t j =
              in_box ? block.site[static_cast<std::size_t>(block.site_index({jx, jy}))] : -1;
          if (j < 0) {
            full = false;
            continue;
          }
          const auto d = (ps.x[i] - ps.x[j]).eval();
          m -= ps.mass[j] / ps.rho[j] * kern.gradient_over_r(d.norm()) * d * d.transpose();
        }
      }
      const double sv = Eigen::JacobiSVD<tens<2>>(m).singularValues()[1];
      const auto k = static_cast<std::size_t>(i);
      const double gn = g.norm();
      const double ec = (l_corr[k] - g).norm() / gn, er = (l_raw[k] - g).norm() / gn;
      // The stepper's sums against the brute-force moment matrix, for all three variants.
      err_model = std::max(
          {err_model, (l_raw[k] - g * m.transpose()).norm() / gn,
           (l_corr[k] - g * m.transpose() * rl.correction_matrix(m).transpose()).norm() / gn,
           (l_clamp[k] - g * m.transpose() * rl_strict.correction_matrix(m).transpose()).norm() /
               gn});
      if (full) {
        ++n_full;
        err_full_corr = std::max(err_full_corr, ec);
        err_full_raw = std::max(err_full_raw, er);
      } else {
        ++n_surf;
        err_surf_corr = std::max(err_surf_corr, ec);
        err_surf_raw = std::max(err_surf_raw, er);
        min_sv = std::min(min_sv, sv);
      }
      if (sv < rl_strict.min_singular()) {
        ++n_clamped;
        err_clamped = std::max(err_clamped, (l_clamp[k] - g).norm() / gn);
      }
    }
  }
  std::printf(
      "randles_libersky stepper check (%zu particles: %zu full neighbourhood, %zu "
      "truncated; min sigma_min(M) = %.3f):\n"
      "  corrected (min_singular 0.25) |L - G|/|G|: full %.2e, truncated %.2e\n"
      "  uncorrected                 |L - G|/|G|: full %.2e, truncated %.2e\n"
      "  min_singular 0.5 clamps %zu particles: |L - G|/|G| up to %.2e there\n"
      "  stepper vs G M^T B^T rebuilt from the lattice: %.2e\n",
      ps.n_real, n_full, n_surf, min_sv, err_full_corr, err_surf_corr, err_full_raw, err_surf_raw,
      n_clamped, err_clamped, err_model);
  REQUIRE(n_full > 300);
  REQUIRE(n_surf > 200);
  // The stepper's velocity gradient is the SPH sum the correction concept documents: equal to
  // G M^T B^T rebuilt independently (double kernel gradients), to the stepper's pair-cache
  // rounding: (1/r) dW/dr is stored as float, 2^-24 = 6e-8 relative per pair term, amplified by
  // |B| <= 4 (measured 3.2e-8). 1e-6 is 4x the worst case; an error in the sum is O(1).
  CHECK(err_model <= 1e-6);
  // With correction, L = G M^T M^-T: rounding only, times cond(M) <= 1/0.274 < 4 here. 1e-10
  // at full neighbourhoods, and the same at the free surface and the hole, where no particle's
  // M is clamped by the default min_singular = 0.25 (the worst sigma_min is 0.274, at corners).
  CHECK(err_full_corr <= 1e-10);
  CHECK(min_sv >= rl.min_singular());
  CHECK(err_surf_corr <= 1e-10);
  // Without correction a full lattice neighbourhood still gives L = G M^T with M = m I, m the
  // lattice quadrature of the kernel moment (1 to about 1e-2 for h = 1.3 dx) ...
  CHECK(err_full_raw <= 5e-2);
  // ... while a truncated support loses a large part of the sum: tens of per cent.
  CHECK(err_surf_raw >= 0.3);
  // A stricter clamp (0.5) acts at corners and near the hole; there the gradient is no longer
  // exact, but still better than uncorrected.
  CHECK(n_clamped > 0);
  CHECK(err_clamped > 1e-3);
  CHECK(err_clamped < err_surf_raw);
}

// ---- Policy checks at stepper construction
// -------------------------------------------------------

namespace {

struct viscous_solid : iksph::presets::elastic_solid<2> {
  using viscosity = iksph::monaghan_viscosity<double>;
};
struct stabilised_solid : iksph::presets::elastic_solid<2> {
  using artificial_stress = iksph::gray_monaghan_swift<2>;
};

}  // namespace

TEST_CASE("stepper construction rejects a monaghan_viscosity that fails validate()",
          "[viscosity][stepper]") {
  // The stepper promises std::invalid_argument on inconsistent input, naming the field, and
  // monaghan_viscosity (an aggregate) has validate() for that; alpha < 0 would make the
  // "dissipation" pump energy in. KNOWN BUG at the time of writing: stepper's constructor
  // (include/iksph/core/stepper.hpp, after ps_.validate()) never calls the policy's validate(),
  // so this test fails until it does.
  const double dx = 0.01, h = 1.3 * dx;
  const auto mat = iksph::elastic_material<double>::from_young(17e9, 0.14, 2600.0);
  const auto block = iksph::scene::make_block<2>({{0.0, 0.0}, {0.1, 0.1}}, dx, mat.density);
  for (const auto& [bad, field] :
       {std::pair{iksph::monaghan_viscosity<double>{.alpha = -1.0}, "'alpha'"},
        std::pair{iksph::monaghan_viscosity<double>{.eta2 = 0.0}, "'eta2'"}}) {
    require_throws_naming(
        [&] {
          iksph::stepper<viscous_solid>::policies pol{
              .kernel = viscous_solid::kernel(h),
              .eos = viscous_solid::eos(mat.bulk_modulus(), mat.density),
              .stress = viscous_solid::stress_model(mat.shear_modulus()),
              .viscosity = bad,
          };
          const iksph::stepper<viscous_solid> s(block.particles, pol);
          (void)s;
        },
        field);
  }
}

TEST_CASE("stepper with artificial stress: a spacing outside the kernel support is rejected",
          "[artificial_stress][stepper]") {
  // f = W(r) / W(dx) needs W(dx) > 0. With dx >= the support, 1 / W(dx) = inf and every pair
  // term is inf * (R_i + R_j): NaN accelerations even for a stress-free block. The stepper
  // must either reject that (std::invalid_argument) or stay finite. KNOWN BUG at the time of
  // writing: include/iksph/core/stepper.hpp computes
  // inv_w_dx_ = 1 / W(artificial_stress.spacing(h)) unchecked, so the spacings at and beyond
  // the support fail this test.
  const double dx = 0.01, h = 1.3 * dx;
  const auto mat = iksph::elastic_material<double>::from_young(17e9, 0.14, 2600.0);
  const auto block = iksph::scene::make_block<2>({{0.0, 0.0}, {0.1, 0.1}}, dx, mat.density);
  const double kappa = stabilised_solid::kernel::support_factor;  // support / h
  for (const double dx_over_h : {1 / 1.3, kappa, 5 / 1.3}) {
    iksph::stepper<stabilised_solid>::policies pol{
        .kernel = stabilised_solid::kernel(h),
        .eos = stabilised_solid::eos(mat.bulk_modulus(), mat.density),
        .stress = stabilised_solid::stress_model(mat.shear_modulus()),
        .artificial_stress = iksph::gray_monaghan_swift<2>(0.3, 4, dx_over_h),
    };
    INFO("artificial-stress dx / h = " << dx_over_h << ", kernel support / h = " << kappa);
    bool rejected = false, finite = true;
    try {
      const iksph::stepper<stabilised_solid> s(block.particles, pol);
      for (const auto& a : s.accelerations()) finite = finite && a.allFinite();
    } catch (const std::invalid_argument& e) {
      rejected = true;
      std::printf("artificial stress dx / h = %.3f rejected: %s\n", dx_over_h, e.what());
    }
    CHECK((rejected || finite));
    if (dx_over_h < kappa) CHECK_FALSE(rejected);  // a valid spacing must be accepted
  }
}

namespace {

/// Gray-Monaghan-Swift switchable at run time through the optional `active()` member
/// (stabilisation/concept.hpp), as the app's policy is.
struct switchable_gms {
  using scalar_type = double;
  static constexpr int dimension = 2;
  static constexpr bool enabled = true;
  iksph::gray_monaghan_swift<2> gms{0.3, 4};
  bool on = false;
  [[nodiscard]] tens<2> particle_term(const tens<2>& s, double rho) const {
    return on ? gms.particle_term(s, rho) : tens<2>::Zero();
  }
  [[nodiscard]] double pair_factor(double w) const { return on ? gms.pair_factor(w) : 0.0; }
  [[nodiscard]] double spacing(double h) const { return gms.spacing(h); }
  [[nodiscard]] bool active() const { return on; }
};
static_assert(iksph::ArtificialStress<switchable_gms>);

struct switchable_solid : iksph::presets::elastic_solid<2> {
  using artificial_stress = switchable_gms;
};

/// Positions after `steps` steps of a block stretched by a velocity field (so that tensile
/// stresses, and with them the artificial stress, appear).
template <class Config>
std::vector<iksph::vector_t<double, 2>> stretched_block(
    typename iksph::stepper<Config>::policies pol, int steps) {
  const double dx = 0.01;
  auto block = iksph::scene::make_block<2>({{0.0, 0.0}, {0.2, 0.2}}, dx, 2600.0);
  for (std::size_t i = 0; i < block.particles.size(); ++i)
    block.particles.v[i] =
        iksph::vector_t<double, 2>(2.0 * block.particles.x[i][0], -0.5 * block.particles.x[i][1]);
  iksph::stepper<Config> s(std::move(block.particles), pol);
  for (int k = 0; k < steps; ++k) s.step();
  return {s.particles().x.begin(), s.particles().x.end()};
}

}  // namespace

TEST_CASE("artificial stress switched off at run time (active() false) is the compiled-out step",
          "[artificial_stress][stepper]") {
  // With active() false the stepper takes the sweep of a configuration without the term (the
  // fast clean-row sweep, which is why active() exists: docs/performance.md), and the motion
  // must be that configuration's bit for bit over 50 steps; switched on, the term must change
  // the motion.
  const double h = 1.3 * 0.01;
  const auto mat = iksph::elastic_material<double>::from_young(17e9, 0.14, 2600.0);
  using plain = iksph::presets::elastic_solid<2>;
  const auto x_plain =
      stretched_block<plain>({plain::kernel(h), plain::eos(mat.bulk_modulus(), mat.density),
                              plain::stress_model(mat.shear_modulus())},
                             50);
  auto pol = iksph::stepper<switchable_solid>::policies{
      .kernel = switchable_solid::kernel(h),
      .eos = switchable_solid::eos(mat.bulk_modulus(), mat.density),
      .stress = switchable_solid::stress_model(mat.shear_modulus())};
  pol.artificial_stress.gms = iksph::gray_monaghan_swift<2>(0.3, 4, 1 / 1.3);
  const auto x_off = stretched_block<switchable_solid>(pol, 50);
  pol.artificial_stress.on = true;
  const auto x_on = stretched_block<switchable_solid>(pol, 50);
  REQUIRE(x_off.size() == x_plain.size());
  double diff_off = 0, diff_on = 0;
  for (std::size_t i = 0; i < x_plain.size(); ++i) {
    diff_off = std::max(diff_off, (x_off[i] - x_plain[i]).norm());
    diff_on = std::max(diff_on, (x_on[i] - x_plain[i]).norm());
  }
  std::printf(
      "switchable artificial stress, 50 steps: max |x_off - x| = %.3g m, "
      "max |x_on - x| = %.3g m\n",
      diff_off, diff_on);
  CHECK(diff_off == 0.0);
  CHECK(diff_on > 1e-12);  // positions ~0.1 m: far above round-off (1e-17 m)
}
