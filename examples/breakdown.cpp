// breakdown: a well without pre-made fractures (radius a = 5 cm) in the paper's rock under a
// biaxial far field, filled with water particles whose pressure the 2P-IKSPH loading ramps until
// the wall breaks. The SPH breakdown pressure (p_l at the first failure) is compared with the
// closed forms of ../shared/VALIDATION.md Sect. 2 (Hubbert-Willis for Rankine; Mohr-Coulomb solved
// on the Kirsch field) at the wall and at the first particle row r1 = a + dx/2, where the SPH wall
// particles sit. It runs the case of tests/validation/test_breakdown.cpp
// (examples/cases/breakdown_case.hpp does the work).
//
//   breakdown [--resolution N] [--rate R] [--layout rings|lattice] [--rate-study] [--help]
//
// Writes into $IKSPH_RESULTS_DIR (default "results"):
//   breakdown.csv           one row per run: stress state, criterion, pair rule, closed forms,
//                           SPH breakdown, error, angles
//   breakdown_failures.csv  every failed particle of every run: run, x, y, p_l, step, mode, angle
// Exit code: 0 when every run breaks within 10% of the first-row closed form, 1 when not, 2 for a
// bad command line.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "iksph/fracture/mohr_coulomb.hpp"
#include "iksph/interaction/pair_rule.hpp"
#include "iksph/io/csv.hpp"
#include "iksph/presets/two_phase_iksph.hpp"

#include "cases/args.hpp"
#include "cases/breakdown_case.hpp"

namespace {

// The 2P-IKSPH preset: Mohr-Coulomb (paper parameters) and the paper's pair rule; the same with
// the Rankine criterion; and both with the three-point shielding rule.
using mc_paper = iksph::presets::two_phase_iksph<2>;
struct rankine_paper : iksph::presets::two_phase_iksph<2> {
  using fracture = iksph::rankine<>;
};
struct mc_shielded : mc_paper {
  using pair_rule = iksph::shielded_pair_rule<>;
};
struct rankine_shielded : rankine_paper {
  using pair_rule = iksph::shielded_pair_rule<>;
};

constexpr double tolerance = 0.10;  // issue #3

constexpr const char* usage =
    "usage: breakdown [--resolution N] [--rate R] [--layout rings|lattice]\n"
    "                 [--start in-situ|kirsch|closed-form] [--rate-study] [--help]\n"
    "  --resolution N  well radius / particle spacing a/dx, integer in [4, 32] (default 8)\n"
    "  --rate R        pressure rate beyond 0.9 P_b(r1), Pa/step, in [100, 1e6] (default 4000)\n"
    "  --layout L      rings (default: concentric rings, smooth wall) or lattice (square\n"
    "                  lattice, staircase wall)\n"
    "  --start S       initial stress: in-situ far field (default), the Kirsch field of the\n"
    "                  dry hole, or the closed form at the start pressure (hides the SPH error\n"
    "                  of the load below it; a diagnostic)\n"
    "  --rate-study    only S = (10, 5) MPa with Rankine and the paper's rule, at R/2, R, 2R\n"
    "Runs (0, 0), (10, 5) and (15, 5) MPa (S_max along x, S_min along y) with Rankine and\n"
    "Mohr-Coulomb and the paper's pair rule, and (10, 5) MPa with the shielded rule (8 runs,\n"
    "several minutes at a/dx = 8). Writes breakdown.csv and breakdown_failures.csv into\n"
    "$IKSPH_RESULTS_DIR (default results).\n";

struct run_spec {
  double smax, smin;
  bool mohr_coulomb, shielded;
  double rate;
};

iksph::cases::breakdown_result run(const run_spec& spec, iksph::cases::breakdown_parameters prm) {
  prm.sxx = spec.smax;
  prm.syy = spec.smin;
  prm.rate = spec.rate;
  if (spec.mohr_coulomb)
    return spec.shielded ? iksph::cases::run_breakdown<mc_shielded>(prm)
                         : iksph::cases::run_breakdown<mc_paper>(prm);
  return spec.shielded ? iksph::cases::run_breakdown<rankine_shielded>(prm)
                       : iksph::cases::run_breakdown<rankine_paper>(prm);
}

}  // namespace

int main(int argc, char** argv) try {
  int resolution = 8;
  double rate = 4000;
  bool rate_study = false;
  auto start = iksph::cases::breakdown_start::in_situ;
  auto layout = iksph::cases::breakdown_layout::rings;
  iksph::examples::arguments args("breakdown", usage, argc, argv);
  while (args.next()) {
    if (args.is_help()) {
      return args.help();
    } else if (args.is("--rate-study")) {
      rate_study = true;
    } else if (args.is("--resolution")) {
      const std::string_view val = args.value();
      if (!iksph::examples::parse_number(val, resolution) || resolution < 4 || resolution > 32)
        return args.bad("--resolution '" + std::string(val) + "' is not an integer in [4, 32]");
    } else if (args.is("--rate")) {
      const std::string_view val = args.value();
      if (!iksph::examples::parse_number(val, rate) || !(rate >= 100 && rate <= 1e6))
        return args.bad("--rate '" + std::string(val) + "' is not a number in [100, 1e6]");
    } else if (args.is("--start")) {
      const std::string_view val = args.value();
      if (val == "in-situ")
        start = iksph::cases::breakdown_start::in_situ;
      else if (val == "kirsch")
        start = iksph::cases::breakdown_start::kirsch;
      else if (val == "closed-form")
        start = iksph::cases::breakdown_start::closed_form_at_start;
      else
        return args.bad("--start '" + std::string(val) + "' is not in-situ, kirsch or closed-form");
    } else if (args.is("--layout")) {
      const std::string_view val = args.value();
      if (val == "rings")
        layout = iksph::cases::breakdown_layout::rings;
      else if (val == "lattice")
        layout = iksph::cases::breakdown_layout::lattice;
      else
        return args.bad("--layout '" + std::string(val) + "' is not rings or lattice");
    } else {
      return args.unknown("--resolution, --rate, --layout, --start, --rate-study, --help");
    }
  }
  const std::filesystem::path dir = iksph::examples::results_dir();

  iksph::cases::breakdown_parameters prm;  // the paper's rock, plate radius 4a
  prm.cells_per_radius = resolution;
  prm.layout = layout;
  // The lattice's staircase wall breaks well below the closed form: start lower there.
  prm.start_fraction = layout == iksph::cases::breakdown_layout::lattice ? 0.55 : 0.9;
  prm.approach_rate = 40000;
  prm.hold_steps = 500;
  prm.start = start;

  std::vector<run_spec> specs;
  if (rate_study) {
    for (const double r : {rate / 2, rate, 2 * rate}) specs.push_back({10e6, 5e6, false, false, r});
  } else {
    for (const bool mc : {false, true}) {
      for (const auto& [smax, smin] :
           {std::pair{0.0, 0.0}, std::pair{10e6, 5e6}, std::pair{15e6, 5e6}})
        specs.push_back({smax, smin, mc, false, rate});
      specs.push_back({10e6, 5e6, mc, true, rate});
    }
  }

  iksph::io::csv_table table({"run",
                              "a_over_dx",
                              "layout_lattice",
                              "smax_pa",
                              "smin_pa",
                              "mohr_coulomb",
                              "shielded",
                              "rate_pa_per_step",
                              "pb_wall_pa",
                              "pb_row_pa",
                              "r1_m",
                              "pb_row_particles_pa",
                              "sph_pa",
                              "sph_tensile",
                              "error_row",
                              "first_angle_deg",
                              "crack_axis_deg",
                              "crack_elongation",
                              "crack_mean_angle_deg",
                              "failed",
                              "broke_in_hold",
                              "particles",
                              "steps",
                              "seconds"});
  iksph::io::csv_table failures(
      {"run", "x_m", "y_m", "pressure_pa", "step", "tensile", "angle_deg"});
  std::printf(
      "a/dx = %d, %s layout, angles from the S_max axis (x); P_b in MPa\n"
      "S_max S_min criterion    rule     | P_b(a)  P_b(r1) |   SPH   error | first  axis  "
      "elong | time\n",
      resolution, layout == iksph::cases::breakdown_layout::lattice ? "lattice" : "rings");
  bool pass = true;
  for (std::size_t k = 0; k < specs.size(); ++k) {
    const auto& sp = specs[k];
    const auto r = run(sp, prm);
    const bool ok = r.broke && !r.broke_in_hold && std::abs(r.error_row()) < tolerance;
    pass = pass && ok;
    std::string note = rate_study ? " rate " + std::to_string(int(sp.rate)) + " Pa/step" : "";
    if (r.broke_in_hold) note += " (broke in the hold)";
    if (!r.broke) note += " (did not break)";
    std::printf(
        "%5.1f %5.1f %-12s %-8s | %6.2f  %6.2f  | %6.2f %+6.2f%% | %5.1f %5.1f %6.1f | %5.1f s%s\n",
        sp.smax / 1e6, sp.smin / 1e6, sp.mohr_coulomb ? "Mohr-Coulomb" : "Rankine",
        sp.shielded ? "shielded" : "paper", r.wall.pressure / 1e6, r.row.solution.pressure / 1e6,
        r.pressure / 1e6, 100 * r.error_row(), r.first_angle_deg, r.crack_axis_deg,
        std::min(r.crack_elongation, 999.0), r.seconds, note.c_str());
    table.add_row({double(k),
                   double(resolution),
                   layout == iksph::cases::breakdown_layout::lattice ? 1.0 : 0.0,
                   sp.smax,
                   sp.smin,
                   sp.mohr_coulomb ? 1.0 : 0.0,
                   sp.shielded ? 1.0 : 0.0,
                   sp.rate,
                   r.wall.pressure,
                   r.row.solution.pressure,
                   r.row.r,
                   r.row_particles.solution.pressure,
                   r.pressure,
                   r.tensile ? 1.0 : 0.0,
                   r.error_row(),
                   r.first_angle_deg,
                   r.crack_axis_deg,
                   r.crack_elongation,
                   r.crack_angle_deg,
                   double(r.failed),
                   r.broke_in_hold ? 1.0 : 0.0,
                   double(r.particles),
                   double(r.steps),
                   r.seconds});
    for (const auto& f : r.failures)
      failures.add_row(
          {double(k), f.x, f.y, f.pressure, double(f.step), f.tensile ? 1.0 : 0.0, f.angle_deg});
  }
  table.write(dir / "breakdown.csv");
  failures.write(dir / "breakdown_failures.csv");
  std::printf("wrote %s and %s; %s (tolerance %.0f%% against P_b(r1))\n",
              (dir / "breakdown.csv").string().c_str(),
              (dir / "breakdown_failures.csv").string().c_str(),
              pass ? "all runs within tolerance" : "SOME RUNS OUTSIDE TOLERANCE", 100 * tolerance);
  return pass ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "breakdown: %s\n", e.what());
  return 1;
}
