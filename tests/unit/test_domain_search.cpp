// Particle Domain Searching (paper Sect. 4.1): scene::mark_domain marks the particles near a
// well and near hydraulic and natural fracture segments, and sets their states.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "iksph/base/state.hpp"
#include "iksph/scene/block.hpp"
#include "iksph/scene/fracture_network.hpp"

#include "support/throws.hpp"

namespace {

using vec2 = iksph::vector_t<double, 2>;
using iksph::scene::mark_kind;

constexpr double deg = std::numbers::pi / 180;

using iksph::testing::require_throws_naming;

/// Exact distance from p to the segment ab, m.
double segment_distance(const vec2& p, const iksph::scene::segment<double>& s) {
  const vec2 ab = s.b - s.a;
  const double t = std::clamp((p - s.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (s.a + t * ab)).norm();
}

/// Distance from p to the well: 0 inside the disc, else to the circle, m.
double well_distance(const vec2& p, const iksph::scene::well<double>& w) {
  return std::max(0.0, (p - w.centre).norm() - w.radius);
}

/// 1 m x 1 m block, dx = 0.01 (100 x 100 particles).
iksph::scene::lattice_block<2, double> unit_plate() {
  return iksph::scene::make_block<2>({vec2(0, 0), vec2(1, 1)}, 0.01, 2600.0);
}

/// The HF-NF model of METHOD.md, shifted to the plate centre (0.5, 0.5): a well of radius
/// 0.02 m, hydraulic fractures along x from the well to +-0.12 m, natural fractures 0.2 m long
/// centred at +-0.25 m and inclined `theta` to the x axis.
iksph::scene::fracture_network<double> hf_nf_network(double theta) {
  const vec2 c(0.5, 0.5);
  iksph::scene::fracture_network<double> net;
  net.wells.push_back({c, 0.02});
  net.hydraulic.push_back({c + vec2(0.02, 0), c + vec2(0.12, 0)});
  net.hydraulic.push_back({c - vec2(0.02, 0), c - vec2(0.12, 0)});
  const vec2 half = 0.1 * vec2(std::cos(theta), std::sin(theta));
  for (const double sx : {0.25, -0.25}) {
    const vec2 m = c + vec2(sx, 0);
    net.natural.push_back({m - half, m + half});
  }
  return net;
}

/// Distance of p to the primitive a mark refers to, m.
double mark_distance(const vec2& p, const iksph::scene::fracture_network<double>& net, mark_kind k,
                     std::int32_t idx) {
  const auto u = static_cast<std::size_t>(idx);
  switch (k) {
    case mark_kind::well:
      return well_distance(p, net.wells.at(u));
    case mark_kind::hydraulic:
      return segment_distance(p, net.hydraulic.at(u));
    case mark_kind::natural:
      return segment_distance(p, net.natural.at(u));
    case mark_kind::none:
      break;
  }
  return HUGE_VAL;
}

constexpr auto st_intact = static_cast<std::uint8_t>(iksph::particle_state::intact);
constexpr auto st_damaged = static_cast<std::uint8_t>(iksph::particle_state::damaged);
constexpr auto st_water = static_cast<std::uint8_t>(iksph::particle_state::water);

}  // namespace

TEST_CASE("mark_domain: marks exactly the particles near the well and fracture segments",
          "[domain]") {
  const double dx = 0.01;
  // Search radius d = 1.5 dx (a band about three particles wide) and search points every dx/2.
  for (const double theta : {30 * deg, 50 * deg, 90 * deg}) {
    for (const double spacing : {0.5 * dx, 0.9 * dx}) {
      const double d = 1.5 * dx;
      auto b = unit_plate();
      auto& ps = b.particles;
      const auto net = hf_nf_network(theta);
      const auto marks = iksph::scene::mark_domain(ps, net, d, spacing);
      REQUIRE(marks.kind.size() == ps.n_real);
      REQUIRE(marks.index.size() == ps.n_real);
      std::size_t n_marked[4] = {0, 0, 0, 0};
      std::size_t too_far = 0, wrong_state = 0, wrong_index = 0;  // violations, counted
      double worst_far = 0;              // largest distance of a marked particle to its primitive
      double closest_missed = HUGE_VAL;  // smallest distance of an unmarked particle to any
      for (std::size_t i = 0; i < ps.n_real; ++i) {
        const vec2 x = ps.x[i];
        const auto k = marks.kind[i];
        ++n_marked[static_cast<int>(k)];
        double nearest = HUGE_VAL;  // to any primitive
        for (const auto& w : net.wells) nearest = std::min(nearest, well_distance(x, w));
        for (const auto& s : net.hydraulic) nearest = std::min(nearest, segment_distance(x, s));
        for (const auto& s : net.natural) nearest = std::min(nearest, segment_distance(x, s));
        if (k == mark_kind::none) {
          wrong_index += marks.index[i] != -1;
          wrong_state += ps.state[i] != st_intact;
          closest_missed = std::min(closest_missed, nearest);
          continue;
        }
        // Soundness: the search points lie on the primitive, so a particle within d of one is
        // within d of the primitive (1e-12 m: rounding of the search points and distances).
        const double dist = mark_distance(x, net, k, marks.index[i]);
        worst_far = std::max(worst_far, dist);
        too_far += !(dist <= d + 1e-12);
        wrong_state += ps.state[i] != (k == mark_kind::natural ? st_damaged : st_water);
        // Every particle of the well disc belongs to the well (it holds the fluid).
        if ((x - net.wells[0].centre).norm() <= net.wells[0].radius)
          wrong_index += k != mark_kind::well;
      }
      CHECK(too_far == 0);
      CHECK(wrong_state == 0);
      CHECK(wrong_index == 0);
      // Completeness: the points sit at most `spacing` apart along each primitive (arc length
      // on the well; a chord is shorter than its arc), so every point of a primitive lies
      // within spacing/2 of a search point, and a particle within d - spacing/2 of the primitive
      // is within d of a search point (triangle inequality). Particles between d - spacing/2 and
      // d may fall between two search points: the discretisation tolerance of the method.
      CHECK(closest_missed > d - spacing / 2);
      std::printf(
          "mark_domain theta %2.0f deg, spacing %.2g dx: marked well %zu, hydraulic %zu, "
          "natural %zu; farthest marked %.4g dx, closest unmarked %.4g dx (d = %.3g dx)\n",
          theta / deg, spacing / dx, n_marked[1], n_marked[2], n_marked[3], worst_far / dx,
          closest_missed / dx, d / dx);
      CHECK(n_marked[1] > 0);
      CHECK(n_marked[2] > 0);
      CHECK(n_marked[3] > 0);
    }
  }
}

TEST_CASE("mark_domain: the band width matches the search radius", "[domain]") {
  // A horizontal hydraulic segment between lattice rows: the marked band holds the particles
  // within d of it, a stadium of area (2 d) L + pi d^2. d = 2.2 dx keeps every lattice row
  // (0.5, 1.5, 2.5 dx from the segment) away from the band's edge. The number of lattice sites
  // in a region differs from its area / dx^2 by the order of its perimeter / dx = 2 L / dx.
  const double dx = 0.01, d = 2.2 * dx;
  auto b = unit_plate();
  iksph::scene::fracture_network<double> net;
  net.hydraulic.push_back({vec2(0.3, 0.5), vec2(0.7, 0.5)});  // y = 0.5: between rows
  const auto marks = iksph::scene::mark_domain(b.particles, net, d, 0.5 * dx);
  std::size_t n = 0;
  for (const auto k : marks.kind) n += k == mark_kind::hydraulic;
  const double stadium = (2 * d * 0.4 + std::numbers::pi * d * d) / (dx * dx);
  std::printf("mark_domain band: %zu particles marked, stadium area / dx^2 = %.1f\n", n, stadium);
  CHECK(std::abs(double(n) - stadium) <= 2 * 0.4 / dx);
}

TEST_CASE("mark_domain: a segment with row_spacing dx is one particle across wherever it lies",
          "[domain]") {
  // The paper's search (row_spacing 0, d = 0.6 dx) marks both rows of a line midway between two
  // (y = 0.5 on this plate). With row_spacing = dx it marks the band -dx/2 < n . (x - a) / l1
  // <= dx/2 only, l1 = |n_x| + |n_y|: the 4-connected digital line. Such a band holds l1 / dx
  // lattice sites per metre of line for any slope and offset, and between 1 and 2 per column
  // (row) when the line is nearer the horizontal (vertical), with consecutive sites sharing an
  // edge. It reaches d = 0.6 dx past each end along the line, so a segment of length L marks
  // about (L + 1.2 dx) l1 / dx particles; the count of sites of a thin band differs from its mean
  // by less than one per end and one for the slope's rounding (a Sturmian sequence): 3 in all.
  const double dx = 0.01, d = 0.6 * dx, L = 0.2;
  using seg = iksph::scene::segment<double>;
  for (const double theta : {0.0, 30 * deg, 45 * deg, 50 * deg, 90 * deg, 135 * deg}) {
    for (const double offset : {0.0, 0.1, 0.25, 0.5, 0.73}) {  // of dx, across the line
      const vec2 t(std::cos(theta), std::sin(theta)), n(-t[1], t[0]);
      const double l1 = std::abs(n[0]) + std::abs(n[1]);
      const vec2 a = vec2(0.4, 0.4) + offset * dx * n;
      auto b = unit_plate();
      iksph::scene::fracture_network<double> net;
      net.hydraulic.push_back(seg{a, a + L * t, dx});
      const auto marks = iksph::scene::mark_domain(b.particles, net, d, 0.25 * dx);
      std::size_t count = 0, outside = 0, isolated = 0;
      std::vector<vec2> marked;
      for (std::size_t i = 0; i < b.particles.n_real; ++i) {
        if (marks.kind[i] != mark_kind::hydraulic) continue;
        ++count;
        marked.push_back(b.particles.x[i]);
        const double s = n.dot(b.particles.x[i] - a) / l1;
        outside += !(s > -dx / 2 - 1e-12 && s <= dx / 2 + 1e-12);
      }
      // 4-connected: every marked site has a marked lattice neighbour at distance dx.
      for (const auto& p : marked) {
        bool edge = false;
        for (const auto& q : marked) edge = edge || std::abs((p - q).norm() - dx) < 1e-9;
        isolated += !edge;
      }
      const double expect = (L + 2 * d) * l1 / dx;
      INFO("theta " << theta / deg << " deg, offset " << offset << " dx: " << count
                    << " particles marked, (L + 1.2 dx) l1 / dx = " << expect);
      CHECK(outside == 0);
      CHECK(isolated == 0);
      CHECK(std::abs(double(count) - expect) <= 3);
    }
  }
  // The line y = 0.5 between two rows: the search marks both, row_spacing dx only the row
  // above (y = 0.505), for a segment along +x and along -x alike.
  for (const double dir : {1.0, -1.0}) {
    auto b0 = unit_plate(), b1 = unit_plate();
    iksph::scene::fracture_network<double> n0, n1;
    n0.hydraulic.push_back(seg{vec2(0.5, 0.5), vec2(0.5 + dir * 0.2, 0.5)});
    n1.hydraulic.push_back(seg{vec2(0.5, 0.5), vec2(0.5 + dir * 0.2, 0.5), dx});
    const auto m0 = iksph::scene::mark_domain(b0.particles, n0, d, 0.25 * dx);
    const auto m1 = iksph::scene::mark_domain(b1.particles, n1, d, 0.25 * dx);
    std::size_t rows0 = 0, rows1 = 0, wrong_row = 0;
    for (std::size_t i = 0; i < b0.particles.n_real; ++i) {
      rows0 += m0.kind[i] == mark_kind::hydraulic;
      if (m1.kind[i] != mark_kind::hydraulic) continue;
      ++rows1;
      wrong_row += std::abs(b1.particles.x[i][1] - (0.5 + dx / 2)) > 1e-9;
    }
    // The search reaches sqrt(0.6^2 - 0.5^2) dx = 0.33 dx past the ends on each row: 20 sites a
    // row (x = 0.505 ... 0.695 along +x); the band 0.6 dx along the line: 22 (0.495 ... 0.705).
    CHECK(rows0 == 40);
    CHECK(rows1 == 22);
    CHECK(wrong_row == 0);
  }
  // The band does not depend on the segment's direction: a -> b and b -> a mark the same sites.
  for (const double theta : {0.0, 30 * deg, 50 * deg, 90 * deg, 135 * deg}) {
    const vec2 a(0.4, 0.4), b = a + L * vec2(std::cos(theta), std::sin(theta));
    auto p0 = unit_plate(), p1 = unit_plate();
    iksph::scene::fracture_network<double> n0, n1;
    n0.natural.push_back(seg{a, b, dx});
    n1.natural.push_back(seg{b, a, dx});
    const auto m0 = iksph::scene::mark_domain(p0.particles, n0, d, 0.25 * dx);
    const auto m1 = iksph::scene::mark_domain(p1.particles, n1, d, 0.25 * dx);
    INFO("theta " << theta / deg << " deg");
    CHECK(m0.kind == m1.kind);
  }
}

TEST_CASE("mark_domain: a particle claimed by a natural and a hydraulic fracture is water",
          "[domain]") {
  const double dx = 0.01, d = 1.5 * dx;
  auto b = unit_plate();
  auto& ps = b.particles;
  iksph::scene::fracture_network<double> net;
  net.wells.push_back({vec2(0.5, 0.5), 0.03});
  net.hydraulic.push_back({vec2(0.53, 0.5), vec2(0.8, 0.5)});
  // Crosses the hydraulic fracture at x = 0.7 and runs into the well.
  net.natural.push_back({vec2(0.7, 0.3), vec2(0.7, 0.7)});
  net.natural.push_back({vec2(0.3, 0.3), vec2(0.5, 0.5)});
  const auto marks = iksph::scene::mark_domain(ps, net, d, 0.5 * dx);
  // "Surely marked": within d - spacing/2 of the primitive (see the first case); "possibly
  // marked": within d (+ 1e-12 m of rounding).
  const double sure = d - 0.5 * dx / 2, possible = d + 1e-12;
  auto nf_distance = [&](const vec2& x) {
    return std::min(segment_distance(x, net.natural[0]), segment_distance(x, net.natural[1]));
  };
  auto water_distance = [&](const vec2& x) {
    return std::min(segment_distance(x, net.hydraulic[0]), well_distance(x, net.wells[0]));
  };
  std::size_t both = 0, nf_only = 0;
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    const vec2 x = ps.x[i];
    if (nf_distance(x) <= sure && water_distance(x) <= sure) {
      ++both;
      CHECK(ps.state[i] == st_water);
      CHECK((marks.kind[i] == mark_kind::hydraulic || marks.kind[i] == mark_kind::well));
    } else if (nf_distance(x) <= sure && water_distance(x) > possible) {
      ++nf_only;
      CHECK(ps.state[i] == st_damaged);
      CHECK(marks.kind[i] == mark_kind::natural);
    }
  }
  std::printf(
      "mark_domain overlap: %zu particles near both a natural and a water primitive (all "
      "water), %zu natural only\n",
      both, nf_only);
  CHECK(both > 0);
  CHECK(nf_only > 0);
}

TEST_CASE("mark_domain: a primitive outside the domain, or a bad radius, throws naming it",
          "[domain]") {
  auto b = unit_plate();
  const auto before = b.particles.state;
  const auto good = hf_nf_network(50 * deg);
  using net_t = iksph::scene::fracture_network<double>;
  const double d = 0.015, sp = 0.005;
  {
    net_t n = good;
    n.hydraulic[1].b = vec2(-0.2, 0.5);
    require_throws_naming([&] { iksph::scene::mark_domain(b.particles, n, d, sp); }, "hydraulic");
  }
  {
    net_t n = good;
    n.natural[0].a = vec2(0.9, 1.05);
    require_throws_naming([&] { iksph::scene::mark_domain(b.particles, n, d, sp); }, "natural");
  }
  {
    net_t n = good;
    n.wells[0].centre = vec2(0.01, 0.5);  // the circle leaves the domain
    require_throws_naming([&] { iksph::scene::mark_domain(b.particles, n, d, sp); }, "wells");
  }
  {
    net_t n = good;
    n.wells[0].radius = 0;
    require_throws_naming([&] { iksph::scene::mark_domain(b.particles, n, d, sp); }, "radius");
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double bad : {-0.01, nan}) {
    net_t n = good;
    n.natural[1].row_spacing = bad;
    require_throws_naming([&] { iksph::scene::mark_domain(b.particles, n, d, sp); }, "row_spacing");
  }
  for (const double bad : {0.0, -0.01, nan}) {
    require_throws_naming([&] { iksph::scene::mark_domain(b.particles, good, bad, sp); },
                          "search_radius");
    require_throws_naming([&] { iksph::scene::mark_domain(b.particles, good, d, bad); },
                          "point_spacing");
  }
  // Nothing was marked by the calls that threw.
  CHECK(b.particles.state == before);
}
