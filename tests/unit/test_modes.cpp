// classify_modes (analysis/modes.hpp): interaction modes read from the geometry of synthetic
// cracks on a lattice with a well, one HF along x and one NF along y across the HF's path.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <catch2/catch.hpp>

#include "iksph/analysis/modes.hpp"
#include "iksph/base/state.hpp"
#include "iksph/scene/fracture_network.hpp"

namespace {

using vec2 = iksph::vector_t<double, 2>;
using event = iksph::fracture_event<double, 2>;
using iksph::crack_root;
using iksph::event_kind;
using iksph::scene::mark_kind;

constexpr double dx = 0.01;  // m
constexpr double MPa = 1e6;  // Pa

double segment_distance(const vec2& p, const vec2& a, const vec2& b) {
  const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (p - (a + t * (b - a))).norm();
}

/// Lattice x0 in [-0.05, 0.40] x [-0.25, 0.25] m at dx; a well at the origin (radius 0.03 m); one
/// HF from the well to (0.10, 0); one NF along x = 0.20 from y = -0.1 to 0.1 (tips a below, b
/// above), crossed by the HF's line at (0.2, 0). Marked: particles within 1.01 dx of a primitive
/// (and inside the well), well over hydraulic over natural as in mark_domain: the NF band is the
/// columns x = 0.19 ... 0.21 and the HF's ends at x = 0.11, so the first free particle beyond the
/// HF tip is (0.12, 0) and the first on the NF's far side (0.22, 0).
struct hfnf_fixture {
  static constexpr double x_lo = -0.05, y_lo = -0.25;
  static constexpr int nx = 46, ny = 51;
  std::vector<vec2> x0;
  iksph::scene::domain_marks marks;
  iksph::scene::fracture_network<double> net;
  std::vector<event> log;
  std::vector<char> failed;

  /// `nf_x`: the NF's abscissa; `mark_nf`: whether its band is marked.
  explicit hfnf_fixture(double nf_x = 0.2, bool mark_nf = true) {
    net.wells.push_back({vec2(0, 0), 0.03});
    net.hydraulic.push_back({vec2(0.03, 0), vec2(0.10, 0)});
    net.natural.push_back({vec2(nf_x, -0.1), vec2(nf_x, 0.1)});
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) x0.emplace_back(x_lo + i * dx, y_lo + j * dx);
    const double d = 1.01 * dx;
    for (const auto& p : x0) {
      auto kind = mark_kind::none;
      if (mark_nf && segment_distance(p, net.natural[0].a, net.natural[0].b) <= d)
        kind = mark_kind::natural;
      if (segment_distance(p, net.hydraulic[0].a, net.hydraulic[0].b) <= d)
        kind = mark_kind::hydraulic;
      if (p.norm() <= net.wells[0].radius + d) kind = mark_kind::well;
      marks.kind.push_back(kind);
      marks.index.push_back(kind == mark_kind::none ? -1 : 0);
    }
    failed.assign(x0.size(), 0);
  }

  std::size_t at(const vec2& p) const {
    const auto i = std::lround((p[0] - x_lo) / dx), j = std::lround((p[1] - y_lo) / dx);
    return std::size_t(j * nx + i);
  }

  /// Failures of the unmarked particles on the segment from -> to (one each, in order), at steps
  /// step0, step0 + 1, ... and pressures p0, p0 + dp, ...; returns how many were added.
  std::size_t line(const vec2& from, const vec2& to, std::size_t step0, double p0, double dp,
                   event_kind kind = event_kind::tensile_failure) {
    const int samples = int(std::ceil((to - from).norm() / (0.25 * dx)));
    std::size_t added = 0;
    for (int s = 0; s <= samples; ++s) {
      const vec2 p = from + (to - from) * (samples ? double(s) / samples : 0.0);
      const std::size_t i = at(p);
      if (failed[i] || marks.kind[i] != mark_kind::none) continue;
      failed[i] = 1;
      const std::size_t step = step0 + added;
      log.push_back(
          {step, 1e-5 * double(step), p0 + dp * double(added), iksph::index_type(i), x0[i], kind});
      ++added;
    }
    return added;
  }

  void wet(const vec2& p, std::size_t step, double pressure) {
    const std::size_t i = at(p);
    log.push_back(
        {step, 1e-5 * double(step), pressure, iksph::index_type(i), x0[i], event_kind::wetted});
  }

  /// The HF crack from (0.12, 0) to (0.18, 0): 7 failures, steps 101-107, 20.0 ... 20.6 MPa;
  /// (0.18, 0) is 1 dx from the NF band and reaches it (step 107).
  void hf_to_nf() { REQUIRE(line(vec2(0.12, 0), vec2(0.18, 0), 101, 20 * MPa, 0.1 * MPa) == 7); }

  iksph::mode_report<double> classify(
      const iksph::mode_options<double>& opt = {},
      const std::vector<iksph::nf_face_measure<double>>& f = {}) const {
    return iksph::classify_modes(log, x0, marks, net, dx, opt, f);
  }
};

}  // namespace

TEST_CASE("classify_modes: a straight crossing", "[modes]") {
  hfnf_fixture s;
  s.hf_to_nf();
  REQUIRE(s.line(vec2(0.22, 0), vec2(0.38, 0), 201, 22 * MPa, 0.1 * MPa) == 17);
  const auto rep = s.classify();
  REQUIRE(rep.cracks.size() == 2);
  CHECK(rep.cracks[0].root == crack_root::hf_tip);
  CHECK(rep.cracks[0].root_index == 0);
  CHECK(rep.cracks[0].particles.size() == 7);
  CHECK(rep.cracks[0].length == Approx(6 * dx));
  CHECK(rep.cracks[1].root == crack_root::nf_intersection);
  CHECK(rep.cracks[1].root_index == 0);
  CHECK(rep.cracks[1].far_side);
  CHECK(rep.cracks[1].first.step == 201);
  CHECK(rep.new_failures == 24);
  CHECK(rep.balance_failures == 0);
  CHECK_FALSE(rep.runaway);
  REQUIRE(rep.hf_initiation);
  CHECK(rep.hf_initiation->step == 101);
  CHECK(rep.hf_initiation->pressure == Approx(20 * MPa));
  CHECK(rep.hf_initiation->particle == s.at(vec2(0.12, 0)));
  REQUIRE(rep.hydraulic.size() == 1);
  CHECK(rep.hydraulic[0].arms == 1);
  REQUIRE(rep.natural.size() == 1);
  const auto& nf = rep.natural[0];
  REQUIRE(nf.intersection);
  CHECK((*nf.intersection - vec2(0.2, 0)).norm() < 1e-12);
  REQUIRE(nf.reached);
  CHECK(nf.reached->step == 107);
  CHECK(nf.reached->pressure == Approx(20.6 * MPa));
  REQUIRE(nf.crossed);
  CHECK(nf.crossed->step == 201);
  CHECK(nf.crossed->pressure == Approx(22 * MPa));
  REQUIRE(nf.initiation);
  CHECK(nf.initiation->step == 201);
  CHECK_FALSE(nf.arrested);
  CHECK(nf.activated_tips.empty());
  CHECK(nf.offset_cracks.empty());
  CHECK(nf.tip_arms[0] == 0);
  CHECK(nf.tip_arms[1] == 0);
  CHECK(nf.branches == 0);
  CHECK_FALSE(nf.dilated);
  CHECK_FALSE(nf.slipped);
  const auto sum = iksph::summarise_modes(rep);
  CHECK(sum.crossing);
  CHECK_FALSE(sum.arrest);
  CHECK_FALSE(sum.activation);
  CHECK_FALSE(sum.offset);
  CHECK_FALSE(sum.branching);
  CHECK_FALSE(sum.dilation);
  REQUIRE(sum.approaching);
  CHECK(sum.approaching->step == 107);
  REQUIRE(sum.nf_initiation);
  CHECK(sum.nf_initiation->step == 201);

  SECTION("a time window that ends before the far side fails: arrest") {
    iksph::mode_options<double> opt;
    opt.last_step = 150;
    const auto w = s.classify(opt);
    CHECK(w.cracks.size() == 1);
    CHECK(w.new_failures == 7);
    CHECK_FALSE(w.natural[0].crossed);
    CHECK(w.natural[0].arrested);
  }
  SECTION("a window that starts after the HF grew: no HF initiation, crossing kept") {
    iksph::mode_options<double> opt;
    opt.first_step = 150;
    const auto w = s.classify(opt);
    CHECK_FALSE(w.hf_initiation);
    CHECK_FALSE(w.natural[0].reached);
    CHECK(w.natural[0].crossed);
    CHECK_FALSE(w.natural[0].arrested);
  }
}

TEST_CASE("classify_modes: arrest with dilation", "[modes]") {
  hfnf_fixture s;
  s.wet(vec2(0.2, 0), 110, 21 * MPa);
  SECTION("the HF crack reaches the NF first (step 107), then water (110)") {
    s.hf_to_nf();
    const auto rep = s.classify({}, {{5e-4, 2e-5, 40, 40}});  // aperture 0.05 dx, slip 0.002 dx
    const auto& nf = rep.natural[0];
    REQUIRE(nf.reached);
    CHECK(nf.reached->step == 107);
    CHECK_FALSE(nf.crossed);
    CHECK(nf.arrested);
    REQUIRE(nf.dilated);
    CHECK(*nf.dilated);
    REQUIRE(nf.slipped);
    CHECK_FALSE(*nf.slipped);
    CHECK(nf.activated_tips.empty());
    CHECK(nf.offset_cracks.empty());
    CHECK_FALSE(nf.initiation);
    const auto sum = iksph::summarise_modes(rep);
    CHECK(sum.arrest);
    CHECK(sum.dilation);
    CHECK_FALSE(sum.crossing);
    CHECK_FALSE(sum.activation);
  }
  SECTION("the HF crack stops 2 dx short of the band: reached by water (110)") {
    REQUIRE(s.line(vec2(0.12, 0), vec2(0.17, 0), 101, 20 * MPa, 0.1 * MPa) == 6);
    const auto rep = s.classify();
    REQUIRE(rep.hf_initiation);
    CHECK(rep.hf_initiation->step == 101);
    REQUIRE(rep.natural[0].reached);
    CHECK(rep.natural[0].reached->step == 110);
    CHECK(rep.natural[0].reached->pressure == Approx(21 * MPa));
    CHECK(rep.natural[0].arrested);
    CHECK_FALSE(rep.natural[0].dilated);  // no face measures given
  }
  SECTION("a small aperture and a large (negative) slip: slipped, not dilated") {
    s.hf_to_nf();
    const auto rep = s.classify({}, {{5e-5, -3e-4, 40, 40}});
    REQUIRE(rep.natural[0].dilated);
    CHECK_FALSE(*rep.natural[0].dilated);
    REQUIRE(rep.natural[0].slipped);
    CHECK(*rep.natural[0].slipped);
    CHECK_FALSE(iksph::summarise_modes(rep).dilation);
  }
}

TEST_CASE("measure_nf_faces: mean opening and slip of the particles on the two faces", "[modes]") {
  hfnf_fixture s;
  const double a = 3e-4, slip = 2e-4;  // m
  std::vector<vec2> x = s.x0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double off = s.x0[i][0] - 0.2, y = s.x0[i][1];
    if (std::abs(y) > 0.1 + 1e-9 || std::abs(off) > 2.001 * dx || std::abs(off) < 1e-9) {
      x[i] += vec2(1, 1);  // outside the span or the faces, or on the line: must not count
      continue;
    }
    x[i] += (off > 0 ? 0.5 : -0.5) * vec2(a, slip);
  }
  const auto m = iksph::measure_nf_faces(x, s.x0, s.net, dx);
  REQUIRE(m.size() == 1);
  // Tangent a -> b is +y, normal (-1, 0): the + face is x < 0.2. Two columns of 21 particles.
  CHECK(m[0].n_plus == 42);
  CHECK(m[0].n_minus == 42);
  CHECK(m[0].aperture == Approx(a));
  CHECK(m[0].slip == Approx(-slip));
  // Closing instead of opening.
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = s.x0[i] + (s.x0[i] - x[i]);
  const auto c = iksph::measure_nf_faces(x, s.x0, s.net, dx);
  CHECK(c[0].aperture == Approx(-a));
  CHECK(c[0].slip == Approx(slip));
  const auto rep = s.classify({}, c);
  REQUIRE(rep.natural[0].dilated);
  CHECK_FALSE(*rep.natural[0].dilated);
  REQUIRE(rep.natural[0].slipped);
  CHECK(*rep.natural[0].slipped);
}

TEST_CASE("classify_modes: one-tip and two-tip activation, in order", "[modes]") {
  hfnf_fixture s;
  s.hf_to_nf();
  s.wet(vec2(0.2, 0), 110, 21 * MPa);
  const vec2 b0(0.21, 0.12), b1(0.27, 0.18);  // a wing from tip b, 45 deg
  const vec2 a0(0.2, -0.12), a1(0.2, -0.2);   // straight on from tip a
  SECTION("tip b only") {
    REQUIRE(s.line(b0, b1, 301, 23 * MPa, 0.1 * MPa) == 7);
    const auto rep = s.classify();
    REQUIRE(rep.cracks.size() == 2);
    CHECK(rep.cracks[1].root == crack_root::nf_tip);
    CHECK(rep.cracks[1].tip == 1);
    const auto& nf = rep.natural[0];
    REQUIRE(nf.activated_tips.size() == 1);
    CHECK(nf.activated_tips[0].tip == 1);
    CHECK(nf.activated_tips[0].at.step == 301);
    CHECK(nf.activated_tips[0].at.pressure == Approx(23 * MPa));
    CHECK(nf.tip_arms[0] == 0);
    CHECK(nf.tip_arms[1] == 1);
    CHECK(nf.branches == 1);
    CHECK(nf.arrested);
    CHECK(nf.offset_cracks.empty());
    REQUIRE(nf.initiation);
    CHECK(nf.initiation->step == 301);
    const auto sum = iksph::summarise_modes(rep);
    CHECK(sum.activation);
    CHECK(sum.arrest);
    CHECK_FALSE(sum.branching);
    CHECK_FALSE(sum.offset);
  }
  SECTION("tip b, then tip a") {
    REQUIRE(s.line(b0, b1, 301, 23 * MPa, 0.1 * MPa) == 7);
    REQUIRE(s.line(a0, a1, 401, 24 * MPa, 0.1 * MPa) == 9);
    const auto rep = s.classify();
    const auto& nf = rep.natural[0];
    REQUIRE(nf.activated_tips.size() == 2);
    CHECK(nf.activated_tips[0].tip == 1);
    CHECK(nf.activated_tips[0].at.step == 301);
    CHECK(nf.activated_tips[1].tip == 0);
    CHECK(nf.activated_tips[1].at.step == 401);
    CHECK(nf.tip_arms[0] == 1);
    CHECK(nf.tip_arms[1] == 1);
  }
  SECTION("tip a, then tip b (the log in the other order)") {
    REQUIRE(s.line(a0, a1, 301, 23 * MPa, 0.1 * MPa) == 9);
    REQUIRE(s.line(b0, b1, 401, 24 * MPa, 0.1 * MPa) == 7);
    const auto rep = s.classify();
    const auto& nf = rep.natural[0];
    REQUIRE(nf.activated_tips.size() == 2);
    CHECK(nf.activated_tips[0].tip == 0);
    CHECK(nf.activated_tips[0].at.step == 301);
    CHECK(nf.activated_tips[1].tip == 1);
    CHECK(nf.activated_tips[1].at.step == 401);
  }
}

TEST_CASE("classify_modes: a branch at an NF tip and at the HF tip", "[modes]") {
  hfnf_fixture s;
  SECTION("two arms from tip b (one connected crack)") {
    s.hf_to_nf();
    REQUIRE(s.line(vec2(0.2, 0.12), vec2(0.2, 0.2), 301, 23 * MPa, 0.1 * MPa) == 9);
    REQUIRE(s.line(vec2(0.21, 0.12), vec2(0.27, 0.18), 311, 24 * MPa, 0.1 * MPa) == 7);
    const auto rep = s.classify();
    REQUIRE(rep.cracks.size() == 2);
    CHECK(rep.cracks[1].particles.size() == 16);
    const auto& nf = rep.natural[0];
    REQUIRE(nf.activated_tips.size() == 1);
    CHECK(nf.activated_tips[0].tip == 1);
    CHECK(nf.activated_tips[0].at.step == 301);
    CHECK(nf.tip_arms[0] == 0);
    CHECK(nf.tip_arms[1] == 2);
    CHECK(nf.branches == 2);
    CHECK(rep.hydraulic[0].arms == 1);
    CHECK(iksph::summarise_modes(rep).branching);
  }
  SECTION("a wing from tip b and band thickening back along the NF: one arm") {
    s.hf_to_nf();
    REQUIRE(s.line(vec2(0.21, 0.12), vec2(0.27, 0.18), 301, 23 * MPa, 0.1 * MPa) == 7);
    REQUIRE(s.line(vec2(0.22, 0.11), vec2(0.22, 0.03), 311, 24 * MPa, 0.1 * MPa) == 9);
    const auto rep = s.classify();
    REQUIRE(rep.cracks.size() == 2);
    CHECK(rep.cracks[1].particles.size() == 16);
    const auto& nf = rep.natural[0];
    REQUIRE(nf.activated_tips.size() == 1);
    CHECK(nf.activated_tips[0].tip == 1);
    CHECK(nf.tip_arms[1] == 1);  // the flank lies behind the tip
    CHECK(nf.branches == 1);
    CHECK_FALSE(iksph::summarise_modes(rep).branching);
  }
  SECTION("the HF forks at +-45 deg beyond its tip") {
    REQUIRE(s.line(vec2(0.12, 0), vec2(0.17, 0.05), 101, 20 * MPa, 0.1 * MPa) == 6);
    REQUIRE(s.line(vec2(0.13, -0.01), vec2(0.17, -0.05), 107, 20.6 * MPa, 0.1 * MPa) == 5);
    const auto rep = s.classify();
    REQUIRE(rep.cracks.size() == 1);
    CHECK(rep.cracks[0].root == crack_root::hf_tip);
    CHECK(rep.hydraulic[0].arms == 2);
    CHECK(rep.natural[0].branches == 0);
    CHECK_FALSE(rep.natural[0].reached);
    CHECK_FALSE(rep.natural[0].arrested);
    const auto sum = iksph::summarise_modes(rep);
    CHECK(sum.branching);
    CHECK_FALSE(sum.arrest);
  }
}

TEST_CASE("classify_modes: an offset crack", "[modes]") {
  hfnf_fixture s;
  s.hf_to_nf();
  s.wet(vec2(0.2, 0), 110, 21 * MPa);
  // Starts on the far side 5 dx from the intersection and 5 dx from tip b, runs along the HF.
  REQUIRE(s.line(vec2(0.22, 0.05), vec2(0.30, 0.05), 301, 23 * MPa, 0.1 * MPa) == 9);
  const auto rep = s.classify();
  REQUIRE(rep.cracks.size() == 2);
  CHECK(rep.cracks[1].root == crack_root::nf_along);
  CHECK(rep.cracks[1].far_side);
  const auto& nf = rep.natural[0];
  REQUIRE(nf.offset_cracks.size() == 1);
  CHECK(nf.offset_cracks[0] == 1);
  CHECK_FALSE(nf.crossed);
  CHECK(nf.arrested);
  CHECK(nf.activated_tips.empty());
  REQUIRE(nf.initiation);
  CHECK(nf.initiation->step == 301);
  const auto sum = iksph::summarise_modes(rep);
  CHECK(sum.offset);
  CHECK_FALSE(sum.crossing);
  CHECK_FALSE(sum.activation);
  CHECK(sum.arrest);
}

TEST_CASE("classify_modes: balance failures do not initiate the HF", "[modes]") {
  hfnf_fixture s;
  // A crack from the well at zero pressure during the balance (steps 10-17), then the HF.
  REQUIRE(s.line(vec2(0, 0.05), vec2(0, 0.12), 10, 0, 0) == 8);
  s.hf_to_nf();
  SECTION("balance_steps = 50: excluded") {
    iksph::mode_options<double> opt;
    opt.balance_steps = 50;
    const auto rep = s.classify(opt);
    CHECK(rep.balance_failures == 8);
    CHECK(rep.new_failures == 7);
    REQUIRE(rep.cracks.size() == 1);
    REQUIRE(rep.hf_initiation);
    CHECK(rep.hf_initiation->step == 101);
    CHECK(rep.hf_initiation->pressure == Approx(20 * MPa));
  }
  SECTION("balance_steps = 0: the balance crack is the HF initiation (at zero pressure)") {
    const auto rep = s.classify();
    CHECK(rep.balance_failures == 0);
    CHECK(rep.new_failures == 15);
    REQUIRE(rep.cracks.size() == 2);
    CHECK(rep.cracks[0].root == crack_root::well);
    REQUIRE(rep.hf_initiation);
    CHECK(rep.hf_initiation->step == 10);
    CHECK(rep.hf_initiation->pressure == 0);
  }
}

TEST_CASE("classify_modes: a runaway", "[modes]") {
  hfnf_fixture s;
  // The HF under a rising pressure (0.2 MPa a failure, 20.0 ... 21.2 MPa), then 20 failures from
  // the well at a flat 21.2 MPa: the 20 failures ending at the 26th (step 126) came with no rise.
  REQUIRE(s.line(vec2(0.12, 0), vec2(0.18, 0), 101, 20 * MPa, 0.2 * MPa) == 7);
  SECTION("flat pressure") {
    REQUIRE(s.line(vec2(0, 0.05), vec2(0, 0.24), 108, 21.2 * MPa, 0) == 20);
    const auto rep = s.classify();
    REQUIRE(rep.runaway);
    CHECK(rep.runaway->step == 126);
    CHECK(rep.runaway->pressure == Approx(21.2 * MPa));
  }
  SECTION("the pressure keeps rising 0.2 MPa a failure: no runaway") {
    REQUIRE(s.line(vec2(0, 0.05), vec2(0, 0.24), 108, 21.4 * MPa, 0.2 * MPa) == 20);
    CHECK_FALSE(s.classify().runaway);
  }
}

TEST_CASE("classify_modes: a crack shorter than the minimum length is ignored", "[modes]") {
  hfnf_fixture s;
  SECTION("5 failures, 4 dx") {
    REQUIRE(s.line(vec2(0.12, 0), vec2(0.16, 0), 101, 20 * MPa, 0.1 * MPa) == 5);
    const auto rep = s.classify();
    CHECK(rep.new_failures == 5);
    CHECK(rep.cracks.empty());
    CHECK_FALSE(rep.hf_initiation);
    CHECK(rep.hydraulic[0].arms == 0);
  }
  SECTION("6 failures, 5 dx: a crack") {
    REQUIRE(s.line(vec2(0.12, 0), vec2(0.17, 0), 101, 20 * MPa, 0.1 * MPa) == 6);
    const auto rep = s.classify();
    CHECK(rep.cracks.size() == 1);
    REQUIRE(rep.hf_initiation);
    CHECK(rep.hf_initiation->step == 101);
  }
  SECTION("failures of marked particles (the NF band) are ignored") {
    for (const double y : {-0.05, -0.04, -0.03, -0.02, -0.01, 0.0, 0.01, 0.02})
      s.log.push_back({5, 5e-5, 0, iksph::index_type(s.at(vec2(0.2, y))), vec2(0.2, y),
                       event_kind::shear_failure});
    const auto rep = s.classify();
    CHECK(rep.new_failures == 0);
    CHECK(rep.cracks.empty());
    CHECK_FALSE(rep.natural[0].initiation);
  }
}

TEST_CASE("classify_modes: band thickening beside the NF is not a crossing", "[modes]") {
  hfnf_fixture s;
  s.hf_to_nf();
  // Two columns on the far side, 2 and 3 dx from the NF line, from y = -0.04 to 0.04: 8 dx long,
  // rooted at the intersection, but along the NF (53 deg off the HF at its farthest member).
  REQUIRE(s.line(vec2(0.22, 0), vec2(0.22, 0.04), 201, 22 * MPa, 0.1 * MPa) == 5);
  REQUIRE(s.line(vec2(0.22, -0.01), vec2(0.22, -0.04), 206, 22.5 * MPa, 0.1 * MPa) == 4);
  REQUIRE(s.line(vec2(0.23, -0.04), vec2(0.23, 0.04), 210, 22.9 * MPa, 0.1 * MPa) == 9);
  const auto rep = s.classify();
  REQUIRE(rep.cracks.size() == 2);
  CHECK(rep.cracks[1].root == crack_root::nf_intersection);
  CHECK(rep.cracks[1].far_side);
  CHECK(rep.cracks[1].length == Approx(std::sqrt(65.0) * dx));
  CHECK_FALSE(rep.natural[0].crossed);
  CHECK(rep.natural[0].arrested);
  CHECK(rep.natural[0].offset_cracks.empty());
  CHECK_FALSE(iksph::summarise_modes(rep).crossing);
  SECTION("the same thickening that then runs on along the HF is a crossing") {
    REQUIRE(s.line(vec2(0.24, 0), vec2(0.30, 0), 301, 24 * MPa, 0.1 * MPa) == 7);
    const auto r2 = s.classify();
    REQUIRE(r2.natural[0].crossed);
    CHECK(r2.natural[0].crossed->step == 201);
    CHECK_FALSE(r2.natural[0].arrested);
  }
}

TEST_CASE("classify_modes: an NF line separates its sides even without a marked band", "[modes]") {
  // The NF at x = 0.2045 between two lattice columns, nothing marked on it: (0.20, 0) and
  // (0.21, 0) are 1 dx apart but on two sides, so the HF crack and the far crack stay apart.
  // (0.19, 0), 1.45 dx from the line, is the HF crack's first member to reach it (step 108).
  hfnf_fixture s(0.2045, false);
  REQUIRE(s.line(vec2(0.12, 0), vec2(0.20, 0), 101, 20 * MPa, 0.1 * MPa) == 9);
  REQUIRE(s.line(vec2(0.21, 0), vec2(0.30, 0), 201, 22 * MPa, 0.1 * MPa) == 10);
  const auto rep = s.classify();
  REQUIRE(rep.cracks.size() == 2);
  CHECK(rep.cracks[0].root == crack_root::hf_tip);
  CHECK(rep.cracks[0].particles.size() == 9);
  CHECK(rep.cracks[1].root == crack_root::nf_intersection);
  const auto& nf = rep.natural[0];
  REQUIRE(nf.intersection);
  CHECK((*nf.intersection - vec2(0.2045, 0)).norm() < 1e-12);
  REQUIRE(nf.reached);
  CHECK(nf.reached->step == 108);
  REQUIRE(nf.crossed);
  CHECK(nf.crossed->step == 201);
  CHECK_FALSE(nf.arrested);
}
