// Contact and friction for failed particles, and the natural fracture as a weak plane
// (contact/coulomb.hpp), against closed forms: a closed slit carries its normal stress, a
// pressurised slit reopens at its normal stress, Jaeger's plane of weakness, Warpinski-Teufel's
// opening and slip of a natural fracture reached by water.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "iksph/base/material.hpp"
#include "iksph/contact/coulomb.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/drive/checkpoint.hpp"
#include "iksph/presets/hydrofrac.hpp"
#include "iksph/presets/two_phase_iksph.hpp"
#include "iksph/scene/contact_planes.hpp"
#include "iksph/scene/hfnf_model.hpp"

namespace {

using paper = iksph::presets::two_phase_iksph<2>;
using with_contact = iksph::presets::hydrofrac<2>;
using vec = iksph::vector_t<double, 2>;
constexpr double pi = 3.14159265358979323846;

/// A square plate of side 2 `half` with `cells` particles across, held by the confining layer at
/// sigma_x, sigma_y (compression positive) and started in situ, with the fractures of `net`.
struct plate_spec {
  int cells = 80;
  double half = 0.1;
  double sx = 10e6, sy = 20e6;
  iksph::scene::fracture_network<double> net;
  // Rock: the paper's (E 17 GPa, nu 0.14); strength by default the paper's.
  double cohesion = 25e6, friction_deg = 45, tensile = 25.5e6;
  std::size_t balance_steps = 3000000;  // no water pressure unless a test ramps it
  double initial_pressure = 0, rate = 0, max_pressure = 1e12;
  std::vector<iksph::scene::natural_fracture_properties<double>> nf{{}};
};

template <class Config>
struct plate_run {
  iksph::stepper<Config> s;
  iksph::scene::domain_marks marks;
  std::vector<vec> x0;
  double dx;
};

template <class Config>
plate_run<Config> make_plate(const plate_spec& sp) {
  const auto mat = iksph::elastic_material<>::from_young(17e9, 0.14, 2600);
  const double dx = 2 * sp.half / sp.cells, h = 1.3 * dx;
  const typename Config::kernel kernel(h);
  const typename Config::eos eos({mat.density, mat.bulk_modulus()});
  iksph::scene::hfnf_model<> m;
  m.plate = {vec(-sp.half, -sp.half), vec(sp.half, sp.half)};
  m.dx = dx;
  m.density = mat.density;
  m.network = sp.net;
  m.sigma_x = sp.sx, m.sigma_y = sp.sy;
  m.support = kernel.support();
  m.poisson = 0.14;
  auto sc = iksph::scene::build_hfnf(m, eos);
  typename iksph::stepper<Config>::policies pol{kernel, eos,
                                                typename Config::stress_model(mat.shear_modulus()),
                                                typename Config::integrator(0.3)};
  pol.boundary = sc.boundary;
  pol.fracture = typename Config::fracture(sp.cohesion, sp.friction_deg * pi / 180, sp.tensile);
  pol.fluid_loading.schedule.balance_steps = sp.balance_steps;
  pol.fluid_loading.schedule.initial_pressure = sp.initial_pressure;
  pol.fluid_loading.schedule.rate = sp.rate;
  pol.fluid_loading.schedule.max_pressure = sp.max_pressure;
  if constexpr (iksph::contact_t<Config>::enabled)
    iksph::scene::assign_contact_planes(pol.contact, sc, sp.nf);
  auto marks = sc.marks;
  auto x0 = sc.x0;
  return {iksph::stepper<Config>(std::move(sc.particles), pol), std::move(marks), std::move(x0),
          dx};
}

template <class S>
std::size_t failures(const S& s) {
  std::size_t n = 0;
  for (const auto& e : s.events()) n += e.kind != iksph::event_kind::wetted;
  return n;
}

/// Mean sigma_yy (compression positive, Pa) of the intact face rows of a slit along x at y = 0
/// (|y| within [1, 2] dx), over |x| < xmax.
template <class R>
double face_normal_stress(const R& r, double xmax) {
  const auto& ps = r.s.particles();
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    const double y = std::abs(r.x0[i][1]);
    if (ps.state[i] == 0 && y > 0.9 * r.dx && y < 1.9 * r.dx && std::abs(r.x0[i][0]) < xmax) {
      sum += -ps.stress(i)(1, 1);
      ++n;
    }
  }
  return n ? sum / n : 0;
}

/// Opening of a slit along x at y = 0: mean u_y of the face rows above minus below, |x| < xmax.
template <class R>
double slit_aperture(const R& r, double xmax) {
  const auto& ps = r.s.particles();
  double up = 0, down = 0;
  int nu = 0, nd = 0;
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    const double y = r.x0[i][1];
    if (std::abs(r.x0[i][0]) >= xmax || ps.state[i] != 0) continue;
    const double u = ps.x[i][1] - r.x0[i][1];
    if (y > 0.9 * r.dx && y < 1.9 * r.dx) up += u, ++nu;
    if (y < -0.9 * r.dx && y > -1.9 * r.dx) down += u, ++nd;
  }
  return up / nu - down / nd;
}

plate_spec closed_slit(bool water) {
  plate_spec sp;
  const iksph::scene::segment<double> slit{vec(-0.04, 0), vec(0.04, 0)};
  (water ? sp.net.hydraulic : sp.net.natural).push_back(slit);
  return sp;
}

}  // namespace

TEST_CASE("a closed slit under compression carries its normal stress with contact",
          "[validation][contact]") {
  // A 2-row slit (16 dx half-length) at p = 0 under sigma_y = 20, sigma_x = 10 MPa, started in
  // situ: with Coulomb contact it stays closed and carries 20 MPa; the paper's open slot (stress
  // free) releases its faces.
  auto c = make_plate<with_contact>(closed_slit(false));
  auto o = make_plate<paper>(closed_slit(false));
  c.s.run(3000);
  o.s.run(3000);
  const double sc = face_normal_stress(c, 0.03), so = face_normal_stress(o, 0.03);
  std::printf(
      "closed slit 80 x 80, 3000 steps: contact %zu failures, face sigma_yy %.3f MPa (%+.2f%% of "
      "20); open slot %zu failures, face sigma_yy %.3f MPa\n",
      failures(c.s), sc / 1e6, 100 * (sc / 20e6 - 1), failures(o.s), so / 1e6);
  CHECK(failures(c.s) == 0);
  CHECK(std::abs(sc / 20e6 - 1) < 0.02);
  CHECK(std::abs(so / 20e6 - 1) > 0.1);  // the paper's slot does not: the check discriminates
}

TEST_CASE("a pressurised closed slit reopens at its normal stress", "[validation][contact]") {
  // The slit filled with water (a hydraulic fracture), p ramped from 16 MPa at 1 kPa/step; rock
  // made too strong to fail so that the tips stay put. The aperture is zero until p reaches
  // sigma_n = 20 MPa and then grows linearly: its line over 22-26 MPa meets zero at p_open.
  plate_spec sp = closed_slit(true);
  sp.cohesion = 1e10, sp.tensile = 1e10;
  sp.balance_steps = 100, sp.initial_pressure = 16e6, sp.rate = 1000, sp.max_pressure = 27e6;
  auto r = make_plate<with_contact>(sp);
  // Quasi-static: dynamic relaxation, damping near critical for the plate's lowest mode.
  r.s.policy().integrator.set_damping(2 * pi * 1700 / 0.2);
  std::vector<double> ps, ap;
  double closed_max = 0;
  while (r.s.water_pressure() < 26e6) {
    r.s.run(50);
    const double p = r.s.water_pressure(), a = slit_aperture(r, 0.02);
    if (p > 16e6 && p < 19.5e6) closed_max = std::max(closed_max, std::abs(a));
    if (p >= 22e6) ps.push_back(p), ap.push_back(a);
  }
  // Least-squares line a = k (p - p_open).
  double mp = 0, ma = 0;
  for (std::size_t k = 0; k < ps.size(); ++k) mp += ps[k], ma += ap[k];
  mp /= ps.size(), ma /= ps.size();
  double sxy = 0, sxx = 0;
  for (std::size_t k = 0; k < ps.size(); ++k)
    sxy += (ps[k] - mp) * (ap[k] - ma), sxx += (ps[k] - mp) * (ps[k] - mp);
  const double slope = sxy / sxx, p_open = mp - ma / slope;
  std::printf(
      "reopening slit: aperture below 19.5 MPa at most %.3g m; %.3g m/MPa above; opens at %.3f "
      "MPa (%+.2f%% of sigma_n = 20), %zu failures\n",
      closed_max, slope * 1e6, p_open / 1e6, 100 * (p_open / 20e6 - 1), failures(r.s));
  CHECK(slope > 0);
  CHECK(std::abs(p_open / 20e6 - 1) < 0.03);
  CHECK(closed_max < 0.05 * slope * 1e6);  // closed: under 5% of the opening per MPa

  // Closing: p dropped to 10 MPa (below sigma_n): the faces come back. The slit then closes
  // only in part (docs/contact.md, "Not yet"): of a 2-row slit's column both particles must
  // close to carry load, and a closed one whose partner row is still open is pushed from one
  // side only and reopens. Measured: 16 of 64 particles closed, face sigma_yy 7.4 MPa of 20.
  // Asserted: the faces came back (no longer open); reported: the rest.
  const double open_aperture = slit_aperture(r, 0.02);
  std::size_t open_before = 0;
  const auto& part = r.s.particles();
  auto count_open = [&] {
    std::size_t n = 0;
    for (std::size_t i = 0; i < part.n_real; ++i)
      n += part.state[i] != 0 && r.s.policy().contact.is_open(i);
    return n;
  };
  open_before = count_open();
  auto& sched = r.s.policy().fluid_loading.schedule;
  sched.initial_pressure = 10e6, sched.rate = 0, sched.max_pressure = 10e6;
  r.s.run(4000);
  const double closed_aperture = slit_aperture(r, 0.02), face = face_normal_stress(r, 0.03);
  const std::size_t open_after = count_open();
  std::printf(
      "closing slit: p 26 -> 10 MPa: aperture %.3g m -> %.3g m, open particles %zu -> %zu, face "
      "sigma_yy %.3f MPa (%+.2f%% of 20), %zu failures\n",
      open_aperture, closed_aperture, open_before, open_after, face / 1e6, 100 * (face / 20e6 - 1),
      failures(r.s));
  CHECK(open_before == 64);
  CHECK(open_after < open_before);
  CHECK(closed_aperture < 0.05 * open_aperture);
  WARN("closing is partial: " << open_after << " of 64 slit particles still open, face sigma_yy "
                              << face / 1e6 << " MPa of 20");
}

namespace {

/// The first failure event of a particle marked natural: {pressure, kind}; pressure < 0 if none.
template <class R>
std::pair<double, iksph::event_kind> first_nf_failure(const R& r) {
  for (const auto& e : r.s.events())
    if (e.kind != iksph::event_kind::wetted &&
        r.marks.kind[e.particle] == iksph::scene::mark_kind::natural)
      return {e.pressure, e.kind};
  return {-1, iksph::event_kind::wetted};
}

iksph::scene::natural_fracture_properties<double> weak(double c, double mu, double t) {
  return {iksph::scene::natural_fracture_model::weak_plane, c, mu, t};
}

/// A plate under sigma_3 = 5 MPa along x and sigma_1 = ratio sigma_3 along y, with a weak plane
/// through the centre at beta to sigma_1: whether the plane slips within 20 steps (and how many
/// rock particles failed).
std::pair<bool, std::size_t> jaeger_slips(double beta_deg, double ratio, double mu) {
  plate_spec sp;
  sp.cells = 40, sp.half = 0.05;
  sp.sx = 5e6, sp.sy = ratio * 5e6;
  const double b = beta_deg * pi / 180;
  const vec d(std::sin(b), std::cos(b));
  sp.net.natural.push_back({-0.04 * d, 0.04 * d});
  sp.nf = {weak(0, mu, 0)};
  auto r = make_plate<with_contact>(sp);
  r.s.run(20);
  bool slip = false;
  std::size_t rock = 0;
  for (const auto& e : r.s.events()) {
    if (e.kind == iksph::event_kind::wetted) continue;
    if (r.marks.kind[e.particle] == iksph::scene::mark_kind::natural)
      slip = slip || e.kind == iksph::event_kind::shear_failure;
    else
      ++rock;
  }
  return {slip, rock};
}

}  // namespace

TEST_CASE("a plane of weakness slips at Jaeger's stress ratio", "[validation][contact]") {
  // Cohesionless plane, mu = 0.6, at beta = 30 deg to sigma_1: slip when
  // sigma_1 / sigma_3 > (1 + mu / tan beta) / (1 - mu tan beta) = 3.120. Bisection on the ratio.
  const double mu = 0.6, beta = 30, tb = std::tan(beta * pi / 180);
  const double jaeger = (1 + mu / tb) / (1 - mu * tb);
  double lo = 1.0, hi = 6.0;
  REQUIRE(!jaeger_slips(beta, lo, mu).first);
  REQUIRE(jaeger_slips(beta, hi, mu).first);
  for (int k = 0; k < 8; ++k) {
    const double mid = 0.5 * (lo + hi);
    (jaeger_slips(beta, mid, mu).first ? hi : lo) = mid;
  }
  const double found = 0.5 * (lo + hi);
  // At 60 deg the plane is locked (1 - mu tan beta < 0) until the rock fails.
  const auto locked = jaeger_slips(60, 10, mu);
  std::printf(
      "Jaeger plane of weakness, mu 0.6: beta 30 deg slips at sigma_1/sigma_3 = %.4f (closed form "
      "%.4f, %+.2f%%); beta 60 deg at ratio 10: slipped %d, rock failures %zu\n",
      found, jaeger, 100 * (found / jaeger - 1), locked.first, locked.second);
  CHECK(std::abs(found / jaeger - 1) < 0.05);
  CHECK(!locked.first);
  CHECK(locked.second == 0);
}

TEST_CASE("a weak-plane natural fracture reached by water opens and slips as Warpinski-Teufel",
          "[validation][contact]") {
  // sigma_x = 10, sigma_y = 20 MPa; a closed hydraulic fracture along x (normal stress 20 MPa)
  // ends on a weak-plane NF through the origin whose normal is at alpha to x. Water pressure
  // reaches the NF's particles next to the HF; p is ramped at 2 kPa/step.
  auto run = [](double alpha_deg, double c, double mu, double p0) {
    plate_spec sp;
    const double a = alpha_deg * pi / 180;
    const vec d(-std::sin(a), std::cos(a));
    sp.net.hydraulic.push_back({vec(-0.06, 0), vec(0, 0)});
    sp.net.natural.push_back({-0.05 * d, 0.05 * d});
    sp.nf = {weak(c, mu, 0)};
    sp.balance_steps = 10, sp.initial_pressure = p0, sp.rate = 2000;
    auto r = make_plate<with_contact>(sp);
    while (first_nf_failure(r).first < 0 && r.s.water_pressure() < 19e6) r.s.run(10);
    return first_nf_failure(r);
  };
  // Opening: alpha = 0 (normal along x): sigma_n = 10 MPa, no shear on the plane.
  const auto open = run(0, 0, 0.6, 8e6);
  // Slip: alpha = 30 deg: sigma_n = 12.5, |tau| = 4.330 MPa; c = 1 MPa, mu = 0.6:
  // p = sigma_n - (|tau| - c) / mu = 6.949 MPa.
  const double sn = 10e6 * 0.75 + 20e6 * 0.25, tau = 10e6 * 0.5 * std::sqrt(3.0) / 2;
  const double p_slip = sn - (tau - 1e6) / 0.6;
  const auto slip = run(30, 1e6, 0.6, 5e6);
  std::printf(
      "Warpinski-Teufel: opens at %.3f MPa (sigma_n 10, %+.2f%%, kind %d); slips at %.3f MPa "
      "(closed form %.3f, %+.2f%%, kind %d)\n",
      open.first / 1e6, 100 * (open.first / 10e6 - 1), int(open.second), slip.first / 1e6,
      p_slip / 1e6, 100 * (slip.first / p_slip - 1), int(slip.second));
  CHECK(open.second == iksph::event_kind::tensile_failure);
  CHECK(std::abs(open.first / 10e6 - 1) < 0.03);
  CHECK(slip.second == iksph::event_kind::shear_failure);
  CHECK(std::abs(slip.first / p_slip - 1) < 0.05);
}

TEST_CASE("a strong weak-plane natural fracture is invisible", "[validation][contact]") {
  // A slit pressurised past its normal stress (20 -> 24 MPa) loads the plate non-uniformly; a
  // weak-plane NF with the rock's strength (c 25 MPa, mu = tan 45 deg, T 25.5 MPa) beside it,
  // at 30, 50, 70 and 90 deg, leaves the stress field as without it. The paper's open slot at
  // 50 deg in the paper's model (no contact) is shown for contrast.
  auto spec = [](bool with_nf, double theta_deg,
                 iksph::scene::natural_fracture_properties<double> nf) {
    plate_spec sp;
    sp.cells = 60;
    sp.net.hydraulic.push_back({vec(-0.03, 0), vec(0.03, 0)});
    if (with_nf) {
      const double t = theta_deg * pi / 180;
      const vec c(0.055, 0), d(std::cos(t), std::sin(t));
      sp.net.natural.push_back({c - 0.025 * d, c + 0.025 * d});
    }
    sp.nf = {nf};
    sp.balance_steps = 10, sp.initial_pressure = 20e6, sp.rate = 2000, sp.max_pressure = 24e6;
    return sp;
  };
  auto stresses = []<class Config = with_contact>(const plate_spec& sp) {
    auto r = make_plate<Config>(sp);
    r.s.run(2000);
    std::vector<iksph::tensor_t<double, 2>> out;
    const auto& ps = r.s.particles();
    for (std::size_t i = 0; i < ps.n_real; ++i) out.push_back(ps.stress(i));
    return std::pair{out, failures(r.s)};
  };
  // Relative L2 difference of the stress over the plate.
  auto diff = [](const auto& a, const auto& b) {
    double num = 0, den = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      num += (a[i] - b[i]).squaredNorm(), den += b[i].squaredNorm();
    return std::sqrt(num / den);
  };
  const auto strong = weak(25e6, 1.0, 25.5e6);
  const auto base = stresses(spec(false, 0, strong));
  REQUIRE(base.second == 0);
  for (const double th : {30.0, 50.0, 70.0, 90.0}) {
    const auto with = stresses(spec(true, th, strong));
    const double d = diff(with.first, base.first);
    std::printf(
        "strong weak-plane NF at %2.0f deg: stress field differs by %.3g (L2), %zu failures\n", th,
        d, with.second);
    CHECK(d < 0.02);
  }
  // The paper's model (no contact): its open slot is a stress-free band.
  const auto paper_base = stresses.operator()<paper>(spec(false, 0, {}));
  const auto paper_slot = stresses.operator()<paper>(spec(true, 50, {}));
  const double ds = diff(paper_slot.first, paper_base.first);
  std::printf("paper's open-slot NF at 50 deg (no contact): differs by %.3g (L2)\n", ds);
  CHECK(ds > 0.02);  // the check discriminates
}

TEST_CASE("the A1 and A2 balances keep the well intact with contact",
          "[validation][contact][slow]") {
  // Paper cases A1 (sigma_y 20) and A2 (15 MPa), sigma_x 10 MPa, theta 50 deg, 300 x 300: the
  // 3000-step in-situ balance at p = 0. The paper's preset frees the two HF slits and fails
  // particles at the well; with contact the slits carry sigma_y.
  for (const double sy : {20e6, 15e6}) {
    plate_spec sp;
    sp.cells = 300, sp.half = 0.5;
    sp.sx = 10e6, sp.sy = sy;
    sp.net = iksph::scene::paper_fracture_network<double>();
    auto c = make_plate<with_contact>(sp);
    auto o = make_plate<paper>(sp);
    c.s.run(3000);
    o.s.run(3000);
    std::printf(
        "balance sigma_y %.0f MPa, 300 x 300, 3000 steps: paper %zu failures, contact %zu\n",
        sy / 1e6, failures(o.s), failures(c.s));
    CHECK(failures(c.s) == 0);
  }
}

TEST_CASE("a checkpoint of a run with contact restores it bit for bit", "[validation][contact]") {
  // The reopening slit, stopped while its particles open (the contact's planes, open flags and
  // face partners are run-time state), saved, restored into a fresh stepper, run on.
  plate_spec sp = closed_slit(true);
  sp.cells = 40;
  sp.cohesion = 1e10, sp.tensile = 1e10;
  sp.balance_steps = 10, sp.initial_pressure = 19.5e6, sp.rate = 2000;
  auto a = make_plate<with_contact>(sp);
  a.s.run(600);  // p = 20.7 MPa: open
  std::size_t open = 0;
  for (std::size_t i = 0; i < a.s.particles().n_real; ++i)
    open += a.s.particles().state[i] != 0 && a.s.policy().contact.is_open(i);
  REQUIRE(open > 0);
  const auto path = std::filesystem::temp_directory_path() / "iksph_test_contact.ckpt";
  iksph::write_checkpoint(a.s, path);
  auto b = make_plate<with_contact>(sp);
  iksph::read_checkpoint(b.s, path);
  std::filesystem::remove(path);
  a.s.run(300);
  b.s.run(300);
  const auto& pa = a.s.particles();
  const auto& pb = b.s.particles();
  bool same =
      pa.x == pb.x && pa.v == pb.v && pa.tau == pb.tau && pa.p == pb.p && pa.state == pb.state;
  for (std::size_t i = 0; i < pa.n_real; ++i)
    same = same && a.s.policy().contact.is_open(i) == b.s.policy().contact.is_open(i);
  std::printf("contact checkpoint: %zu open particles at the save; continued 300 steps: %s\n", open,
              same ? "identical" : "DIFFERENT");
  CHECK(same);
}
