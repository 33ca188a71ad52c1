// Contract tests of every smoothing kernel: normalisation, symmetry, support, gradient accuracy.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <tuple>

#include <catch2/catch.hpp>

#include "iksph/kernel/kernels.hpp"

namespace {

using all_kernels =
    std::tuple<iksph::cubic_spline<2>, iksph::cubic_spline<3>, iksph::wendland_c2<2>,
               iksph::wendland_c2<3>, iksph::quintic_spline<2>, iksph::quintic_spline<3>>;

template <class K>
constexpr const char* model_name = "?";
template <>
constexpr const char* model_name<iksph::cubic_spline<2>> = "cubic_spline<2>";
template <>
constexpr const char* model_name<iksph::cubic_spline<3>> = "cubic_spline<3>";
template <>
constexpr const char* model_name<iksph::wendland_c2<2>> = "wendland_c2<2>";
template <>
constexpr const char* model_name<iksph::wendland_c2<3>> = "wendland_c2<3>";
template <>
constexpr const char* model_name<iksph::quintic_spline<2>> = "quintic_spline<2>";
template <>
constexpr const char* model_name<iksph::quintic_spline<3>> = "quintic_spline<3>";

template <class K>
using vec = iksph::vector_t<double, K::dimension>;

template <class K>
using mat = iksph::tensor_t<double, K::dimension>;

/// Smoothing length of the tests, m; not 1 so that the h-scaling of every constant is exercised.
constexpr double test_h = 0.37;

/// Calls `f(x)` for every node x = dx * (i, j[, k]) of a cubic lattice with |i|, |j|, |k| <= n.
template <int Dim, class F>
void for_each_node(int n, double dx, F&& f) {
  iksph::vector_t<double, Dim> x;
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      if constexpr (Dim == 2) {
        x << i * dx, j * dx;
        f(x);
      } else {
        for (int k = -n; k <= n; ++k) {
          x << i * dx, j * dx, k * dx;
          f(x);
        }
      }
    }
  }
}

/// Number of lattice layers that covers the support of `k` with spacing `dx`.
template <class K>
int layers(const K& k, double dx) {
  return static_cast<int>(std::ceil(k.support() / dx)) + 1;
}

/// grad W(x) = gradient_over_r(|x|) x, the gradient with respect to x of W(|x|).
template <class K>
vec<K> gradient(const K& k, const vec<K>& x) {
  return k.gradient_over_r(x.norm()) * x;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("kernel integrates to one", "[kernel]", all_kernels) {
  const TestType k{test_h};
  constexpr int dim = TestType::dimension;
  // The lattice sum of a compactly supported C2 (or smoother) function converges like a high
  // power of dx (Poisson summation), so h/20 in 2D and h/10 in 3D are far below 1e-6.
  const double dx = test_h / (dim == 2 ? 20.0 : 10.0);
  const double dv = std::pow(dx, dim);
  double sum = 0.0;
  for_each_node<dim>(layers(k, dx), dx,
                     [&](const vec<TestType>& x) { sum += k.value(x.norm()) * dv; });
  const double deviation = sum - 1.0;
  std::printf("[kernel] %-18s sum W dV - 1 = % .3e  (dx = h/%g)\n", model_name<TestType>, deviation,
              test_h / dx);
  CAPTURE(deviation);
  CHECK(std::abs(deviation) < 1e-6);
}

TEMPLATE_LIST_TEST_CASE("kernel gradient is odd", "[kernel]", all_kernels) {
  const TestType k{test_h};
  constexpr int dim = TestType::dimension;

  std::mt19937 rng{12345};
  std::uniform_real_distribution<double> coord{-k.support(), k.support()};
  double worst_asymmetry = 0.0;
  for (int sample = 0; sample < 1000; ++sample) {
    vec<TestType> x;
    for (int d = 0; d < dim; ++d) x[d] = coord(rng);
    const vec<TestType> sum = gradient(k, x) + gradient(k, vec<TestType>(-x));
    worst_asymmetry = std::max(worst_asymmetry, sum.norm());
  }

  const double dx = test_h / 1.3;
  vec<TestType> lattice_sum = vec<TestType>::Zero();
  double magnitude = 0.0;
  for_each_node<dim>(layers(k, dx), dx, [&](const vec<TestType>& x) {
    const vec<TestType> g = gradient(k, x);
    lattice_sum += g;
    magnitude += g.norm();
  });
  const double relative = lattice_sum.norm() / magnitude;
  std::printf(
      "[kernel] %-18s max |gradW(x) + gradW(-x)| = %.3e, |sum gradW| / sum |gradW| = %.3e\n",
      model_name<TestType>, worst_asymmetry, relative);
  CAPTURE(worst_asymmetry, relative);
  CHECK(worst_asymmetry == 0.0);
  CHECK(magnitude > 0.0);
  CHECK(relative < 1e-10);
}

TEMPLATE_LIST_TEST_CASE("kernel has compact support", "[kernel]", all_kernels) {
  const TestType k{test_h};
  const double s = k.support();
  REQUIRE(s == Approx(TestType::support_factor * test_h));
  REQUIRE(k.h() == test_h);

  for (const double r :
       {s, std::nextafter(s, 2 * s), 1.5 * s, 10 * s, std::numeric_limits<double>::infinity()}) {
    CAPTURE(r);
    CHECK(k.value(r) == 0.0);
    CHECK(k.gradient_over_r(r) == 0.0);
  }

  constexpr int samples = 1000;
  int wrong_sign = 0;
  for (int i = 0; i < samples; ++i) {
    const double r = s * i / samples;
    if (!(k.value(r) > 0.0) || !(k.gradient_over_r(r) < 0.0)) ++wrong_sign;
  }
  CHECK(wrong_sign == 0);

  const double near = std::nextafter(s, 0.0);
  const double w_near = k.value(s * (1.0 - 1e-6)) / k.value(0.0);
  const double g_near = k.gradient_over_r(s * (1.0 - 1e-6)) / k.gradient_over_r(0.0);
  std::printf("[kernel] %-18s W(0.999999 s) / W(0) = %.3e, gradW/r ratio = %.3e, W(s-) = %.3e\n",
              model_name<TestType>, w_near, g_near, k.value(near));
  CAPTURE(w_near, g_near);
  CHECK(k.value(near) >= 0.0);
  CHECK(w_near < 1e-12);
  CHECK(g_near < 1e-10);
}

TEMPLATE_LIST_TEST_CASE("kernel gradient matches finite differences of the value", "[kernel]",
                        all_kernels) {
  const TestType k{test_h};
  // Central differences with step d err by d^2/6 |W'''| (truncation) plus eps |W| / d (rounding).
  // With d = 1e-4 h, and |W'''| h^2 and |W| h of the order of ten times max |W'|, both terms stay
  // below ~1e-8 max |W'|, so a tolerance of 1e-6 max |W'| leaves a margin of about 100.
  const double d = 1e-4 * test_h;
  // Samples at s * i / 600 fall exactly on the knots q = 1, 2, where a jump in W would show.
  constexpr int samples = 600;
  double max_slope = 0.0;
  double max_error = 0.0;
  for (int i = 1; i < samples; ++i) {
    const double r = k.support() * i / samples;
    const double analytic = k.gradient_over_r(r) * r;
    const double numeric = (k.value(r + d) - k.value(r - d)) / (2.0 * d);
    max_slope = std::max(max_slope, std::abs(analytic));
    max_error = std::max(max_error, std::abs(analytic - numeric));
  }
  const double relative = max_error / max_slope;
  std::printf("[kernel] %-18s max |dW/dr - central difference| / max |dW/dr| = %.3e\n",
              model_name<TestType>, relative);
  CAPTURE(relative);
  CHECK(relative < 1e-6);
}

TEMPLATE_LIST_TEST_CASE("kernel gradient over r is finite at the origin", "[kernel]", all_kernels) {
  const TestType k{test_h};
  const double at_zero = k.gradient_over_r(0.0);
  const double at_tiny = k.gradient_over_r(1e-12 * test_h);
  std::printf("[kernel] %-18s gradW/r at r = 0: %.6e, at r = 1e-12 h: %.6e (1/m^%d)\n",
              model_name<TestType>, at_zero, at_tiny, TestType::dimension + 2);
  CHECK(std::isfinite(at_zero));
  CHECK(std::isfinite(at_tiny));
  CHECK(at_zero < 0.0);
  // (1/r) dW/dr = g(0) (1 + O(q)) near the origin, so at q = 1e-12 they agree to about 1e-12.
  CHECK(at_tiny == Approx(at_zero).epsilon(1e-10));
  CHECK(std::isfinite(k.value(0.0)));
}

/// max |sum_j V_j (x_j - x_i) (x) grad_i W_ij - I| for x_i = 0 on a square lattice of spacing dx,
/// with grad_i W_ij = gradient_over_r(r_ij) (x_i - x_j).
template <class K>
double first_moment_error(double h_over_dx) {
  constexpr int dim = K::dimension;
  const double dx = 0.01;
  const K k{h_over_dx * dx};
  const double dv = std::pow(dx, dim);
  mat<K> moment = mat<K>::Zero();
  for_each_node<dim>(layers(k, dx), dx, [&](const vec<K>& xj) {
    const vec<K> grad_i = k.gradient_over_r(xj.norm()) * vec<K>(-xj);
    moment += dv * xj * grad_i.transpose();
  });
  return (moment - mat<K>::Identity()).cwiseAbs().maxCoeff();
}

/// Regression bound on the lattice first-moment error at h = 1.3 dx, about twice the measured
/// value.
template <class K>
constexpr double first_moment_bound_h13 = 0.0;
template <>
constexpr double first_moment_bound_h13<iksph::cubic_spline<2>> = 2e-2;
template <>
constexpr double first_moment_bound_h13<iksph::cubic_spline<3>> = 2e-2;
template <>
constexpr double first_moment_bound_h13<iksph::wendland_c2<2>> = 5e-2;
template <>
constexpr double first_moment_bound_h13<iksph::wendland_c2<3>> = 5e-2;
template <>
constexpr double first_moment_bound_h13<iksph::quintic_spline<2>> = 1.5e-3;
template <>
constexpr double first_moment_bound_h13<iksph::quintic_spline<3>> = 1.5e-3;

TEMPLATE_LIST_TEST_CASE("kernel gradient has unit first moment on a lattice", "[kernel]",
                        all_kernels) {
  // The continuum identity int (y (x) -grad W(y)) dy = I holds exactly; its lattice sum does not.
  // At h = 1.3 dx the uncorrected sum misses I by about 1e-2 (cubic, Wendland C2) and 1e-4..1e-3
  // (quintic), which is what kernel gradient correction repairs, so that case is a regression
  // bound; the 1e-4 linear-consistency tolerance is checked where the lattice resolves the kernel.
  const double coarse = first_moment_error<TestType>(1.3);
  const double fine = first_moment_error<TestType>(6.0);
  std::printf(
      "[kernel] %-18s max |sum V (xj - xi) (x) gradW - I| = %.3e at h = 1.3 dx, %.3e at h = 6 dx\n",
      model_name<TestType>, coarse, fine);
  CAPTURE(coarse, fine);
  CHECK(coarse < first_moment_bound_h13<TestType>);
  CHECK(fine < 1e-4);
}

TEMPLATE_LIST_TEST_CASE("kernel rejects invalid smoothing lengths", "[kernel]", all_kernels) {
  for (const double h :
       {0.0, -0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
        std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
    CAPTURE(h);
    REQUIRE_THROWS_AS(TestType{h}, std::invalid_argument);
    REQUIRE_THROWS_WITH(TestType{h}, Catch::Contains("h") && Catch::Contains("0 < h"));
  }
  REQUIRE_NOTHROW(TestType{std::numeric_limits<double>::min()});
}

TEST_CASE("kernels work with float and in constant expressions", "[kernel]") {
  static_assert(iksph::Kernel<iksph::cubic_spline<3, float>>);
  static_assert(iksph::Kernel<iksph::wendland_c2<2, float>>);
  static_assert(iksph::Kernel<iksph::quintic_spline<3, long double>>);
  static_assert(!iksph::Kernel<double>);

  constexpr iksph::wendland_c2<3, float> k{0.5f};
  static_assert(k.support() == 1.0f);
  static_assert(k.value(1.0f) == 0.0f);
  static_assert(k.value(0.0f) > 0.0f);
  static_assert(k.gradient_over_r(0.0f) < 0.0f);
  CHECK(k.h() == 0.5f);
}
