// Body-fitted ring wells (scene/ring_well.hpp) and build_hfnf's ring layout and Kirsch boundary
// (scene/hfnf_model.hpp): counts, radii, areas, marks and layer stresses computed here
// independently.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <vector>

#include <catch2/catch.hpp>

#include "iksph/analytic/kirsch.hpp"
#include "iksph/base/material.hpp"
#include "iksph/base/state.hpp"
#include "iksph/eos/mie_grueneisen.hpp"
#include "iksph/scene/hfnf_model.hpp"
#include "iksph/scene/ring_well.hpp"

#include "support/throws.hpp"

namespace {

using vec = iksph::vector_t<double, 2>;
using iksph::scene::mark_kind;
using iksph::testing::require_throws_naming;

const auto rock = iksph::elastic_material<>::from_young(17e9, 0.14, 2600);

iksph::mie_grueneisen<double> rock_eos() {
  return iksph::mie_grueneisen<double>({2600, rock.bulk_modulus()});
}

/// A 0.5 m plate, one well of radius a at (0.01, -0.02) on rings, a/dx = `cells_per_radius`, a
/// hydraulic fracture from the wall along +x.
iksph::scene::hfnf_model<> ring_model(int cells_per_radius) {
  iksph::scene::hfnf_model<> m;
  m.plate = {vec(-0.25, -0.25), vec(0.25, 0.25)};
  const double a = 0.05;
  m.dx = a / cells_per_radius;
  const vec c(0.0125, -0.025);  // on lattice-cell corners at a/dx = 8 and 16: a general position
  m.network.wells.push_back({c, a});
  m.network.hydraulic.push_back({c + vec(a, 0), c + vec(0.2, 0)});
  m.well_layouts = {iksph::scene::well_layout::rings};
  m.support = 2 * (1.3 * m.dx);
  m.sigma_x = 10e6;
  m.sigma_y = 5e6;
  return m;
}

}  // namespace

TEST_CASE("add_ring: multiples of 4 particles spaced about dx, one on the +x axis, cell area",
          "[scene][rings]") {
  for (const double r : {0.3, 0.75, 1.5, 8.5, 20.5}) {
    iksph::particle_set<2> ps;
    const double dx = 1, rho0 = 2600;
    const vec c(1, 2);
    const std::size_t n = iksph::scene::add_ring(ps, c, r, dx, rho0);
    INFO("r = " << r);
    CHECK(n % 4 == 0);
    CHECK(n >= 4);
    CHECK(ps.size() == n);
    CHECK(ps.x[0][0] == Approx(c[0] + r));
    CHECK(ps.x[0][1] == Approx(c[1]));
    double mass = 0;
    for (std::size_t i = 0; i < n; ++i) {
      CHECK((ps.x[i] - c).norm() == Approx(r));
      mass += ps.mass[i];
    }
    CHECK(mass == Approx(rho0 * 2 * std::numbers::pi * r * dx));  // the annulus of width dx
    if (r > 2) CHECK(std::abs(2 * std::numbers::pi * r / double(n) - dx) < 4 / (2 * r));
  }
  iksph::particle_set<2> ps;
  require_throws_naming([&] { iksph::scene::add_ring(ps, vec(0, 0), -1.0, 1.0, 1.0); }, "'r'");
}

TEST_CASE("ring_well: ring count, outer radius, water rings and validation", "[scene][rings]") {
  using rw = iksph::scene::ring_well<>;
  CHECK(rw::rings_for(0.05, 0.05 / 8, 3.0) == 16);
  CHECK(rw::rings_for(0.02, 1.0 / 60, 3.0) == 2);  // B2 at 60 x 60: a/dx = 1.2
  CHECK(rw::rings_for(0.005, 0.01, 3.0) == 2);     // at least 2
  const rw w{vec(0, 0), 0.05, 0.05 / 8, 16};
  CHECK(w.outer() == Approx(0.15));
  iksph::particle_set<2> ps;
  const auto range = iksph::scene::add_ring_well(ps, w, 2600.0);
  CHECK(range.solid_begin == 0);
  CHECK(range.water_end == ps.size());
  for (std::size_t i = range.solid_begin; i < range.solid_end; ++i) {
    const double r = ps.x[i].norm();
    CHECK(r > 0.05);
    CHECK(r < 0.15);
  }
  // Inside: rings at a - (k + 1/2) dx, k = 0..6 (r > 0.75 dx), and the centre.
  double water_area = 0;
  for (std::size_t i = range.water_begin; i < range.water_end; ++i) {
    CHECK(ps.x[i].norm() < 0.05 - 0.49 * w.dx);
    water_area += ps.mass[i] / 2600;
  }
  CHECK(ps.x[range.water_end - 1].norm() == 0);
  // Sum of the ring areas 2 pi r dx (r = 1.5 .. 7.5 dx) and dx^2 at the centre: 1.1% below pi a^2.
  CHECK(water_area == Approx(w.dx * w.dx * (2 * std::numbers::pi * 31.5 + 1)));
  require_throws_naming(
      [&] {
        iksph::scene::add_ring_well(ps, rw{vec(0, 0), 0.01, 0.05, 2}, 1.0);
      },
      "'radius'");
  require_throws_naming(
      [&] {
        iksph::scene::add_ring_well(ps, rw{vec(0, 0), 0.05, 0.01, 0}, 1.0);
      },
      "'solid_rings'");
}

TEST_CASE(
    "build_hfnf with a ring well: water exactly inside, first ring at a + dx/2, lattice "
    "blended, plate area kept, the fracture marked from the wall",
    "[scene][rings][hfnf]") {
  for (const int cpr : {8, 16}) {
    INFO("a/dx = " << cpr);
    const auto m = ring_model(cpr);
    const double a = 0.05, dx = m.dx;
    const vec c = m.network.wells[0].centre;
    const auto sc = iksph::scene::build_hfnf(m, rock_eos());
    const auto& ps = sc.particles;
    const double outer = m.rings_of(0).outer();
    double area = 0, r_min_solid = 1, d_min = 1;
    std::size_t water = 0, inside = 0, hf = 0, hf_ring = 0;
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      const double r = (ps.x[i] - c).norm();
      area += ps.mass[i] / 2600;
      const bool is_water = ps.state[i] == std::uint8_t(iksph::particle_state::water);
      const bool well_mark = sc.marks.kind[i] == mark_kind::well;
      inside += r < a;
      CHECK(well_mark == (r < a));  // a ring well marks exactly its water rings
      if (r < a) CHECK(is_water);
      if (r >= a) {
        r_min_solid = std::min(r_min_solid, r);
        if (sc.marks.kind[i] == mark_kind::hydraulic) {
          ++hf;
          hf_ring += r < outer;
          CHECK(std::abs(ps.x[i][1] - c[1]) <= 0.6 * dx + 1e-12);  // within the search radius
        } else {
          CHECK(!is_water);
        }
      }
      water += is_water;
    }
    CHECK(inside > 0);
    CHECK(water == inside + hf);
    CHECK(r_min_solid == Approx(a + dx / 2));
    // The plate's area, within the lattice's staircase at the ring region's edge (~ 2 pi R dx / 8).
    CHECK(std::abs(area - 0.25) < 2 * std::numbers::pi * outer * dx / 8);
    // The fracture is marked on the rings from the first ring outwards (one particle per ring on
    // the axis at least), and beyond them on the lattice.
    CHECK(hf_ring >= std::size_t(m.rings_of(0).solid_rings));
    CHECK(hf > hf_ring);
    // No two real particles closer than 0.4 dx where rings meet the lattice (and anywhere).
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      const double r = (ps.x[i] - c).norm();
      if (std::abs(r - outer) > 2 * dx) continue;
      for (std::size_t j = 0; j < ps.n_real; ++j)
        if (j != i && std::abs((ps.x[j] - c).norm() - outer) < 2 * dx)
          d_min = std::min(d_min, (ps.x[i] - ps.x[j]).norm());
    }
    CHECK(d_min > 0.4 * dx);
    // The lattice (the far field's layer) is intact: every boundary partner is a real particle.
    CHECK(sc.boundary.partner.size() == ps.boundary_count());
  }
}

TEST_CASE("build_hfnf: lattice layout unchanged by default, ring-layout errors named",
          "[scene][rings][hfnf]") {
  auto m = ring_model(8);
  m.well_layouts.clear();  // every well on the lattice
  const auto lat = iksph::scene::build_hfnf(m, rock_eos());
  CHECK(lat.particles.n_real == 80 * 80);
  m.well_layouts = {iksph::scene::well_layout::lattice};
  CHECK(iksph::scene::build_hfnf(m, rock_eos()).particles.x == lat.particles.x);
  m.well_layouts = {iksph::scene::well_layout::rings, iksph::scene::well_layout::rings};
  require_throws_naming([&] { (void)iksph::scene::build_hfnf(m, rock_eos()); }, "'well_layouts'");
  auto two = ring_model(8);
  two.network.hydraulic.clear();
  two.network.wells.push_back({vec(0.0125 + 0.2, -0.025), 0.05});
  two.well_layouts = {iksph::scene::well_layout::rings, iksph::scene::well_layout::rings};
  require_throws_naming([&] { (void)iksph::scene::build_hfnf(two, rock_eos()); }, "overlap");
}

TEST_CASE("build_hfnf: boundary_stress = kirsch puts the Kirsch field of p_l on the layer",
          "[scene][rings][hfnf]") {
  auto m = ring_model(8);
  m.boundary_stress = iksph::scene::hfnf_boundary_stress::kirsch;
  m.initial = iksph::scene::hfnf_initial_stress::kirsch;
  const auto sc = iksph::scene::build_hfnf(m, rock_eos());
  REQUIRE(sc.boundary_kirsch.active());
  auto layer = sc.boundary;
  const double p = 20e6;
  sc.boundary_kirsch.apply(layer, p);
  REQUIRE(layer.sigma_particle.size() == sc.particles.boundary_count());
  const vec c = m.network.wells[0].centre;
  for (std::size_t k = 0; k < layer.sigma_particle.size(); k += 7) {
    const vec d = sc.particles.x[sc.particles.n_real + k] - c;
    const double r = d.norm(), th = std::atan2(d[1], d[0]);
    const auto ex = iksph::analytic::kirsch<double>(0.05, p, 10e6, 5e6, r, th);  // compression +
    const double cs = std::cos(th), sn = std::sin(th);
    const auto& s = layer.sigma_particle[k];  // tension positive
    const double srr = cs * cs * s(0, 0) + 2 * cs * sn * s(0, 1) + sn * sn * s(1, 1);
    const double stt = sn * sn * s(0, 0) - 2 * cs * sn * s(0, 1) + cs * cs * s(1, 1);
    CHECK(-srr == Approx(ex.rr).margin(1));
    CHECK(-stt == Approx(ex.tt).margin(1));
  }
  // As built, the layer holds the field at p_l = 0 (the dry hole's), not the far field.
  const auto& s0 = sc.boundary.sigma_particle;
  REQUIRE(s0.size() == sc.particles.boundary_count());
  {
    const vec d = sc.particles.x[sc.particles.n_real] - c;
    const auto ex =
        iksph::analytic::kirsch<double>(0.05, 0, 10e6, 5e6, d.norm(), std::atan2(d[1], d[0]));
    const double cs = d[0] / d.norm(), sn = d[1] / d.norm();
    const double stt = sn * sn * s0[0](0, 0) - 2 * cs * sn * s0[0](0, 1) + cs * cs * s0[0](1, 1);
    CHECK(-stt == Approx(ex.tt).margin(1));
  }
  auto two = m;
  two.network.wells.push_back({vec(0.2, 0.2), 0.01});
  two.well_layouts.push_back(iksph::scene::well_layout::lattice);
  two.initial = iksph::scene::hfnf_initial_stress::uniform;
  require_throws_naming([&] { (void)iksph::scene::build_hfnf(two, rock_eos()); },
                        "'boundary_stress'");
}
