// Jaumann hypoelasticity: the deviatoric rate for stretching, plane-strain sigma_zz, spin terms,
// frame indifference, and a rigid rotation integrated with the stepper's forward Euler update.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "iksph/base/material.hpp"
#include "iksph/stress/jaumann_hypoelastic.hpp"

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

template <int D>
using tens = iksph::tensor_t<double, D>;

/// The paper's rock: E = 17 GPa, nu = 0.14, rho0 = 2600 kg/m^3.
const auto rock = iksph::elastic_material<double>::from_young(17e9, 0.14, 2600.0);

/// 2 G (D - tr(D)/3 I), written independently of the model.
template <int D>
tens<D> two_g_dev(const tens<D>& l, double g) {
  const tens<D> d = (l + l.transpose()) / 2;
  return 2 * g * (d - d.trace() / 3 * tens<D>::Identity());
}

/// Forward-Euler integration tau += dt rate(L, tau), as stepper::advance_particle does, with a
/// constant L over n steps; returns tau (and tau_zz in 2D through `zz`).
template <int D>
tens<D> integrate(const iksph::jaumann_hypoelastic<D>& m, const tens<D>& l, tens<D> tau, double& zz,
                  double dt, int n) {
  for (int k = 0; k < n; ++k) {
    const auto r = m.rate(l, tau, zz);
    tau += dt * r.in_plane;
    zz += dt * r.zz;
  }
  return tau;
}

/// Bound on |tau_Euler - tau_exact|_F for forward Euler on tau' = W tau - tau W over n steps of
/// dt with spin rate w. ad_W is skew-adjoint in the Frobenius product, its eigenvalues are
/// i {0, +-w, +-2w}, so each mode is multiplied by (1 + i lambda dt)^n instead of
/// exp(i lambda n dt): the error is at most max over lambda of that difference times |tau0|_F.
double euler_rotation_bound(double w, double dt, int n, double tau_norm, int max_multiple) {
  double worst = 0;
  for (int m = 1; m <= max_multiple; ++m) {
    const double lam = m * w;
    const std::complex<double> euler = std::pow(std::complex<double>(1, lam * dt), n);
    const std::complex<double> exact = std::exp(std::complex<double>(0, lam * dt * n));
    worst = std::max(worst, std::abs(euler - exact));
  }
  return worst * tau_norm;
}

}  // namespace

TEST_CASE("jaumann: stretching rates are 2 G dev(D), and tau_zz_dot = -2 G tr(D) / 3 in 2D",
          "[stress]") {
  const double g = rock.shear_modulus();
  const iksph::jaumann_hypoelastic<2> m2(g);
  CHECK(m2.shear_modulus() == g);
  // Velocity gradients of 1e-3 1/s: simple shear, pure shear, uniaxial strain, and a general one.
  tens<2> shear, pure, uniax, general;
  shear << 0, 1e-3, 0, 0;
  pure << 1e-3, 0, 0, -1e-3;
  uniax << 1e-3, 0, 0, 0;
  general << 3e-4, -7e-4, 2e-4, -1e-4;
  for (const tens<2>& l : {shear, pure, uniax, general}) {
    // From a stress-free state the spin terms vanish. 2 G dev(D) is rebuilt here with the same
    // operations in a different order: a few ulp of 2 G |L| (8 eps).
    const auto r = m2.rate(l, tens<2>::Zero(), 0.0);
    CHECK((r.in_plane - two_g_dev<2>(l, g)).norm() <= 8 * eps * 2 * g * l.norm());
    CHECK(std::abs(r.zz + 2 * g * l.trace() / 3) <= 8 * eps * 2 * g * l.norm());
    // The rate is a 3D deviator: in-plane trace + zz = 0 to rounding.
    CHECK(std::abs(r.in_plane.trace() + r.zz) <= 8 * eps * 2 * g * l.norm());
  }
  // Pure shear is isochoric: no out-of-plane rate at all.
  CHECK(m2.rate(pure, tens<2>::Zero(), 0.0).zz == 0.0);

  const iksph::jaumann_hypoelastic<3> m3(g);
  tens<3> l3;
  l3 << 1e-3, 2e-4, -3e-4, 5e-4, -2e-4, 1e-4, 0, 7e-4, 4e-4;
  const auto r3 = m3.rate(l3, tens<3>::Zero(), 0.0);
  CHECK((r3.in_plane - two_g_dev<3>(l3, g)).norm() <= 8 * eps * 2 * g * l3.norm());
  CHECK(r3.zz == 0.0);
}

TEST_CASE("jaumann: a small plane-strain deformation gives sigma_zz = nu (sigma_xx + sigma_yy)",
          "[stress]") {
  // Integrate tau with L constant (no spin, so the update is a plain sum) to a strain of 1e-4
  // and combine with p = -K tr(eps) (the linear EOS to first order).
  for (const double nu : {0.14, 0.3975, -0.2}) {
    const auto mat = iksph::elastic_material<double>::from_young(17e9, nu, 2600.0);
    const double k = mat.bulk_modulus(), g = mat.shear_modulus();
    const iksph::jaumann_hypoelastic<2> m(g);
    tens<2> uniax, biax;
    uniax << 1, 0, 0, 0;
    biax << 0.7, 0.4, 0.4, -1.3;
    for (const tens<2>& dir : {uniax, biax}) {
      const int n = 100;
      const double t = 1.0, dt = t / n;
      const tens<2> l = 1e-4 * dir / t;  // symmetric: D = L, W = 0
      double tau_zz = 0;
      const tens<2> tau = integrate<2>(m, l, tens<2>::Zero(), tau_zz, dt, n);
      const tens<2> strain = l * t;
      const double p = -k * strain.trace();
      const tens<2> sigma = tau - p * tens<2>::Identity();
      const double szz = tau_zz - p;
      // 100 additions of equal terms: relative rounding ~ 100 eps = 2e-14; the identity
      // nu (2K + 2G/3) = K - 2G/3 holds exactly in real numbers, so 1e-12 relative is 50x
      // the rounding budget.
      const double lhs = szz, rhs = nu * (sigma(0, 0) + sigma(1, 1));
      std::printf(
          "jaumann plane strain nu = %.4f: sigma_zz = %.6e Pa, nu (sxx + syy) = %.6e Pa, "
          "rel diff %.2e\n",
          nu, lhs, rhs, std::abs(lhs - rhs) / std::abs(rhs));
      CHECK(std::abs(lhs - rhs) <= 1e-12 * std::abs(rhs));
      // Hooke's law of plane strain: sigma = lambda tr(eps) I + 2 G eps.
      const double lambda = k - 2 * g / 3;
      const tens<2> hooke = lambda * strain.trace() * tens<2>::Identity() + 2 * g * strain;
      CHECK((sigma - hooke).norm() <= 1e-12 * hooke.norm());
    }
  }
}

TEST_CASE("jaumann: for a pure spin the rate is Omega tau - tau Omega", "[stress]") {
  const double g = rock.shear_modulus();
  {
    const iksph::jaumann_hypoelastic<2> m(g);
    tens<2> w, tau;
    w << 0, -0.3, 0.3, 0;  // v = Omega x: rigid rotation at 0.3 rad/s
    tau << 4e6, -1.5e6, -1.5e6, -2e6;
    const auto r = m.rate(w, tau, 7e5);
    const tens<2> expected = w * tau - tau * w;
    // D = 0 exactly for an antisymmetric L; the spin products agree to a few ulp of |W||tau|.
    CHECK((r.in_plane - expected).norm() <= 8 * eps * w.norm() * tau.norm());
    CHECK(r.zz == 0.0);  // no spin out of plane, no volume change
    // The commutator keeps the trace: d/dt tr(tau) = 0.
    CHECK(std::abs(r.in_plane.trace()) <= 8 * eps * w.norm() * tau.norm());
  }
  {
    const iksph::jaumann_hypoelastic<3> m(g);
    tens<3> w, tau;
    w << 0, -0.2, 0.5, 0.2, 0, -0.1, -0.5, 0.1, 0;
    tau << 3e6, 1e6, -2e6, 1e6, -1e6, 5e5, -2e6, 5e5, -2e6;
    const auto r = m.rate(w, tau, 0.0);
    CHECK((r.in_plane - (w * tau - tau * w)).norm() <= 8 * eps * w.norm() * tau.norm());
    CHECK(std::abs(r.in_plane.trace()) <= 8 * eps * w.norm() * tau.norm());
  }
}

TEST_CASE("jaumann: the rate is frame indifferent (3D)", "[stress]") {
  // For a fixed rotation Q: rate(Q L Q^T, Q tau Q^T) = Q rate(L, tau) Q^T.
  const iksph::jaumann_hypoelastic<3> m(rock.shear_modulus());
  tens<3> l, tau;
  l << 1e-3, 2e-4, -3e-4, 5e-4, -2e-4, 1e-4, -6e-4, 7e-4, 4e-4;
  tau << 3e6, 1e6, -2e6, 1e6, -1e6, 5e5, -2e6, 5e5, -2e6;
  const tens<3> q = Eigen::AngleAxisd(0.83, Eigen::Vector3d(1, -2, 0.5).normalized()).matrix();
  const auto r = m.rate(l, tau, 0.0).in_plane;
  const auto rq = m.rate(q * l * q.transpose(), q * tau * q.transpose(), 0.0).in_plane;
  // Each side is a handful of 3x3 products: rounding of order 50 eps of the largest term.
  const double scale = 2 * m.shear_modulus() * l.norm() + 2 * l.norm() * tau.norm();
  CHECK((rq - q * r * q.transpose()).norm() <= 50 * eps * scale);
}

TEST_CASE("jaumann: integrating a rigid rotation through 90 degrees rotates tau", "[stress]") {
  const double g = rock.shear_modulus();
  const double w = 2.0;                       // spin rate, rad/s
  const double angle = std::numbers::pi / 2;  // total rotation
  const int n = 20000;                        // steps
  const double dt = angle / w / n;

  SECTION("2D") {
    const iksph::jaumann_hypoelastic<2> m(g);
    tens<2> l, tau0;
    l << 0, -w, w, 0;
    tau0 << 4e6, -1.5e6, -1.5e6, -2e6;
    double zz = -tau0.trace();
    const double zz0 = zz;
    const tens<2> tau = integrate<2>(m, l, tau0, zz, dt, n);
    const tens<2> rot = Eigen::Rotation2Dd(angle).toRotationMatrix();
    const tens<2> exact = rot * tau0 * rot.transpose();
    // In 2D the deviatoric part (a, b) = ((xx - yy)/2, xy) obeys (a + ib)' = 2iw (a + ib), and
    // Euler multiplies it by (1 + 2iw dt) per step: radius growth (1 + 4 w^2 dt^2)^(n/2) - 1,
    // about pi^2 / (2n) = 2.5e-4 here. The mean stress is untouched.
    const double growth = std::pow(1 + 4 * w * w * dt * dt, n / 2.0) - 1;
    Eigen::SelfAdjointEigenSolver<tens<2>> e0(tau0), e1(tau);
    const double r0 = (e0.eigenvalues()[1] - e0.eigenvalues()[0]) / 2;
    const double r1 = (e1.eigenvalues()[1] - e1.eigenvalues()[0]) / 2;
    const double mean_change = std::abs(tau.trace() - tau0.trace()) / 2;
    const double dev_norm = (tau0 - tau0.trace() / 2 * tens<2>::Identity()).norm();
    const double bound = euler_rotation_bound(w, dt, n, dev_norm, 2);
    const double err = (tau - exact).norm();
    std::printf(
        "jaumann 2D rotation 90 deg, %d steps: principal radius growth %.4e (predicted "
        "%.4e), mean change %.2e Pa, |tau - R tau0 R^T| = %.4e Pa (bound %.4e Pa)\n",
        n, r1 / r0 - 1, growth, mean_change, err, bound);
    // Radius growth is exactly the Euler factor up to rounding (n steps, ~n eps = 4e-12).
    CHECK(std::abs((r1 / r0 - 1) - growth) <= 1e-3 * growth);
    // Mean stress: only rounding, ~ n eps |tau|.
    CHECK(mean_change <= n * eps * tau0.norm());
    // Principal values preserved within the Euler amplitude error (1e-4 Pa of rounding: n = 2e4
    // updates of ~eps |tau| = 1e-9 Pa each).
    for (int k = 0; k < 2; ++k)
      CHECK(std::abs(e1.eigenvalues()[k] - e0.eigenvalues()[k]) <= 1.01 * growth * r0 + 1e-4);
    CHECK(err <= bound * 1.001 + 1e-4);
    // The bound is the actual error here (only the 2w mode): not a loose estimate.
    CHECK(err >= 0.99 * bound);
    CHECK(zz == zz0);  // no out-of-plane rate under pure spin
  }

  SECTION("3D") {
    const iksph::jaumann_hypoelastic<3> m(g);
    const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, -2).normalized();
    tens<3> l;  // L = w [axis]_x, so v = w axis x x
    l << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
    l *= w;
    tens<3> tau0;
    tau0 << 3e6, 1e6, -2e6, 1e6, -1e6, 5e5, -2e6, 5e5, -2e6;
    double zz = 0;
    const tens<3> tau = integrate<3>(m, l, tau0, zz, dt, n);
    const tens<3> rot = Eigen::AngleAxisd(angle, axis).matrix();
    const tens<3> exact = rot * tau0 * rot.transpose();
    Eigen::SelfAdjointEigenSolver<tens<3>> e0(tau0), e1(tau);
    const double dev_norm = (tau0 - tau0.trace() / 3 * tens<3>::Identity()).norm();
    const double bound = euler_rotation_bound(w, dt, n, dev_norm, 2);
    const double err = (tau - exact).norm();
    double worst_eig = 0;
    for (int k = 0; k < 3; ++k)
      worst_eig = std::max(worst_eig, std::abs(e1.eigenvalues()[k] - e0.eigenvalues()[k]));
    std::printf(
        "jaumann 3D rotation 90 deg about (1,2,-2)/3, %d steps: max principal change "
        "%.4e Pa (%.2e relative), |tau - R tau0 R^T| = %.4e Pa (bound %.4e Pa)\n",
        n, worst_eig, worst_eig / tau0.norm(), err, bound);
    // Weyl: each eigenvalue moves by at most |tau - exact|_2 <= |tau - exact|_F <= bound.
    // 1e-4 Pa absorbs rounding: n = 2e4 updates of ~eps |tau| = 1e-9 Pa each, 2e-5 Pa at worst.
    CHECK(err <= bound * 1.001 + 1e-4);
    CHECK(worst_eig <= bound * 1.001 + 1e-4);
    CHECK(std::abs(tau.trace() - tau0.trace()) <= n * eps * tau0.norm());
    // And the error really is Euler's, not something bigger: within the bound, above a tenth.
    CHECK(err >= 0.1 * bound);
  }
}

TEST_CASE("jaumann: constructor rejects a bad G, naming it", "[stress]") {
  for (const double g : {0.0, -1.0, std::nan(""), HUGE_VAL}) {
    try {
      const iksph::jaumann_hypoelastic<2> m(g);
      FAIL_CHECK("no throw for G = " << g << " (constructed with G = " << m.shear_modulus() << ")");
    } catch (const std::invalid_argument& e) {
      CHECK(std::string(e.what()).find("'G'") != std::string::npos);
    }
  }
}
