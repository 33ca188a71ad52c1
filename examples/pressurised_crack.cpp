// pressurised_crack: the paper's verification case (Sect. 6.1, as ../shared/METHOD.md reads it).
// A 0.1 m crack at the centre of a rock plate is a one-particle-wide band of water particles at
// p = 1 MPa, with 1 MPa confining on the left and right sides (so the net pressure on the faces
// is 1 MPa). The plate is relaxed to equilibrium and compared with the closed forms: the maximum
// principal stress with the Westergaard field away from the tips, the opening with Sneddon's
// profile, for the paper's pair rule, the shielded rule and moving ghosts with shielding (the
// opening rule). It runs the same case as tests/validation/test_crack.cpp
// (examples/cases/crack_case.hpp does the work).
//
//   pressurised_crack [--cells-per-half-length N] [--convergence] [--help]
//
// Writes into $IKSPH_RESULTS_DIR (default "results"):
//   pressurised_crack_opening.csv  each crack column: rule, a/dx, a, x, SPH jump, Sneddon, exact
//                                  jump at the rows y = +-dx (m)
//   pressurised_crack_stress.csv   each sampled particle of the finest run: rule, x, y, SPH and
//                                  Westergaard maximum principal stress (Pa, tension positive)
//   pressurised_crack_summary.csv  one row per rule and resolution: errors, steps, run time
// (examples/pressurised_crack.py plots the opening.) Exit code: 0 when the runs completed, 2 for
// a bad command line, 1 on an error. This example reports; the assertions are in the test.
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "iksph/boundary/stress_layer.hpp"
#include "iksph/interaction/pair_rule.hpp"
#include "iksph/io/csv.hpp"
#include "iksph/loading/two_phase_loading.hpp"
#include "iksph/presets/elastic_solid.hpp"

#include "cases/args.hpp"
#include "cases/crack_case.hpp"

namespace {
// The elastic solid with a stress layer around the plate and 2P-IKSPH water loading; no
// fracture criterion (only the elasticity is measured). The pair rule is what differs.
struct water_loaded : iksph::presets::elastic_solid<2> {
  using boundary = iksph::stress_layer<2>;
  using fluid_loading = iksph::two_phase_loading<>;
};
struct paper_rule : water_loaded {
  using pair_rule = iksph::paper_pair_rule<>;
};
struct moving_rule : water_loaded {  // moving ghosts with shielding (run at CFL 0.2)
  using pair_rule = iksph::extrapolated_pair_rule<double, true>;
};
struct shielded_rule : water_loaded {
  using pair_rule = iksph::shielded_pair_rule<>;
};

constexpr const char* usage =
    "usage: pressurised_crack [--cells-per-half-length N] [--convergence] [--help]\n"
    "  --cells-per-half-length N  crack half-length / particle spacing a/dx, integer in [4, 40]\n"
    "                             (default 10)\n"
    "  --convergence              also run a/dx = N/2 (N even) and print the observed orders\n"
    "Writes pressurised_crack_{opening,stress,summary}.csv into $IKSPH_RESULTS_DIR (default "
    "results).\n";

}  // namespace

int main(int argc, char** argv) try {
  iksph::examples::arguments args("pressurised_crack", usage, argc, argv);
  int cells = 10;
  bool convergence = false;
  while (args.next()) {
    if (args.is_help()) {
      return args.help();
    } else if (args.is("--convergence")) {
      convergence = true;
    } else if (args.is("--cells-per-half-length")) {
      const std::string_view v = args.value();
      if (!iksph::examples::parse_number(v, cells) || cells < 4 || cells > 40)
        return args.bad("--cells-per-half-length '" + std::string(v) +
                        "' is not an integer in [4, 40]");
    } else {
      return args.unknown("--cells-per-half-length, --convergence, --help");
    }
  }
  if (convergence && cells % 2 != 0)
    return args.bad("--convergence needs an even --cells-per-half-length (it also runs N/2)");
  const std::filesystem::path dir = iksph::examples::results_dir();

  iksph::cases::crack_parameters prm;  // the paper's rock and load, a = 5 cm, plate 0.4 m
  std::vector<int> resolutions;
  if (convergence) resolutions.push_back(cells / 2);
  resolutions.push_back(cells);

  iksph::io::csv_table summary({"rule", "a_over_dx", "dx_m", "particles", "steps", "settled",
                                "seconds", "error_s1", "error_s1_fixed", "error_tensor",
                                "error_opening", "error_opening_rows", "opening_ratio_centre"});
  iksph::io::csv_table opening(
      {"rule", "a_over_dx", "half_length_m", "x_m", "jump_m", "sneddon_m", "exact_rows_m"});
  iksph::io::csv_table stress({"rule", "x_m", "y_m", "s1_pa", "s1_exact_pa"});
  const char* names[] = {"paper", "shielded", "moving"};
  for (int rule = 0; rule < 3; ++rule) {
    std::vector<iksph::cases::crack_result> runs;
    for (const int n : resolutions) {
      prm.cells_per_half_length = n;
      prm.cfl = rule == 2 ? 0.2 : 0.3;
      const auto& r = runs.emplace_back(rule == 0   ? iksph::cases::run_crack<paper_rule>(prm)
                                        : rule == 1 ? iksph::cases::run_crack<shielded_rule>(prm)
                                                    : iksph::cases::run_crack<moving_rule>(prm));
      std::printf(
          "%-8s rule, a/dx = %2d: %6zu particles (%zu water), %5zu steps (%s), %.1f s\n"
          "  max principal stress vs Westergaard: rel. L2 %.4f (fixed region %.4f; full tensor "
          "%.4f)\n"
          "  opening vs Sneddon (|x| < 0.8a): rel. L2 %.4f (vs the exact jump at y = +-dx: "
          "%.4f); jump / Sneddon at the centre %.3f\n",
          names[rule], n, r.particles, r.water, r.steps, r.settled ? "settled" : "NOT settled",
          r.seconds, r.error_s1, r.error_s1_fixed, r.error_tensor, r.error_opening,
          r.error_opening_rows, r.opening_ratio_centre);
      std::fflush(stdout);  // progress when the output is piped
      summary.add_row({double(rule), double(n), r.dx, double(r.particles), double(r.steps),
                       r.settled ? 1.0 : 0.0, r.seconds, r.error_s1, r.error_s1_fixed,
                       r.error_tensor, r.error_opening, r.error_opening_rows,
                       r.opening_ratio_centre});
      for (const auto& o : r.opening)
        opening.add_row(
            {double(rule), double(n), prm.half_length, o.x, o.jump, o.sneddon, o.exact_rows});
    }
    for (const auto& q : runs.back().stresses)
      stress.add_row({double(rule), q.x, q.y, q.s1, q.s1_exact});
    for (std::size_t k = 1; k < runs.size(); ++k)
      std::printf(
          "  %s rule, observed order a/dx %d -> %d: stress (fixed region) %.2f, "
          "opening %.2f\n",
          names[rule], resolutions[k - 1], resolutions[k],
          std::log2(runs[k - 1].error_s1_fixed / runs[k].error_s1_fixed),
          std::log2(runs[k - 1].error_opening / runs[k].error_opening));
  }
  opening.write(dir / "pressurised_crack_opening.csv");
  stress.write(dir / "pressurised_crack_stress.csv");
  summary.write(dir / "pressurised_crack_summary.csv");
  std::printf(
      "wrote pressurised_crack_opening.csv (%zu rows), pressurised_crack_stress.csv "
      "(%zu rows) and pressurised_crack_summary.csv to %s (rule 0 = paper, 1 = shielded, 2 = "
      "moving ghosts)\n",
      opening.size(), stress.size(), dir.string().c_str());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "pressurised_crack: error: %s\n", e.what());
  return 1;
}
