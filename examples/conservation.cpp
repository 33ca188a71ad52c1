// conservation: a free rock block (10 cm, no boundary, no viscosity) vibrates while it drifts
// at 0.3 m/s. Nothing acts on it from outside, so its vibration energy (kinetic + elastic) and its
// linear momentum must stay what they were: the closed form is E(t) = E(0), P(t) = P(0). Plain and
// corrected (Randles-Libersky) SPH, as tests/validation/test_conservation.cpp
// (examples/cases/conservation_case.hpp does the work).
//
//   conservation [--resolution N] [--help]
//
// The case reports the state after a given number of steps; the runs are deterministic (the same
// for any thread count), so running it to 0, 1000, ..., 10000 steps gives the history.
// Writes into $IKSPH_RESULTS_DIR (default "results"):
//   conservation.csv  step, |E - E(0)| / E(0) and |P - P(0)| / sum m|v| for both variants
// Exit code: 0 when, after 10^4 steps, the energy error is below 0.5% and the momentum error below
// 1e-12 (round-off) for both variants; 1 when not; 2 for a bad command line.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>

#include "iksph/correction/randles_libersky.hpp"
#include "iksph/io/csv.hpp"
#include "iksph/presets/elastic_solid.hpp"

#include "cases/args.hpp"
#include "cases/conservation_case.hpp"

namespace {
using plain = iksph::presets::elastic_solid<2>;
struct corrected : iksph::presets::elastic_solid<2> {
  using correction = iksph::randles_libersky<2>;
};

constexpr double energy_tolerance = 0.005, momentum_tolerance = 1e-12;  // issue #2
constexpr std::size_t total_steps = 10000, checkpoint = 1000;

constexpr const char* usage =
    "usage: conservation [--resolution N] [--help]\n"
    "  --resolution N  particles along each side of the block, integer in [8, 40] (default 20)\n"
    "Writes conservation.csv into $IKSPH_RESULTS_DIR (default results).\n";

// Prints the final state of one variant against the closed form; true when within tolerance.
bool report(const char* name, const iksph::cases::conservation_result& r) {
  std::printf("%-14s %zu particles, %zu steps, %.1f s\n", name, r.particles, r.steps, r.seconds);
  std::printf("  energy   |E - E(0)| / E(0): final %.3e, largest %.3e, tolerance %.1e\n",
              r.energy_drift, r.energy_max_dev, energy_tolerance);
  std::printf("  momentum |P - P(0)| / sum m|v|: %.3e, tolerance %.0e\n", r.momentum_error,
              momentum_tolerance);
  return r.energy_drift < energy_tolerance && r.energy_max_dev < energy_tolerance &&
         r.momentum_error < momentum_tolerance;
}
}  // namespace

int main(int argc, char** argv) try {
  iksph::examples::arguments args("conservation", usage, argc, argv);
  iksph::cases::conservation_parameters prm;  // the paper's rock, 20 x 20 particles
  while (args.next()) {
    if (args.is_help()) {
      return args.help();
    } else if (args.is("--resolution")) {
      const std::string_view v = args.value();
      if (!iksph::examples::parse_number(v, prm.cells) || prm.cells < 8 || prm.cells > 40)
        return args.bad("--resolution '" + std::string(v) + "' is not an integer in [8, 40]");
    } else {
      return args.unknown("--resolution, --help");
    }
  }
  const std::filesystem::path dir = iksph::examples::results_dir();

  iksph::io::csv_table history({"step", "plain_energy_error", "plain_momentum_error",
                                "corrected_energy_error", "corrected_momentum_error"});
  iksph::cases::conservation_result last_plain, last_corrected;
  double seconds = 0;  // all the runs together
  for (std::size_t n = 0; n <= total_steps; n += checkpoint) {
    prm.steps = n;
    last_plain = iksph::cases::run_conservation<plain>(prm);
    last_corrected = iksph::cases::run_conservation<corrected>(prm);
    seconds += last_plain.seconds + last_corrected.seconds;
    history.add_row({double(n), last_plain.energy_drift, last_plain.momentum_error,
                     last_corrected.energy_drift, last_corrected.momentum_error});
  }
  const bool pass_plain = report("plain SPH", last_plain);
  const bool pass_corrected = report("corrected SPH", last_corrected);
  history.write(dir / "conservation.csv");
  std::printf("wrote %s (%zu rows)\n", (dir / "conservation.csv").string().c_str(), history.size());
  const bool pass = pass_plain && pass_corrected;
  std::printf("conservation: %s (energy error %.3e / %.3e, momentum error %.1e / %.1e)\n",
              pass ? "PASS" : "FAIL", last_plain.energy_max_dev, last_corrected.energy_max_dev,
              last_plain.momentum_error, last_corrected.momentum_error);
  return pass ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "conservation: error: %s\n", e.what());
  return 1;
}
