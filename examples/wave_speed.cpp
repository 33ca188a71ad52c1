// wave_speed: does sound travel at the right speed? A Gaussian velocity pulse is started in the
// middle of a rock bar whose lateral motion is held (uniaxial strain); it splits into two halves,
// and the centroid of the right-going half, fitted by a line in time, must move at the P-wave
// speed c_p = sqrt((K + 4G/3) / rho). The same case as tests/validation/test_waves.cpp (the cubic
// spline without correction; examples/cases/wave_case.hpp does the work).
//
//   wave_speed [--dim 2|3] [--resolution N] [--help]
//
// Writes into $IKSPH_RESULTS_DIR (default "results"):
//   wave_speed_<D>d.csv          time, centroid of the pulse and the fitted line
//   wave_speed_<D>d_summary.csv  fitted speed, c_p, error, tolerance
// Exit code: 0 when the speed is within 3% of c_p, 1 when not, 2 for a bad command line.
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>

#include "iksph/io/csv.hpp"
#include "iksph/presets/elastic_solid.hpp"

#include "cases/args.hpp"
#include "cases/wave_case.hpp"

namespace {
constexpr double tolerance = 0.03;  // relative speed error (issue #2)

constexpr const char* usage =
    "usage: wave_speed [--dim 2|3] [--resolution N] [--help]\n"
    "  --dim D         2 (plane strain, default) or 3\n"
    "  --resolution N  particles per pulse width (Gaussian sigma / dx): integer in [3, 12] in 2D\n"
    "                  (default 6), [3, 6] in 3D (default 4); the bar keeps its size in metres\n"
    "Writes wave_speed_<D>d.csv and wave_speed_<D>d_summary.csv into $IKSPH_RESULTS_DIR\n"
    "(default results).\n";

template <int D>
int run(int resolution, const std::filesystem::path& dir) {
  // The test's bar (2D: 120 x 80 particles; 3D: 76 x 24 x 24), refined or coarsened by
  // `scale` at a fixed size in metres: every length given in particle spacings is scaled.
  iksph::cases::wave_parameters prm;
  if constexpr (D == 3) {
    prm.pulse_width = 4;
    prm.travel = 20;
    prm.length = 76;
    prm.width = 24;
    prm.band = 3;
  }
  const double scale = resolution / prm.pulse_width;
  prm.dx /= scale;
  prm.pulse_width *= scale;
  prm.travel *= scale;
  prm.length = int(std::lround(prm.length * scale));
  prm.width = int(std::lround(prm.width * scale));
  prm.band = int(std::lround(prm.band * scale));

  const auto r = iksph::cases::run_wave<iksph::presets::elastic_solid<D>>(prm);
  std::printf(
      "P wave %dD, %d particles per pulse width (dx = %.4f m): %zu particles, %zu steps, "
      "%.1f s\n",
      D, resolution, prm.dx, r.particles, r.steps, r.seconds);
  std::printf("  fitted speed %.2f m/s, closed form c_p %.2f m/s: error %.4f, tolerance %.2f\n",
              r.speed, r.exact, r.relative_error, tolerance);
  const bool pass = r.times.size() > 2 && r.relative_error < tolerance;

  // The fitted line x = x_mean + speed (t - t_mean), written beside the measured centroid.
  double t_mean = 0, x_mean = 0;
  for (std::size_t k = 0; k < r.times.size(); ++k) {
    t_mean += r.times[k];
    x_mean += r.centroids[k];
  }
  t_mean /= double(r.times.size());
  x_mean /= double(r.times.size());
  iksph::io::csv_table history({"time_s", "centroid_m", "fit_m"});
  for (std::size_t k = 0; k < r.times.size(); ++k)
    history.add_row({r.times[k], r.centroids[k], x_mean + r.speed * (r.times[k] - t_mean)});
  const std::string stem = "wave_speed_" + std::to_string(D) + "d";
  history.write(dir / (stem + ".csv"));
  iksph::io::csv_table summary({"dimension", "resolution", "dx_m", "particles", "steps", "seconds",
                                "speed_m_s", "c_p_m_s", "relative_error", "tolerance"});
  summary.add_row({double(D), double(resolution), prm.dx, double(r.particles), double(r.steps),
                   r.seconds, r.speed, r.exact, r.relative_error, tolerance});
  summary.write(dir / (stem + "_summary.csv"));
  std::printf(
      "wrote %s (%zu rows) and %s_summary.csv\nwave_speed: %s (error %.4f, tolerance "
      "%.2f)\n",
      (dir / (stem + ".csv")).string().c_str(), history.size(), stem.c_str(),
      pass ? "PASS" : "FAIL", r.relative_error, tolerance);
  return pass ? 0 : 1;
}
}  // namespace

int main(int argc, char** argv) try {
  iksph::examples::arguments args("wave_speed", usage, argc, argv);
  int dim = 2, resolution = 0;  // 0: the dimension's default
  while (args.next()) {
    if (args.is_help()) {
      return args.help();
    } else if (args.is("--dim")) {
      const std::string_view v = args.value();
      if (!iksph::examples::parse_number(v, dim) || (dim != 2 && dim != 3))
        return args.bad("--dim '" + std::string(v) + "' is not 2 or 3");
    } else if (args.is("--resolution")) {
      const std::string_view v = args.value();
      if (!iksph::examples::parse_number(v, resolution) || resolution < 1)
        return args.bad("--resolution '" + std::string(v) +
                        "' is not an integer in [3, 12] (2D) or [3, 6] (3D)");
    } else {
      return args.unknown("--dim, --resolution, --help");
    }
  }
  const int max_res = dim == 2 ? 12 : 6;
  if (resolution == 0) resolution = dim == 2 ? 6 : 4;  // as the tests
  if (resolution < 3 || resolution > max_res)
    return args.bad("--resolution " + std::to_string(resolution) + " is outside [3, " +
                    std::to_string(max_res) + "] for --dim " + std::to_string(dim));

  const std::filesystem::path dir = iksph::examples::results_dir();
  return dim == 2 ? run<2>(resolution, dir) : run<3>(resolution, dir);
} catch (const std::exception& e) {
  std::fprintf(stderr, "wave_speed: error: %s\n", e.what());
  return 1;
}
