// scene::sort_by_cell: a permutation that moves every field together, keeps boundary particles
// and stress-layer partners consistent, improves locality, and leaves the physics unchanged.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "iksph/base/material.hpp"
#include "iksph/boundary/stress_layer.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/presets/elastic_solid.hpp"
#include "iksph/scene/block.hpp"
#include "iksph/scene/sort.hpp"
#include "iksph/search/cell_list.hpp"

#include "support/throws.hpp"

namespace {

using vec = iksph::vector_t<double, 2>;
using tens = iksph::tensor_t<double, 2>;
using iksph::index_type;
using iksph::scene::cell_order;
using iksph::scene::permutation;
using iksph::testing::require_throws_naming;

constexpr double dx = 0.01;

/// A 24 x 24 plate with a hole of radius 3 dx, three layers of boundary particles on all sides,
/// every field set to a value that identifies the particle.
struct scene_fixture {
  iksph::scene::lattice_block<2> blk;
  iksph::stress_layer<2> layer;

  scene_fixture() {
    blk = iksph::scene::make_block<2>({{0, 0}, {24 * dx, 24 * dx}}, dx, 2600.0,
                                      {{vec(12 * dx, 12 * dx), 3 * dx}});
    tens far;
    far << -10e6, 0, 0, -5e6;
    layer = iksph::scene::add_stress_layer(blk, iksph::scene::all_sides, 3, far);
    auto& ps = blk.particles;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const double s = static_cast<double>(i);
      ps.v[i] = vec(s, -s);
      ps.mass[i] = 0.26 * (1 + 1e-6 * s);
      ps.rho[i] = 2600 + s;
      ps.p[i] = 1e3 * s;
      ps.tau[i] << s, 2 * s, 2 * s, -s;
      ps.tau_zz[i] = 3 * s;
      ps.e[i] = 0.5 * s;
      ps.fixed[i] = static_cast<std::uint8_t>(i % 8);
      ps.x0[i] = ps.x[i] + vec(1, 2);
      if (i < ps.n_real) ps.state[i] = static_cast<std::uint8_t>(i % 3);
    }
  }
};

/// A random reordering of the real particles (fixed seed), applied to every field.
permutation shuffle_real(iksph::particle_set<2>& ps, std::uint64_t seed) {
  permutation p;
  p.old_of_new.resize(ps.size());
  std::iota(p.old_of_new.begin(), p.old_of_new.end(), index_type(0));
  std::mt19937_64 gen(seed);
  std::shuffle(p.old_of_new.begin(), p.old_of_new.begin() + std::ptrdiff_t(ps.n_real), gen);
  p.new_of_old.resize(ps.size());
  for (std::size_t k = 0; k < ps.size(); ++k) p.new_of_old[p.old_of_new[k]] = index_type(k);
  for (auto* f : {&ps.x, &ps.v, &ps.x0}) p.apply(*f);
  for (auto* f : {&ps.mass, &ps.rho, &ps.p, &ps.tau_zz, &ps.e}) p.apply(*f);
  p.apply(ps.tau);
  p.apply(ps.fixed);
  p.apply(ps.state);
  return p;
}

/// Mean |i - j| over the entries of the neighbour lists: the memory distance of a pair.
double mean_index_distance(const iksph::particle_set<2>& ps, double radius) {
  iksph::cell_list<2> search;
  iksph::neighbour_list nl;
  search.build(std::span<const vec>(ps.x), ps.n_real, radius, nl);
  double sum = 0;
  for (std::size_t i = 0; i < nl.size(); ++i)
    for (const index_type j : nl(index_type(i)))
      sum += std::abs(static_cast<double>(j) - static_cast<double>(i));
  return sum / static_cast<double>(nl.pair_count());
}

}  // namespace

TEST_CASE("sort_by_cell: a permutation moving every field together", "[scene][sort]") {
  for (const cell_order order : {cell_order::row_major, cell_order::morton}) {
    scene_fixture f;
    auto& ps = f.blk.particles;
    shuffle_real(ps, 7);
    const iksph::particle_set<2> before = ps;
    const permutation perm = iksph::scene::sort_by_cell(ps, 3.0 * dx, order);
    REQUIRE(perm.size() == ps.size());
    REQUIRE(ps.size() == before.size());
    REQUIRE(ps.n_real == before.n_real);
    std::vector<index_type> sorted = perm.old_of_new;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t k = 0; k < sorted.size(); ++k) REQUIRE(sorted[k] == k);
    for (std::size_t k = 0; k < ps.size(); ++k) {
      REQUIRE(perm.new_of_old[perm.old_of_new[k]] == k);
      const std::size_t o = perm.old_of_new[k];
      if (k >= ps.n_real) REQUIRE(o == k);  // boundary particles stay, in their order
      REQUIRE(o < (k < ps.n_real ? ps.n_real : ps.size()));
      REQUIRE(ps.x[k] == before.x[o]);
      REQUIRE(ps.v[k] == before.v[o]);
      REQUIRE(ps.mass[k] == before.mass[o]);
      REQUIRE(ps.rho[k] == before.rho[o]);
      REQUIRE(ps.p[k] == before.p[o]);
      REQUIRE(ps.tau[k] == before.tau[o]);
      REQUIRE(ps.tau_zz[k] == before.tau_zz[o]);
      REQUIRE(ps.e[k] == before.e[o]);
      REQUIRE(ps.fixed[k] == before.fixed[o]);
      REQUIRE(ps.state[k] == before.state[o]);
      REQUIRE(ps.x0[k] == before.x0[o]);
    }
    ps.validate();
  }
}

TEST_CASE("sort_by_cell: row-major cells in order, stable within a cell", "[scene][sort]") {
  scene_fixture f;
  auto& ps = f.blk.particles;
  const iksph::particle_set<2> lattice = ps;
  const double cell = 3.0 * dx;
  const permutation perm = iksph::scene::sort_by_cell(ps, cell);
  // The real particles' bounding box starts at the first lattice site (dx/2, dx/2).
  auto key = [&](std::size_t i) {
    const auto cx = std::int64_t(std::floor((ps.x[i][0] - 0.5 * dx) / cell));
    const auto cy = std::int64_t(std::floor((ps.x[i][1] - 0.5 * dx) / cell));
    return cy * 1000 + cx;
  };
  for (std::size_t k = 1; k < ps.n_real; ++k) {
    REQUIRE(key(k - 1) <= key(k));
    if (key(k - 1) == key(k)) REQUIRE(perm.old_of_new[k - 1] < perm.old_of_new[k]);
  }
  // Cells of one lattice spacing (less a margin, so no site sits on a cell face): the row-major
  // lattice order is already sorted.
  iksph::particle_set<2> again = lattice;
  const permutation same = iksph::scene::sort_by_cell(again, dx * (1 - 1e-6));
  for (std::size_t k = 0; k < again.size(); ++k) REQUIRE(same.old_of_new[k] == k);
}

TEST_CASE("sort_by_cell: neighbours close in memory after a shuffle", "[scene][sort]") {
  scene_fixture f;
  auto& ps = f.blk.particles;
  const double radius = 2.3 * 1.3 * dx;
  const double lattice = mean_index_distance(ps, radius);
  shuffle_real(ps, 11);
  const double shuffled = mean_index_distance(ps, radius);
  iksph::particle_set<2> morton = ps;
  iksph::scene::sort_by_cell(ps, radius);
  iksph::scene::sort_by_cell(morton, radius, cell_order::morton);
  const double row = mean_index_distance(ps, radius), z = mean_index_distance(morton, radius);
  INFO("mean |i - j|: lattice " << lattice << ", shuffled " << shuffled << ", row-major " << row
                                << ", Morton " << z);
  // A random order puts a pair about n/3 apart (about 200 here). On this narrow plate (rows of
  // 24) the lattice order is already local (pairs about 3 rows = 72 apart); a row of cells
  // holds 3 lattice rows, so the sorted orders are as local as the lattice, not more.
  CHECK(shuffled > 2.5 * row);
  CHECK(shuffled > 2.5 * z);
  CHECK(row < 1.1 * lattice);
  CHECK(z < 1.1 * lattice);
}

TEST_CASE("sort_by_cell: stress-layer partners follow (remap, or sort the block first)",
          "[scene][sort]") {
  scene_fixture f;
  auto& ps = f.blk.particles;
  std::vector<vec> partner_x;
  for (const index_type q : f.layer.partner) partner_x.push_back(ps.x[q]);
  const permutation perm = iksph::scene::sort_by_cell(ps, 3.0 * dx, cell_order::morton);
  iksph::scene::remap(f.layer, perm);
  for (std::size_t k = 0; k < f.layer.partner.size(); ++k)
    REQUIRE(ps.x[f.layer.partner[k]] == partner_x[k]);

  // Sorting the block before add_stress_layer: its site table is remapped, so the layer built
  // afterwards has the same partners (by position) as one built on the unsorted block.
  scene_fixture g;
  auto blk = iksph::scene::make_block<2>({{0, 0}, {24 * dx, 24 * dx}}, dx, 2600.0,
                                         {{vec(12 * dx, 12 * dx), 3 * dx}});
  iksph::scene::sort_by_cell(blk, 3.0 * dx);
  for (std::size_t s = 0; s < blk.site.size(); ++s)
    if (blk.site[s] >= 0) {
      const std::int64_t kx = std::int64_t(s) % blk.cells[0], ky = std::int64_t(s) / blk.cells[0];
      REQUIRE(blk.particles.x[std::size_t(blk.site[s])] == blk.position({kx, ky}));
    }
  const auto layer =
      iksph::scene::add_stress_layer(blk, iksph::scene::all_sides, 3, g.layer.sigma_far);
  REQUIRE(layer.partner.size() == g.layer.partner.size());
  for (std::size_t k = 0; k < layer.partner.size(); ++k) {
    REQUIRE(blk.particles.x[blk.particles.n_real + k] ==
            g.blk.particles.x[g.blk.particles.n_real + k]);
    REQUIRE(blk.particles.x[layer.partner[k]] == g.blk.particles.x[g.layer.partner[k]]);
  }
}

TEST_CASE("sort_by_cell: bad input named", "[scene][sort]") {
  scene_fixture f;
  auto& ps = f.blk.particles;
  require_throws_naming([&] { iksph::scene::sort_by_cell(ps, 0.0); }, "cell_size");
  require_throws_naming([&] { iksph::scene::sort_by_cell(ps, -dx); }, "cell_size");
  require_throws_naming(
      [&] { iksph::scene::sort_by_cell(ps, std::numeric_limits<double>::quiet_NaN()); },
      "cell_size");
  iksph::particle_set<2> broken = ps;
  broken.e.pop_back();
  require_throws_naming([&] { iksph::scene::sort_by_cell(broken, dx); }, "'e'");
  shuffle_real(ps, 3);
  const permutation perm = iksph::scene::sort_by_cell(ps, 3.0 * dx);
  std::vector<double> too_short(ps.n_real / 2), too_long(ps.size() + 1);
  require_throws_naming([&] { perm.apply(too_short); }, "n_real");
  require_throws_naming([&] { perm.apply(too_long); }, "entries");
  std::vector<index_type> bad{index_type(ps.size())};
  require_throws_naming([&] { perm.remap_indices(bad); }, "out of range");
}

// The physics does not depend on the storage order: a confined plate with a hole, stepped 300
// times from a random velocity field, once in lattice order and once shuffled then sorted (its
// stress-layer partners remapped). Only the summation order of the pair sums differs, so the
// states agree to rounding: relative 1e-9 allows 1e6 ulps of growth over 300 steps.
TEST_CASE("sort_by_cell: same stresses after 300 steps as the lattice order", "[scene][sort]") {
  struct confined : iksph::presets::elastic_solid<2> {
    using boundary = iksph::stress_layer<2>;
  };
  using st = iksph::stepper<confined>;
  const auto rock = iksph::elastic_material<>::from_young(17e9, 0.14, 2600.0);
  auto build = [&](bool sort) {
    auto blk = iksph::scene::make_block<2>({{0, 0}, {24 * dx, 24 * dx}}, dx, rock.density,
                                           {{vec(12 * dx, 12 * dx), 3 * dx}});
    tens far;
    far << -10e6, 0, 0, -5e6;
    auto layer = iksph::scene::add_stress_layer(blk, iksph::scene::all_sides, 3, far, 100);
    auto& ps = blk.particles;
    std::mt19937_64 gen(5);
    std::uniform_real_distribution<double> u(-0.1, 0.1);
    for (std::size_t i = 0; i < ps.n_real; ++i) ps.v[i] = vec(u(gen), u(gen));
    if (sort) {
      const permutation shuffle = shuffle_real(ps, 13);
      shuffle.remap_indices(layer.partner);
      const permutation perm = iksph::scene::sort_by_cell(ps, 2.3 * 1.3 * dx, cell_order::morton);
      iksph::scene::remap(layer, perm);
    }
    const confined::eos eos(rock.bulk_modulus(), rock.density);
    st::policies pol{confined::kernel(1.3 * dx), eos, confined::stress_model(rock.shear_modulus()),
                     confined::integrator(0.3)};
    pol.boundary = layer;
    return st(std::move(ps), pol);
  };
  st a = build(false), b = build(true);
  a.run(300);
  b.run(300);
  REQUIRE(a.time() == Approx(b.time()).epsilon(1e-12));
  const auto &pa = a.particles(), &pb = b.particles();
  // Match particles by their reference position (unique on the lattice).
  std::vector<std::size_t> of_a(pa.n_real);
  {
    iksph::cell_list<2> search;
    iksph::neighbour_list nl;
    std::vector<vec> both(pa.x0.begin(), pa.x0.begin() + std::ptrdiff_t(pa.n_real));
    both.insert(both.end(), pb.x0.begin(), pb.x0.begin() + std::ptrdiff_t(pb.n_real));
    search.build(std::span<const vec>(both), pa.n_real, 0.1 * dx, nl);
    for (std::size_t i = 0; i < pa.n_real; ++i) {
      REQUIRE(nl(index_type(i)).size() == 1);
      of_a[i] = nl(index_type(i))[0] - pa.n_real;
    }
  }
  double stress_err = 0, stress_scale = 0, x_err = 0, v_err = 0, v_scale = 0;
  for (std::size_t i = 0; i < pa.n_real; ++i) {
    const std::size_t k = of_a[i];
    REQUIRE(pb.x0[k] == pa.x0[i]);
    stress_err = std::max(stress_err, (pa.stress(i) - pb.stress(k)).cwiseAbs().maxCoeff());
    stress_scale = std::max(stress_scale, pa.stress(i).cwiseAbs().maxCoeff());
    x_err = std::max(x_err, (pa.x[i] - pb.x[k]).cwiseAbs().maxCoeff());
    v_err = std::max(v_err, (pa.v[i] - pb.v[k]).cwiseAbs().maxCoeff());
    v_scale = std::max(v_scale, pa.v[i].cwiseAbs().maxCoeff());
  }
  INFO("max |d sigma| " << stress_err << " Pa of " << stress_scale << ", max |dx| " << x_err
                        << " m, max |dv| " << v_err << " of " << v_scale << " m/s");
  CHECK(stress_scale > 1e6);  // the layer's load has arrived
  CHECK(stress_err < 1e-9 * stress_scale);
  CHECK(x_err < 1e-12 * dx);
  CHECK(v_err < 1e-9 * v_scale);
}
