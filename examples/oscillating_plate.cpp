// oscillating_plate: elastic dynamics of a cantilever. A plate (20 cm x 2 cm, rubber-like:
// E = 2 MPa) is clamped at its left end and started with the velocity profile of its first
// bending mode (Gray, Monaghan & Swift 2001); the period of the tip's swing is compared with
// thin-plate theory, T = 2 pi / omega, omega^2 = E H^2 k^4 / (12 rho (1 - nu^2)), k L = 1.875.
// The same case as tests/validation/test_plate.cpp (examples/cases/plate_case.hpp does the work).
//
//   oscillating_plate [--resolution N] [--help]
//
// Writes into $IKSPH_RESULTS_DIR (default "results"):
//   oscillating_plate.csv          time and mean tip deflection, every step
//   oscillating_plate_summary.csv  measured and thin-plate period, error, tolerance
// Exit code: 0 when the period is within 5% of theory, 1 when not, 2 for a bad command line.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>

#include "iksph/correction/randles_libersky.hpp"
#include "iksph/hourglass/ganzenmueller.hpp"
#include "iksph/io/csv.hpp"
#include "iksph/presets/elastic_solid.hpp"

#include "cases/args.hpp"
#include "cases/plate_case.hpp"

namespace {
// A thin plate bends: the strain at its free faces needs the kernel gradient correction, and
// hourglass control removes the zero-energy modes. Without them the plate is too soft (periods
// 8-45% long).
struct plate_config : iksph::presets::elastic_solid<2> {
  using correction = iksph::randles_libersky<2>;
  using hourglass = iksph::ganzenmueller_hourglass<>;
};

// Thin-plate theory ignores shear deformation and rotary inertia (about +1% at L/H = 10).
constexpr double tolerance = 0.05;  // relative period error (issue #2)

constexpr const char* usage =
    "usage: oscillating_plate [--resolution N] [--help]\n"
    "  --resolution N  particles across the plate thickness, integer in [4, 24] (default 12,\n"
    "                  ~30 s; run time grows like N^3)\n"
    "Writes oscillating_plate.csv and oscillating_plate_summary.csv into $IKSPH_RESULTS_DIR\n"
    "(default results).\n";

}  // namespace

int main(int argc, char** argv) try {
  iksph::examples::arguments args("oscillating_plate", usage, argc, argv);
  int cells = 12;  // as the test
  while (args.next()) {
    if (args.is_help()) {
      return args.help();
    } else if (args.is("--resolution")) {
      const std::string_view v = args.value();
      if (!iksph::examples::parse_number(v, cells) || cells < 4 || cells > 24)
        return args.bad("--resolution '" + std::string(v) + "' is not an integer in [4, 24]");
    } else {
      return args.unknown("--resolution, --help");
    }
  }
  const std::filesystem::path dir = iksph::examples::results_dir();

  iksph::cases::plate_parameters prm;
  prm.cells_across = cells;
  prm.vf = 0.001;     // small amplitude: the linear regime (tip deflection ~ 1.5% of L)
  prm.periods = 1.6;  // long enough for a down and an up zero crossing of the tip
  const auto r = iksph::cases::run_plate<plate_config>(prm);

  std::printf("oscillating plate, %d particles across H: %zu particles, %zu steps, %.1f s\n", cells,
              r.particles, r.steps, r.seconds);
  std::printf("  largest tip deflection %.2f mm (%.2f%% of L)\n", r.max_deflection * 1e3,
              100 * r.max_deflection / prm.length);
  std::printf("  period %.4f s, thin-plate theory %.4f s: error %.4f, tolerance %.2f\n", r.period,
              r.exact, r.relative_error, tolerance);
  const bool pass = r.period > 0 && r.relative_error < tolerance;
  if (r.period <= 0) std::printf("  the tip did not complete a period in the simulated time\n");

  iksph::io::csv_table history({"time_s", "tip_deflection_m"});
  for (std::size_t k = 0; k < r.times.size(); ++k) history.add_row({r.times[k], r.tip[k]});
  history.write(dir / "oscillating_plate.csv");
  iksph::io::csv_table summary({"cells_across", "particles", "steps", "seconds", "period_s",
                                "thin_plate_period_s", "relative_error", "max_deflection_m",
                                "tolerance"});
  summary.add_row({double(cells), double(r.particles), double(r.steps), r.seconds, r.period,
                   r.exact, r.relative_error, r.max_deflection, tolerance});
  summary.write(dir / "oscillating_plate_summary.csv");
  std::printf("wrote %s (%zu rows) and oscillating_plate_summary.csv\n",
              (dir / "oscillating_plate.csv").string().c_str(), history.size());
  std::printf("oscillating_plate: %s (period error %.4f, tolerance %.2f)\n", pass ? "PASS" : "FAIL",
              r.relative_error, tolerance);
  return pass ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "oscillating_plate: error: %s\n", e.what());
  return 1;
}
