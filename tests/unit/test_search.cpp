// Unit tests of the neighbour searches: cell_list must equal brute_force exactly.
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#if defined(_OPENMP)
#include <omp.h>
#endif

#include "iksph/base/neighbour_list.hpp"
#include "iksph/search/brute_force.hpp"
#include "iksph/search/cell_list.hpp"
#include "iksph/search/concept.hpp"

namespace {

using iksph::index_type;
using iksph::neighbour_list;

template <int Dim, class Scalar = double>
using points = std::vector<iksph::vector_t<Scalar, Dim>>;

// Every row sorted strictly ascending, in range and without its own index.
void check_rows(const neighbour_list& nl, std::size_t n_query, std::size_t n) {
  REQUIRE(nl.size() == n_query);
  REQUIRE(nl.offsets.front() == 0);
  REQUIRE(nl.offsets.back() == nl.pair_count());
  for (index_type i = 0; i < n_query; ++i) {
    const auto row = nl(i);
    bool ok = true;
    for (std::size_t k = 0; k < row.size(); ++k) {
      ok = ok && row[k] != i && row[k] < n && (k == 0 || row[k - 1] < row[k]);
    }
    INFO("row " << i);
    REQUIRE(ok);
  }
}

// Builds both searches, requires identical CSR, checks buffer reuse; returns pairs.
template <int Dim, class Scalar = double>
std::size_t compare(const char* label, const points<Dim, Scalar>& x, std::size_t n_query,
                    Scalar radius) {
  neighbour_list ref;
  neighbour_list got;
  iksph::brute_force<Dim, Scalar>{}.build(x, n_query, radius, ref);
  iksph::cell_list<Dim, Scalar> cells;
  cells.build(x, n_query, radius, got);
  REQUIRE(got.offsets == ref.offsets);
  REQUIRE(got.indices == ref.indices);
  check_rows(got, n_query, x.size());

  std::vector<index_type> perm(cells.order().begin(), cells.order().end());
  std::sort(perm.begin(), perm.end());
  std::vector<index_type> identity(x.size());
  std::iota(identity.begin(), identity.end(), index_type{0});
  REQUIRE(perm == identity);
  REQUIRE(cells.cell_count() <= 4 * x.size() + 16);
  REQUIRE(cells.cell_size() >= static_cast<double>(radius));

  const index_type* order_data = cells.order().data();
  const index_type* index_data = got.indices.data();
  cells.build(x, n_query, radius, got);
  REQUIRE(got == ref);
  REQUIRE(cells.order().data() == order_data);
  REQUIRE(got.indices.data() == index_data);

  std::printf("[search] %dD %-26s n=%5zu n_query=%5zu radius=%-10.4g pairs=%8zu cells=%zu\n", Dim,
              label, x.size(), n_query, static_cast<double>(radius), got.pair_count(),
              cells.cell_count());
  return got.pair_count();
}

template <int Dim, class Scalar = double>
points<Dim, Scalar> random_points(std::size_t n, double lo, double hi, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  points<Dim, Scalar> x(n);
  for (auto& p : x) {
    for (int d = 0; d < Dim; ++d) {
      p[d] = static_cast<Scalar>(u(rng));
    }
  }
  return x;
}

// side^Dim lattice with spacing dx starting at origin, first axis fastest.
template <int Dim>
points<Dim> lattice(int side, double dx, double origin = 0.0) {
  points<Dim> x;
  const int count = Dim == 2 ? side * side : side * side * side;
  for (int k = 0; k < count; ++k) {
    iksph::vector_t<double, Dim> p;
    int rest = k;
    for (int d = 0; d < Dim; ++d) {
      p[d] = origin + (rest % side) * dx;
      rest /= side;
    }
    x.push_back(p);
  }
  return x;
}

template <int Dim>
double random_radius(std::size_t n, double wanted_neighbours) {
  const double pi = 3.141592653589793;
  return Dim == 2 ? std::sqrt(wanted_neighbours / (pi * n))
                  : std::cbrt(wanted_neighbours / (4.0 / 3.0 * pi * n));
}

template <int Dim>
void run_geometries() {
  SECTION("random sets") {
    for (std::size_t n : {1u, 2u, 37u, 500u, 5000u}) {
      const auto x = random_points<Dim>(n, 0.0, 1.0, 12345u + static_cast<unsigned>(n));
      compare<Dim>("random", x, n, random_radius<Dim>(n, 30.0));
    }
  }
  SECTION("lattice, radius 2.6 dx and exactly k dx") {
    const int side = Dim == 2 ? 30 : 12;
    for (double dx : {0.1, 0.125}) {
      const auto x = lattice<Dim>(side, dx);
      compare<Dim>("lattice 2.6 dx", x, x.size(), 2.6 * dx);
      for (int k = 1; k <= 3; ++k) {
        compare<Dim>("lattice k dx", x, x.size(), k * dx);
      }
    }
  }
  SECTION("lattice points exactly on cell edges") {
    const double radius = 0.3;
    const double h = radius * (1.0 + iksph::cell_list<Dim>::cell_margin);
    for (int m : {1, 2, 3, 4}) {
      const auto x = lattice<Dim>(Dim == 2 ? 25 : 10, h / m);
      iksph::cell_list<Dim> probe;
      neighbour_list scratch;
      probe.build(x, x.size(), radius, scratch);
      REQUIRE(probe.cell_size() == h);
      compare<Dim>("lattice on cell edges", x, x.size(), radius);
      compare<Dim>("lattice on edges, r = dx", x, x.size(), h / m);
    }
  }
  SECTION("domain corners, faces and interior") {
    auto x = random_points<Dim>(300, 0.0, 1.0, 7u);
    for (const auto& c : lattice<Dim>(2, 1.0)) {
      x.push_back(c);
    }
    for (const auto& c : lattice<Dim>(3, 0.5)) {
      x.push_back(c);
    }
    for (double r : {0.5, 1.0, 1.0000001, 0.2}) {
      compare<Dim>("corners", x, x.size(), r);
    }
  }
  SECTION("query subset: boundary particles are neighbours only") {
    const auto x = random_points<Dim>(2000, -1.0, 1.0, 99u);
    const double r = 2.0 * random_radius<Dim>(2000, 30.0);
    compare<Dim>("n_query = n / 2", x, 1000, r);
    compare<Dim>("n_query = 1", x, 1, r);
    compare<Dim>("n_query = 0", x, 0, r);
  }
  SECTION("clustered points") {
    std::mt19937 rng(2024u);
    std::normal_distribution<double> g(0.0, 1e-3);
    auto x = random_points<Dim>(500, 0.0, 1.0, 5u);
    for (int c = 0; c < 4; ++c) {
      const auto centre = random_points<Dim>(1, 0.1, 0.9, 11u + c)[0];
      for (int k = 0; k < 300; ++k) {
        auto p = centre;
        for (int d = 0; d < Dim; ++d) {
          p[d] += g(rng);
        }
        x.push_back(p);
      }
    }
    compare<Dim>("clustered", x, x.size(), 0.05);
    compare<Dim>("clustered, tiny radius", x, x.size(), 2e-4);
  }
  SECTION("far from the origin (1e6 m)") {
    const auto x = random_points<Dim>(2000, 1e6, 1e6 + 1.0, 3u);
    compare<Dim>("offset 1e6 random", x, x.size(), random_radius<Dim>(2000, 30.0));
    const auto grid = lattice<Dim>(Dim == 2 ? 20 : 8, 0.125, 1e6);
    compare<Dim>("offset 1e6 lattice", grid, grid.size(), 0.25);
    compare<Dim>("offset 1e6 lattice 2.6 dx", grid, grid.size(), 2.6 * 0.125);
  }
  SECTION("all-identical points, a single point, no point") {
    points<Dim> same(50, iksph::vector_t<double, Dim>::Constant(1.5));
    REQUIRE(compare<Dim>("identical", same, same.size(), 0.1) == 50u * 49u);
    const points<Dim> one(1, iksph::vector_t<double, Dim>::Constant(-2.0));
    REQUIRE(compare<Dim>("single", one, 1, 0.1) == 0u);
    REQUIRE(compare<Dim>("empty", points<Dim>{}, 0, 0.1) == 0u);
  }
  SECTION("degenerate box: points on a line") {
    points<Dim> line;
    for (int k = 0; k < 1000; ++k) {
      iksph::vector_t<double, Dim> p = iksph::vector_t<double, Dim>::Zero();
      p[0] = 0.01 * k;
      line.push_back(p);
      line.push_back(iksph::vector_t<double, Dim>::Constant(0.003 * k));
    }
    compare<Dim>("line", line, line.size(), 0.025);
  }
  SECTION("sparse, widely spread: cell count capped") {
    auto x = random_points<Dim>(1000, 0.0, 1e6, 17u);
    const auto near = random_points<Dim>(1000, 0.0, 0.5, 18u);
    for (std::size_t k = 0; k < x.size(); k += 2) {
      x[k + 1] = x[k] + near[k];
    }
    compare<Dim>("sparse 1e6 box", x, x.size(), 1.0);
  }
}

// Count of lattice neighbours with 0 < |k| < 2.6 (in units of dx).
template <int Dim>
void check_interior_count(int side, std::size_t expected) {
  const double dx = 0.1;
  const auto x = lattice<Dim>(side, dx);
  neighbour_list nl;
  iksph::cell_list<Dim>{}.build(x, x.size(), 2.6 * dx, nl);
  std::size_t interior = 0;
  for (index_type i = 0; i < x.size(); ++i) {
    bool inside = true;
    int rest = static_cast<int>(i);
    for (int d = 0; d < Dim; ++d) {
      const int c = rest % side;
      rest /= side;
      inside = inside && c >= 3 && c < side - 3;
    }
    if (inside) {
      ++interior;
      REQUIRE(nl(i).size() == expected);
    }
  }
  REQUIRE(interior > 0);
  std::printf("[search] %dD lattice interior at 2.6 dx: %zu neighbours on %zu interior points\n",
              Dim, expected, interior);
}

}  // namespace

TEST_CASE("cell_list equals brute_force in 2D", "[search]") { run_geometries<2>(); }

TEST_CASE("cell_list equals brute_force in 3D", "[search]") { run_geometries<3>(); }

TEST_CASE("cell_list equals brute_force in single precision", "[search]") {
  const auto x = random_points<3, float>(1500, 1000.0, 1001.0, 4u);
  compare<3, float>("float, offset 1e3", x, x.size(), 0.1f);
}

TEST_CASE("cell_list equals brute_force at extreme magnitudes", "[search]") {
  auto x = random_points<2>(200, -1.0, 1.0, 8u);
  x.push_back(iksph::vector_t<double, 2>(1e308, -1e308));
  x.push_back(iksph::vector_t<double, 2>(-1e308, 1e308));
  compare<2>("extent overflows", x, x.size(), 0.2);
  compare<2>("radius^2 overflows", x, x.size(), 1e200);
  compare<2>("radius near max", x, x.size(), 1.7e308);
  const auto tiny = random_points<2>(200, 0.0, 1e-300, 9u);
  compare<2>("tiny radius", tiny, tiny.size(), 1e-301);
  compare<2>("subnormal radius", tiny, tiny.size(), 5e-324);
}

TEST_CASE("lattice interior neighbour counts at 2.6 dx", "[search]") {
  // 2D: k with |k|^2 in {1, 2, 4, 5}: 4 + 4 + 4 + 8 = 20 (21 including self).
  check_interior_count<2>(30, 20);
  // 3D: |k|^2 in {1, ..., 6}: 6 + 12 + 8 + 6 + 24 + 24 = 80 (81 including self).
  check_interior_count<3>(12, 80);
}

#if defined(_OPENMP)
TEST_CASE("cell_list result does not depend on the thread count", "[search]") {
  const auto x = random_points<3>(4000, 0.0, 1.0, 77u);
  const double r = random_radius<3>(4000, 40.0);
  neighbour_list one;
  neighbour_list many;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  iksph::cell_list<3>{}.build(x, x.size(), r, one);
  omp_set_num_threads(std::max(threads, 2));
  iksph::cell_list<3>{}.build(x, x.size(), r, many);
  omp_set_num_threads(threads);
  REQUIRE(one == many);
}
#endif

TEST_CASE("searches reject bad arguments with the field name", "[search]") {
  const points<2> x = lattice<2>(4, 1.0);
  neighbour_list nl;
  const auto expect_invalid = [&](auto&& search, std::size_t n_query, double radius,
                                  const points<2>& pts, const std::string& field) {
    try {
      search.build(pts, n_query, radius, nl);
      FAIL("no exception for " << field);
    } catch (const std::invalid_argument& e) {
      REQUIRE_THAT(e.what(), Catch::Matchers::Contains(field));
    }
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double bad : {0.0, -1.0, nan, inf, -inf}) {
    expect_invalid(iksph::brute_force<2>{}, x.size(), bad, x, "radius");
    expect_invalid(iksph::cell_list<2>{}, x.size(), bad, x, "radius");
  }
  points<2> broken = x;
  broken[5][1] = nan;
  expect_invalid(iksph::brute_force<2>{}, x.size(), 1.0, broken, "x");
  expect_invalid(iksph::cell_list<2>{}, x.size(), 1.0, broken, "x");
  broken[5][1] = inf;
  expect_invalid(iksph::cell_list<2>{}, x.size(), 1.0, broken, "x[5]");
  expect_invalid(iksph::cell_list<2>{}, x.size() + 1, 1.0, x, "n_query");
}
