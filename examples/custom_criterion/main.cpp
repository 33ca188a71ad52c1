// custom_criterion: a fracture criterion written outside the library (rocklab::drucker_prager,
// rocklab::hoek_brown in this folder) plugged into the 2P-IKSPH preset by overriding its fracture
// slot, and run next to the preset's own Mohr-Coulomb criterion.
//
// Scene (default): a pressurised well. A square plate of the paper's rock (E = 17 GPa,
// nu = 0.14), 0.6 m wide, with a well of radius a = 0.05 m at its centre filled with water
// particles (scene::mark_domain), confined at 10/10 MPa by a stress layer and started from that
// in-situ stress; the water pressure rises from 0 at a fixed rate (Pa/step) under dynamic
// relaxation until the first particle fails. Printed per criterion: the first failure's water
// pressure, branch (tensile/shear), place, and the closed-form breakdown pressure of that
// criterion on the Kirsch wall stresses (infinite plate, plane strain).
// With --hfnf: the paper's HF-NF model, coarse (cases::run_hfnf, as tests/validation/test_hfnf),
// Mohr-Coulomb against Drucker-Prager, with the three characteristic loads (~45 s).
//
//   custom_criterion [--resolution N] [--rate R] [--hfnf] [--help]
//
// Writes $IKSPH_RESULTS_DIR/custom_criterion.csv (default folder "results"): one row per
// criterion. Exit code: 0 when every criterion found its first failure, 1 when one did not (or
// a file could not be written), 2 for a bad command line.
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <iksph/iksph.hpp>

#include "cases/args.hpp"
#include "cases/hfnf_case.hpp"
#include "custom_criterion/drucker_prager.hpp"
#include "custom_criterion/hoek_brown.hpp"

namespace {

constexpr double pi = std::numbers::pi;

// ---- the configurations: the paper's preset, and the same with one slot overridden -----------

using mohr_coulomb_method = iksph::presets::two_phase_iksph<2>;

struct drucker_prager_method : iksph::presets::two_phase_iksph<2> {
  using fracture = rocklab::drucker_prager<>;  // the user criterion in the fracture slot
};

struct hoek_brown_method : iksph::presets::two_phase_iksph<2> {
  using fracture = rocklab::hoek_brown<>;
};

// ---- the pressurised well ---------------------------------------------------------------------

struct well_parameters {
  double young = 17e9, poisson = 0.14, density = 2600;  ///< the paper's rock (rho assumed)
  double radius = 0.05;                                 ///< well radius a, m
  double half_width = 0.3;                              ///< plate half width b, m
  double sx = 10e6, sy = 10e6;                          ///< confinement, Pa, compression positive
  int cells_per_radius = 4;                             ///< a / dx
  double rate = 10e3;                                   ///< water pressure rate, Pa/step
  double cfl = 0.3;
  std::size_t max_steps = 20000;
};

struct first_failure {
  std::optional<iksph::fracture_event<double, 2>> event;  ///< the first failure, if any
  std::size_t failed_that_step = 0, particles = 0, steps = 0;
  double r_over_a = 0, theta_deg = 0, seconds = 0;
};

/// Runs the well through `Config` with criterion `f` until the first particle fails.
template <class Config>
first_failure run_well(const well_parameters& prm, const typename Config::fracture& f) {
  using st = iksph::stepper<Config>;
  using vec = iksph::vector_t<double, 2>;
  const auto mat = iksph::elastic_material<>::from_young(prm.young, prm.poisson, prm.density);
  const double a = prm.radius, b = prm.half_width, dx = a / prm.cells_per_radius;
  auto blk = iksph::scene::make_block<2>({vec(-b, -b), vec(b, b)}, dx, mat.density);
  iksph::scene::fracture_network<> net;
  net.wells.push_back({vec(0, 0), a});
  iksph::scene::mark_domain(blk.particles, net, 0.6 * dx, 0.25 * dx);  // the well: water
  iksph::tensor_t<double, 2> far;
  far << -prm.sx, 0, 0, -prm.sy;
  const auto kernel = typename Config::kernel(1.3 * dx);
  const int layers = static_cast<int>(std::ceil(kernel.support() / dx));
  auto layer = iksph::scene::add_stress_layer(blk, iksph::scene::all_sides, layers, far);
  const typename Config::eos eos({mat.density, mat.bulk_modulus()});
  iksph::scene::set_uniform_stress(blk.particles, eos, far, -prm.poisson * (prm.sx + prm.sy));
  typename st::policies pol{kernel, eos, typename Config::stress_model(mat.shear_modulus()),
                            typename Config::integrator(prm.cfl)};
  pol.boundary = layer;
  pol.fracture = f;
  pol.fluid_loading.schedule.balance_steps = 0;  // started in situ: no balance needed
  pol.fluid_loading.schedule.rate = prm.rate;
  // Dynamic relaxation (quasi-static loading): near-critical damping of the plate's lowest mode.
  pol.integrator.set_damping(2 * pi * mat.s_wave_speed() / (2 * b));
  const auto t0 = std::chrono::steady_clock::now();
  st s(std::move(blk.particles), pol);
  first_failure res;
  res.particles = s.particles().n_real;
  while (!res.event && s.step_count() < prm.max_steps) {
    s.run(10);
    for (const auto& e : s.events()) {
      if (e.kind == iksph::event_kind::wetted) continue;
      if (!res.event) res.event = e;
      res.failed_that_step += e.step == res.event->step;
    }
  }
  res.steps = s.step_count();
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (res.event) {
    const vec x = s.particles().x0[res.event->particle];
    res.r_over_a = x.norm() / a;
    res.theta_deg = std::atan2(x[1], x[0]) * 180 / pi;
  }
  return res;
}

/// Closed-form breakdown pressure: the smallest well pressure P_w at which criterion `f` fires
/// somewhere on the wall of a hole in an infinite plate (Kirsch, plane strain), Pa. At the wall
/// (compression positive) s_rr = P_w, s_tt = S_x + S_y - 2 (S_x - S_y) cos(2 theta) - P_w,
/// s_zz = nu (s_rr + s_tt) (linear elasticity from the in-situ state with
/// s_zz = nu (S_x + S_y)); passed tension positive and sorted, as the stepper does.
template <class F>
std::optional<double> kirsch_breakdown(const F& f, double sx, double sy, double nu) {
  auto fires = [&](double pw) {
    for (int k = 0; k <= 90; ++k) {
      const double th = k * pi / 180;
      const double stt = sx + sy - 2 * (sx - sy) * std::cos(2 * th) - pw;
      const double s[3] = {-pw, -stt, -nu * (pw + stt)};
      double s1 = s[0], s2 = s[1], s3 = s[2];
      if (s1 < s2) std::swap(s1, s2);
      if (s2 < s3) std::swap(s2, s3);
      if (s1 < s2) std::swap(s1, s2);
      if (f.evaluate(s1, s2, s3) != iksph::failure_mode::none) return true;
    }
    return false;
  };
  double lo = 0, hi = 500e6;
  if (fires(lo) || !fires(hi)) return std::nullopt;
  for (int it = 0; it < 60; ++it) ((fires((lo + hi) / 2)) ? hi : lo) = (lo + hi) / 2;
  return hi;
}

const char* branch(iksph::event_kind k) {
  return k == iksph::event_kind::tensile_failure ? "tensile" : "shear";
}

struct row {
  std::string name;
  double closed_form;  // Pa, NaN if none
  first_failure sph;
};

int run_well_scene(const well_parameters& prm, const std::filesystem::path& dir) {
  const double c = 25e6, phi = pi / 4, st = 25.5e6;  // the paper's rock (Sect. 6.2)
  const iksph::mohr_coulomb<> mc(c, phi, st);
  const rocklab::drucker_prager<> dp_ps(c, phi, st, rocklab::dp_match::plane_strain);
  const rocklab::drucker_prager<> dp_in(c, phi, st, rocklab::dp_match::inner_cone);
  const rocklab::drucker_prager<> dp_out(c, phi, st, rocklab::dp_match::outer_cone);
  const rocklab::hoek_brown<> hb;  // fitted to the same rock (see hoek_brown.hpp)
  const double nan = std::nan("");
  auto cf = [&](const auto& f) {
    return kirsch_breakdown(f, prm.sx, prm.sy, prm.poisson).value_or(nan);
  };
  std::printf(
      "pressurised well: a = %.3f m, plate %.2f m, a/dx = %d, confinement %.0f/%.0f MPa, water "
      "pressure +%.0f kPa/step from 0\n",
      prm.radius, 2 * prm.half_width, prm.cells_per_radius, prm.sx / 1e6, prm.sy / 1e6,
      prm.rate / 1e3);
  std::printf("criteria: c = 25 MPa, phi = 45 deg, sigma_t = 25.5 MPa (the paper's rock)\n");
  std::vector<row> rows;
  rows.push_back({"mohr_coulomb (library)", cf(mc), run_well<mohr_coulomb_method>(prm, mc)});
  rows.push_back(
      {"drucker_prager plane strain", cf(dp_ps), run_well<drucker_prager_method>(prm, dp_ps)});
  rows.push_back(
      {"drucker_prager inner cone", cf(dp_in), run_well<drucker_prager_method>(prm, dp_in)});
  rows.push_back(
      {"drucker_prager outer cone", cf(dp_out), run_well<drucker_prager_method>(prm, dp_out)});
  rows.push_back({"hoek_brown (s = 1, a = 0.5)", cf(hb), run_well<hoek_brown_method>(prm, hb)});

  std::printf("%-28s %12s %12s %7s %8s %6s %6s %7s %6s\n", "criterion", "Kirsch P_b", "SPH p_l",
              "step", "branch", "r/a", "theta", "failed", "s");
  iksph::io::csv_table table({"criterion", "closed_form_pa", "sph_pa", "step", "tensile",
                              "r_over_a", "theta_deg", "failed_that_step", "particles", "seconds"});
  bool all = true;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& r = rows[k];
    if (!r.sph.event) {
      all = false;
      std::printf("%-28s %8.2f MPa %12s (no failure in %zu steps)\n", r.name.c_str(),
                  r.closed_form / 1e6, "none", r.sph.steps);
      continue;
    }
    const auto& e = *r.sph.event;
    std::printf("%-28s %8.2f MPa %8.2f MPa %7zu %8s %6.2f %6.1f %7zu %6.1f\n", r.name.c_str(),
                r.closed_form / 1e6, e.pressure / 1e6, e.step, branch(e.kind), r.sph.r_over_a,
                r.sph.theta_deg, r.sph.failed_that_step, r.sph.seconds);
    table.add_row({double(k), r.closed_form, e.pressure, double(e.step),
                   e.kind == iksph::event_kind::tensile_failure ? 1. : 0., r.sph.r_over_a,
                   r.sph.theta_deg, double(r.sph.failed_that_step), double(r.sph.particles),
                   r.sph.seconds});
  }
  std::printf(
      "(criterion column in the CSV: 0 mohr_coulomb, 1-3 drucker_prager plane strain / inner / "
      "outer, 4 hoek_brown; %zu particles)\n",
      rows.front().sph.particles);
  const auto path = dir / "custom_criterion.csv";
  table.write(path);
  std::printf("wrote %s\ncustom_criterion: %s\n", path.string().c_str(),
              all ? "every criterion found its first failure" : "a criterion found no failure");
  return all ? 0 : 1;
}

// ---- the paper's HF-NF model, coarse ------------------------------------------------------------

template <class Config>
bool run_hfnf_one(const char* name, const iksph::cases::hfnf_parameters& prm) {
  std::vector<typename iksph::stepper<Config>::event_type> log;
  const auto r = iksph::cases::run_hfnf<Config>(
      prm, [](typename iksph::stepper<Config>::policies&) {}, &log);
  const typename iksph::stepper<Config>::event_type* first = nullptr;
  for (const auto& e : log)
    if (e.kind != iksph::event_kind::wetted) {
      first = &e;
      break;
    }
  std::printf("%-28s", name);
  if (first)
    std::printf(" first failure %6.2f MPa (%s, step %zu)", first->pressure / 1e6,
                branch(first->kind), first->step);
  auto show = [](const char* n, const auto& o) {
    if (o)
      std::printf(", %s %6.2f MPa", n, o->pressure / 1e6);
    else
      std::printf(", %s none", n);
  };
  show("HF initiation", r.report.hf_initiation);
  show("approaching", r.report.approaching);
  show("NF initiation", r.report.nf_initiation);
  std::printf("; %.1f s\n", r.seconds);
  return first != nullptr && r.report.hf_initiation.has_value();
}

int run_hfnf_scene(int cells) {
  iksph::cases::hfnf_parameters prm;  // METHOD.md case B2: 10/10 MPa, theta = 50 deg
  prm.cells = cells;
  prm.rate = 5000;  // as tests/validation/test_hfnf.cpp: started near initiation
  prm.initial_pressure = 18e6;
  prm.balance_steps = 100;
  std::printf(
      "HF-NF model (METHOD.md B2), %d x %d particles, +%.0f kPa/step from %.0f MPa; the "
      "criterion's (c, phi, sigma_t) set by run_hfnf\n",
      cells, cells, prm.rate / 1e3, prm.initial_pressure / 1e6);
  const bool a = run_hfnf_one<mohr_coulomb_method>("mohr_coulomb (library)", prm);
  const bool b = run_hfnf_one<drucker_prager_method>("drucker_prager plane strain", prm);
  return a && b ? 0 : 1;
}

// ---- command line -----------------------------------------------------------------------------

constexpr const char* usage =
    "usage: custom_criterion [--resolution N] [--rate R] [--hfnf] [--help]\n"
    "  --resolution N  well: cells per well radius a/dx, integer in [3, 8] (default 4);\n"
    "                  --hfnf: particles per side, integer in [40, 120] (default 80)\n"
    "  --rate R        well: water pressure rate, Pa/step, integer in [1000, 100000]\n"
    "                  (default 10000)\n"
    "  --hfnf          run the paper's coarse HF-NF model instead of the well (~45 s)\n"
    "Writes custom_criterion.csv into $IKSPH_RESULTS_DIR (default results) for the well.\n";

}  // namespace

int main(int argc, char** argv) try {
  iksph::examples::arguments args("custom_criterion", usage, argc, argv);
  int resolution = 0, rate = 10000;
  bool hfnf = false;
  while (args.next()) {
    if (args.is_help()) {
      return args.help();
    } else if (args.is("--hfnf")) {
      hfnf = true;
    } else if (args.is("--resolution")) {
      const std::string_view v = args.value();
      if (!iksph::examples::parse_number(v, resolution) || resolution < 1)
        return args.bad("--resolution '" + std::string(v) + "' is not a positive integer");
    } else if (args.is("--rate")) {
      const std::string_view v = args.value();
      if (!iksph::examples::parse_number(v, rate) || rate < 1000 || rate > 100000)
        return args.bad("--rate '" + std::string(v) + "' is not an integer in [1000, 100000]");
    } else {
      return args.unknown("--resolution, --rate, --hfnf, --help");
    }
  }
  if (hfnf) {
    if (resolution == 0) resolution = 80;
    if (resolution < 40 || resolution > 120)
      return args.bad("--resolution " + std::to_string(resolution) +
                      " is outside [40, 120] for --hfnf");
    return run_hfnf_scene(resolution);
  }
  if (resolution == 0) resolution = 4;
  if (resolution < 3 || resolution > 8)
    return args.bad("--resolution " + std::to_string(resolution) +
                    " is outside [3, 8] for the well");
  well_parameters prm;
  prm.cells_per_radius = resolution;
  prm.rate = rate;
  const std::filesystem::path dir = iksph::examples::results_dir();
  return run_well_scene(prm, dir);
} catch (const std::exception& e) {
  std::fprintf(stderr, "custom_criterion: error: %s\n", e.what());
  return 1;
}
