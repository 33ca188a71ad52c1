// The HF-NF model builder (scene::build_hfnf, scene/hfnf_model.hpp) and scene::boundary_layers,
// against counts, distances and stresses computed here independently.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include <catch2/catch.hpp>

#include "iksph/base/material.hpp"
#include "iksph/base/state.hpp"
#include "iksph/eos/linear.hpp"
#include "iksph/eos/mie_grueneisen.hpp"
#include "iksph/scene/hfnf_model.hpp"

#include "support/throws.hpp"

namespace {

using vec = iksph::vector_t<double, 2>;
using tens = iksph::tensor_t<double, 2>;
using iksph::scene::mark_kind;
using iksph::testing::require_throws_naming;

const auto rock = iksph::elastic_material<>::from_young(17e9, 0.14, 2600);

iksph::mie_grueneisen<double> rock_eos() {
  return iksph::mie_grueneisen<double>({2600, rock.bulk_modulus()});
}

/// The paper's model at `cells` particles per side, h = 1.3 dx, cubic-spline support 2h.
iksph::scene::hfnf_model<> paper(int cells) {
  iksph::scene::hfnf_model<> m;
  m.dx = 1.0 / cells;
  m.network = iksph::scene::paper_fracture_network<double>();
  m.support = 2 * (1.3 * m.dx);
  return m;
}

double distance_to_segment(const vec& p, const vec& a, const vec& b) {
  const vec ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

/// What the domain search must mark at x, or nullopt-like `ambiguous` where the discretisation
/// of the search points (spacing s) decides: a primitive claims x surely within d - s/2 of it
/// (every point of a segment or circle lies within s/2 of a search point; the well's chords of
/// length <= s sag by < s/2 as well), and surely not beyond d.
struct expected_mark {
  mark_kind kind = mark_kind::none;
  int index = -1;
  bool ambiguous = false;
};

expected_mark expect_mark(const vec& x, const iksph::scene::fracture_network<>& net, double d,
                          double s) {
  // Claims in the order of mark_domain's priority: a well over a hydraulic fracture over a
  // natural fracture.
  enum class claim { no, maybe, yes };
  auto judge = [&](double dist) {
    return dist <= d - s / 2 ? claim::yes : dist <= d ? claim::maybe : claim::no;
  };
  expected_mark e;
  auto consider = [&](mark_kind kind, const std::vector<claim>& claims) {
    if (e.kind != mark_kind::none && !e.ambiguous) return;  // a higher priority holds it
    for (std::size_t k = 0; k < claims.size(); ++k) {
      if (claims[k] == claim::maybe) e.ambiguous = true;
      if (claims[k] == claim::yes && (e.kind == mark_kind::none || e.ambiguous)) {
        // Two primitives of one kind surely claiming one particle do not occur here.
        e = {kind, int(k), e.ambiguous};
        return;
      }
    }
  };
  std::vector<claim> wells;
  for (const auto& w : net.wells) {
    const double r = (x - w.centre).norm();
    wells.push_back(r <= w.radius ? claim::yes : judge(r - w.radius));
  }
  consider(mark_kind::well, wells);
  std::vector<claim> hf, nf;
  for (const auto& f : net.hydraulic) hf.push_back(judge(distance_to_segment(x, f.a, f.b)));
  consider(mark_kind::hydraulic, hf);
  for (const auto& f : net.natural) nf.push_back(judge(distance_to_segment(x, f.a, f.b)));
  consider(mark_kind::natural, nf);
  return e;
}

/// The plane-strain Kirsch field (no wall pressure), tension positive, written out here: far
/// compressions S1 along x and S2 along y, hole radius a at the origin.
tens kirsch_closed_form(const vec& x, double a, double s1, double s2) {
  const double r = x.norm(), th = std::atan2(x[1], x[0]);
  const double q2 = a * a / (r * r), q4 = q2 * q2, A = (s1 + s2) / 2, B = (s1 - s2) / 2;
  const double c2 = std::cos(2 * th), s2t = std::sin(2 * th);
  const double srr = A * (1 - q2) + B * (1 - 4 * q2 + 3 * q4) * c2;  // compression positive
  const double stt = A * (1 + q2) - B * (1 + 3 * q4) * c2;
  const double srt = -B * (1 + 2 * q2 - 3 * q4) * s2t;
  const double c = std::cos(th), s = std::sin(th);
  tens out;
  out(0, 0) = srr * c * c + stt * s * s - 2 * srt * s * c;
  out(1, 1) = srr * s * s + stt * c * c + 2 * srt * s * c;
  out(0, 1) = out(1, 0) = (srr - stt) * s * c + srt * (c * c - s * s);
  return -out;
}

}  // namespace

TEST_CASE("boundary_layers: ceil(support / dx), rounding just above a whole number ignored",
          "[scene][hfnf_model]") {
  using iksph::scene::boundary_layers;
  // h = 1.3 dx and a support of 2h: 3 layers at every resolution the cases use.
  for (const int n : {40, 50, 60, 80, 100, 120, 300}) {
    const double dx = 1.0 / n;
    CHECK(boundary_layers(2 * (1.3 * dx), dx) == 3);
  }
  // h = 1.5 dx at dx = 1/40 m (scenes/examples/options.toml): support / dx rounds to
  // 3.0000000000000004, which a plain ceil takes for 4 layers.
  {
    const double dx = 1.0 / 40, support = 2 * (1.5 * dx);
    REQUIRE(support / dx > 3);
    REQUIRE(std::ceil(support / dx) == 4);
    CHECK(boundary_layers(support, dx) == 3);
  }
  CHECK(boundary_layers(2.0, 1.0) == 2);
  CHECK(boundary_layers(4.0, 1.0) == 4);
  CHECK(boundary_layers(3.0 + 1e-6, 1.0) == 4);  // a real excess still counts
  CHECK(boundary_layers(3.001, 1.0) == 4);
  CHECK(boundary_layers(2.999, 1.0) == 3);
  CHECK(boundary_layers(0.5, 1.0) == 1);
  CHECK(boundary_layers(3.0000002f, 1.0f) == 3);  // float: 16 epsilons of tolerance
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  for (const double bad : {0.0, -1.0, inf, nan}) {
    require_throws_naming([&] { (void)boundary_layers(bad, 0.01); }, "'support'");
    require_throws_naming([&] { (void)boundary_layers(0.026, bad); }, "'dx'");
  }
  require_throws_naming([&] { (void)boundary_layers(1e300, 1e-300); }, "'support'");
}

TEST_CASE("paper_fracture_network: the paper's well, hydraulic and natural fractures",
          "[scene][hfnf_model]") {
  const auto net = iksph::scene::paper_fracture_network<double>();
  REQUIRE(net.wells.size() == 1);
  REQUIRE(net.hydraulic.size() == 2);
  REQUIRE(net.natural.size() == 2);
  CHECK(net.wells[0].centre == vec(0, 0));
  CHECK(net.wells[0].radius == 0.02);
  CHECK(net.hydraulic[0].a == vec(0.02, 0));
  CHECK(net.hydraulic[0].b == vec(0.12, 0));
  CHECK(net.hydraulic[1].a == vec(-0.02, 0));
  CHECK(net.hydraulic[1].b == vec(-0.12, 0));
  for (int k = 0; k < 2; ++k) {
    const auto& f = net.natural[std::size_t(k)];
    const vec mid = (f.a + f.b) / 2, d = f.b - f.a;
    CHECK(mid[0] == Approx(k == 0 ? 0.25 : -0.25).margin(1e-15));
    CHECK(mid[1] == Approx(0).margin(1e-15));
    CHECK(d.norm() == Approx(0.2).epsilon(1e-14));
    CHECK(std::atan2(d[1], d[0]) * 180 / std::numbers::pi == Approx(50).epsilon(1e-12));
  }
  const auto other = iksph::scene::paper_fracture_network(0.03, 0.1, 0.15, 0.3, 30.0);
  CHECK(other.wells[0].radius == 0.03);
  CHECK(other.hydraulic[1].b == vec(-0.1, 0));
  const vec d = other.natural[1].b - other.natural[1].a;
  CHECK(d.norm() == Approx(0.15).epsilon(1e-14));
  CHECK(std::atan2(d[1], d[0]) * 180 / std::numbers::pi == Approx(30).epsilon(1e-12));
  CHECK((other.natural[1].a + other.natural[1].b)[0] / 2 == Approx(-0.3).epsilon(1e-14));
}

TEST_CASE("build_hfnf: the paper's model, particles, layer, marks and in-situ stress",
          "[scene][hfnf_model]") {
  const int n = 50;  // dx = 2 cm
  const auto m = paper(n);
  const auto eos = rock_eos();
  const auto sc = iksph::scene::build_hfnf(m, eos);
  const auto& ps = sc.particles;
  const double dx = 0.02;

  // The lattice and three layers outside every side (support 2.6 dx).
  REQUIRE(ps.n_real == std::size_t(n * n));
  CHECK(sc.layers == 3);
  CHECK(sc.dx == m.dx);
  CHECK(ps.boundary_count() == std::size_t((n + 6) * (n + 6) - n * n));
  CHECK(sc.boundary.partner.size() == ps.boundary_count());
  CHECK(sc.boundary.sigma_far == m.far_field());
  CHECK(sc.boundary.sigma_far(0, 0) == -10e6);
  CHECK(sc.boundary.sigma_far(1, 1) == -10e6);
  CHECK(sc.boundary.ramp_steps == 0);
  REQUIRE(sc.x0.size() == ps.n_real);
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    CHECK(sc.x0[i] == ps.x[i]);
    CHECK(std::max(std::abs(ps.x[i][0]), std::abs(ps.x[i][1])) < 0.5);
  }
  for (std::size_t g = ps.n_real; g < ps.size(); ++g) {
    const double out = std::max(std::abs(ps.x[g][0]), std::abs(ps.x[g][1]));
    CHECK(out > 0.5);
    CHECK(out < 0.5 + 3 * dx);
    CHECK(ps.rho[g] == 2600);  // the layer takes the densities before the initial stress
    // The partner is the nearest real particle of the clamped lattice site.
    const auto q = sc.boundary.partner[g - ps.n_real];
    const vec clamp(std::clamp(ps.x[g][0], -0.49, 0.49), std::clamp(ps.x[g][1], -0.49, 0.49));
    CHECK((ps.x[q] - clamp).norm() < 1e-12);
  }
  CHECK(sc.network.wells.size() == 1);
  CHECK(sc.network.natural.size() == 2);
  CHECK(sc.network.natural[1].a == m.network.natural[1].a);

  // The marks against the distances to the well and the fractures.
  REQUIRE(sc.marks.kind.size() == ps.n_real);
  std::size_t decided = 0, counts[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    const auto kind = sc.marks.kind[i];
    ++counts[static_cast<int>(kind)];
    const auto expected =
        static_cast<std::uint8_t>(kind == mark_kind::none      ? iksph::particle_state::intact
                                  : kind == mark_kind::natural ? iksph::particle_state::damaged
                                                               : iksph::particle_state::water);
    CHECK(ps.state[i] == expected);
    const auto e = expect_mark(ps.x[i], m.network, 0.6 * dx, 0.25 * dx);
    if (e.ambiguous) continue;
    ++decided;
    INFO("particle " << i << " at (" << ps.x[i][0] << ", " << ps.x[i][1] << ")");
    CHECK(kind == e.kind);
    CHECK(sc.marks.index[i] == e.index);
  }
  CHECK(decided > ps.n_real * 9 / 10);
  // The well: the 4 particles at (+-0.01, +-0.01) inside r = 0.02 and those within 0.6 dx of
  // its circle; each fracture marks a strip of one or two rows.
  CHECK(counts[int(mark_kind::well)] >= 4);
  CHECK(counts[int(mark_kind::hydraulic)] >= 2 * 4);  // 10 cm / 2 cm, both sides
  CHECK(counts[int(mark_kind::natural)] >= 2 * 10);   // 20 cm / 2 cm, both
  CHECK(counts[int(mark_kind::none)] > ps.n_real - 200);

  // The in-situ stress: sigma = far field, sigma_zz = nu (sigma_xx + sigma_yy), e = 0 and the
  // density the EOS maps to p.
  const double szz = -0.14 * 20e6, p = (20e6 - szz) / 3;
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    const tens sigma = ps.stress(i);
    CHECK(sigma(0, 0) == Approx(-10e6).epsilon(1e-12));
    CHECK(sigma(1, 1) == Approx(-10e6).epsilon(1e-12));
    CHECK(std::abs(sigma(0, 1)) <= 1e-6);
    CHECK(ps.p[i] == Approx(p).epsilon(1e-12));
    CHECK(ps.stress_zz(i) == Approx(szz).epsilon(1e-12));
    CHECK(eos.pressure(ps.rho[i], 0) == Approx(p).epsilon(1e-9));
    CHECK(ps.e[i] == 0);
  }
}

TEST_CASE("build_hfnf: Kirsch start, stress-free start with a ramp, layers given or from h",
          "[scene][hfnf_model]") {
  const auto eos = rock_eos();
  SECTION("kirsch: the closed form around the well, the far field inside it") {
    auto m = paper(50);
    m.sigma_x = 12e6;
    m.sigma_y = 8e6;
    m.initial = iksph::scene::hfnf_initial_stress::kirsch;
    const auto sc = iksph::scene::build_hfnf(m, eos);
    const auto& ps = sc.particles;
    const double a = 0.02;
    std::size_t inside = 0;
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      const vec& x = ps.x[i];
      const bool in = x.norm() < a;
      inside += in;
      tens expected;
      if (in)
        expected << -12e6, 0, 0, -8e6;
      else
        expected = kirsch_closed_form(x, a, 12e6, 8e6);
      const tens sigma = ps.stress(i);
      INFO("particle at (" << x[0] << ", " << x[1] << ")");
      CHECK((sigma - expected).norm() <= 1e-6 * 12e6);
      CHECK(ps.stress_zz(i) == Approx(0.14 * expected.trace()).epsilon(1e-9));
    }
    CHECK(inside == 4);
    // The closed form written here, at the wall: hoop stress 3 S_y - S_x = 12 MPa (compression)
    // on the x axis and 3 S_x - S_y = 28 MPa on the y axis, radial stress 0.
    CHECK(kirsch_closed_form(vec(a, 0), a, 12e6, 8e6)(1, 1) == Approx(-12e6).epsilon(1e-12));
    CHECK(kirsch_closed_form(vec(0, a), a, 12e6, 8e6)(0, 0) == Approx(-28e6).epsilon(1e-12));
    CHECK(std::abs(kirsch_closed_form(vec(0, a), a, 12e6, 8e6)(1, 1)) <= 1e-6);
    CHECK(sc.boundary.sigma_far(0, 0) == -12e6);
    CHECK(sc.boundary.sigma_far(1, 1) == -8e6);
  }
  SECTION("none: stress free at rho0, the layer ramped, explicit layer count") {
    auto m = paper(40);
    m.initial = iksph::scene::hfnf_initial_stress::none;
    m.ramp_steps = 1500;
    m.layers = 4;
    const auto sc = iksph::scene::build_hfnf(m, eos);
    const auto& ps = sc.particles;
    CHECK(sc.layers == 4);
    CHECK(ps.boundary_count() == std::size_t(48 * 48 - 40 * 40));
    CHECK(sc.boundary.ramp_steps == 1500);
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      CHECK(ps.p[i] == 0);
      CHECK(ps.rho[i] == 2600);
      CHECK(ps.stress(i).norm() == 0);
    }
  }
  SECTION("the layer count from the support: h = 1.5 dx at dx = 1/40 m gives 3, not 4") {
    auto m = paper(40);
    m.support = 2 * (1.5 * m.dx);
    m.plate = {vec(-0.5, -0.5), vec(0.5, 0.5)};
    const auto sc =
        iksph::scene::build_hfnf(m, iksph::linear_eos<double>(rock.bulk_modulus(), 2600));
    CHECK(sc.layers == 3);
    CHECK(sc.particles.boundary_count() == std::size_t(46 * 46 - 40 * 40));
  }
  SECTION("another plate: a 0.8 m x 0.6 m box off the origin") {
    auto m = paper(50);  // dx = 2 cm: 40 x 30 particles
    m.plate = {vec(-0.3, -0.4), vec(0.5, 0.2)};
    m.network = iksph::scene::paper_fracture_network(0.02, 0.1, 0.1, 0.2, 90.0);
    const auto sc = iksph::scene::build_hfnf(m, eos);
    CHECK(sc.particles.n_real == std::size_t(40 * 30));
    CHECK(sc.particles.boundary_count() == std::size_t(46 * 36 - 40 * 30));
  }
}

TEST_CASE("build_hfnf: bad descriptions throw, naming the field", "[scene][hfnf_model]") {
  const auto eos = rock_eos();
  auto m = paper(40);
  {
    auto b = m;
    b.support = 0;
    require_throws_naming([&] { (void)iksph::scene::build_hfnf(b, eos); }, "'support'");
    b.layers = 3;  // an explicit count needs no support
    CHECK_NOTHROW(iksph::scene::build_hfnf(b, eos));
  }
  {
    auto b = m;
    b.layers = -1;
    require_throws_naming([&] { (void)iksph::scene::build_hfnf(b, eos); }, "'layers'");
  }
  {
    auto b = m;
    b.search_radius_dx = 0;
    require_throws_naming([&] { (void)iksph::scene::build_hfnf(b, eos); }, "'search_radius_dx'");
  }
  {
    auto b = m;
    b.point_spacing_dx = 1;
    require_throws_naming([&] { (void)iksph::scene::build_hfnf(b, eos); }, "'point_spacing_dx'");
  }
  {
    auto b = m;
    b.sigma_y = std::nan("");
    require_throws_naming([&] { (void)iksph::scene::build_hfnf(b, eos); }, "'sigma_y'");
  }
  {
    auto b = m;
    b.initial = iksph::scene::hfnf_initial_stress::kirsch;
    b.network.wells.push_back({vec(0.3, 0.3), 0.02});
    require_throws_naming([&] { (void)iksph::scene::build_hfnf(b, eos); }, "'initial'");
    b.network.wells.clear();
    require_throws_naming([&] { (void)iksph::scene::build_hfnf(b, eos); }, "'initial'");
  }
  {
    auto b = m;
    b.poisson = 0.5;
    require_throws_naming([&] { (void)iksph::scene::build_hfnf(b, eos); }, "'poisson'");
  }
  {
    auto b = m;
    b.dx = 0.03;  // 1 m is not a whole number of 3 cm
    require_throws_naming([&] { (void)iksph::scene::build_hfnf(b, eos); }, "'domain'");
  }
  {
    auto b = m;
    b.network.natural[0].b = vec(0.7, 0.1);  // leaves the plate
    require_throws_naming([&] { (void)iksph::scene::build_hfnf(b, eos); }, "'natural'");
  }
}
