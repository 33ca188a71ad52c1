// kirsch_hole: the flagship example. A traction-free circular hole (radius a = 5 cm) in a rock
// plate under a biaxial far field (10 MPa along x, 5 MPa along y, compression), relaxed to
// equilibrium with SPH and compared with the Kirsch closed form. It runs the same case as
// tests/validation/test_kirsch.cpp (examples/cases/kirsch_case.hpp does the work).
//
//   kirsch_hole [--resolution N] [--convergence] [--help]
//
// Writes into $IKSPH_RESULTS_DIR (default "results"):
//   kirsch_hole.csv          each particle at a + 2dx <= r <= 4a: r, theta, SPH and exact stresses
//   kirsch_hole_summary.csv  one row per resolution: errors, particles, steps, run time
// (examples/kirsch_hole.py plots them.) Exit code: 0 when the relative L2 error is below 5% (and,
// with --convergence, the error falls with resolution, at order > 0.5 from a/dx = 4 to 8), 1 when
// not, 2 for a bad command line.
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "iksph/boundary/stress_layer.hpp"
#include "iksph/io/csv.hpp"
#include "iksph/presets/elastic_solid.hpp"

#include "cases/args.hpp"
#include "cases/kirsch_case.hpp"

namespace {
// The ready-made elastic solid, with a stress layer (ghost particles carrying a prescribed
// stress) around the plate instead of free surfaces.
struct confined : iksph::presets::elastic_solid<2> {
  using boundary = iksph::stress_layer<2>;
};

constexpr double tolerance = 0.05;  // relative L2 error (issue #2)

constexpr const char* usage =
    "usage: kirsch_hole [--resolution N] [--convergence] [--help]\n"
    "  --resolution N  hole radius / particle spacing a/dx, integer in [4, 32] (default 8:\n"
    "                  ~15 s on one core; a/dx = 16 takes ~8 min)\n"
    "  --convergence   run a/dx = 4, 8, ... doubling up to N (N = 8, 16 or 32) and print the\n"
    "                  observed order of convergence\n"
    "Writes kirsch_hole.csv and kirsch_hole_summary.csv into $IKSPH_RESULTS_DIR (default "
    "results).\n";

}  // namespace

int main(int argc, char** argv) try {
  iksph::examples::arguments args("kirsch_hole", usage, argc, argv);
  int resolution = 8;
  bool convergence = false;
  while (args.next()) {
    if (args.is_help()) {
      return args.help();
    } else if (args.is("--convergence")) {
      convergence = true;
    } else if (args.is("--resolution")) {
      const std::string_view v = args.value();
      if (!iksph::examples::parse_number(v, resolution) || resolution < 4 || resolution > 32)
        return args.bad("--resolution '" + std::string(v) + "' is not an integer in [4, 32]");
    } else {
      return args.unknown("--resolution, --convergence, --help");
    }
  }
  if (convergence && resolution != 8 && resolution != 16 && resolution != 32)
    return args.bad("--convergence needs --resolution 8, 16 or 32 (a/dx doubles from 4)");
  const std::filesystem::path dir = iksph::examples::results_dir();

  iksph::cases::kirsch_parameters prm;  // the paper's rock, plate 0.8 m x 0.8 m
  iksph::io::csv_table summary({"a_over_dx", "dx_m", "radius_m", "particles", "steps", "seconds",
                                "sxx_pa", "syy_pa", "error_l2", "error_rr", "error_tt",
                                "error_fixed_annulus", "tolerance"});
  std::vector<iksph::cases::kirsch_result> runs;  // N alone, or 4, 8, ..., N
  for (int n = convergence ? 4 : resolution; n <= resolution; n *= 2) {
    prm.cells_per_radius = n;
    const auto& r = runs.emplace_back(iksph::cases::run_kirsch<confined>(prm));
    std::printf("Kirsch hole, a/dx = %d: %zu particles, %zu steps, %.1f s\n", n, r.particles,
                r.steps, r.seconds);
    std::printf(
        "  relative L2 error vs the closed form (a + 2dx <= r <= 4a): %.4f (s_rr %.4f, "
        "s_tt %.4f), tolerance %.2f\n  relative L2 error on the fixed annulus 1.5a <= r <= 4a: "
        "%.4f\n",
        r.error_l2, r.error_rr, r.error_tt, tolerance, r.error_fixed);
    summary.add_row({double(n), r.dx, prm.radius, double(r.particles), double(r.steps), r.seconds,
                     prm.sxx, prm.syy, r.error_l2, r.error_rr, r.error_tt, r.error_fixed,
                     tolerance});
  }

  // Hoop stress next to the wall on each axis, SPH beside the closed form (which, at the wall
  // itself, is 3 syy - sxx = 5 MPa at theta = 0 and 3 sxx - syy = 25 MPa at 90 deg).
  const auto& fine = runs.back();
  for (const double axis : {0.0, 90.0}) {
    const iksph::cases::kirsch_sample* best = nullptr;  // innermost particle within 5 deg of axis
    for (const auto& s : fine.samples)
      if (std::abs(std::sin(s.theta - axis * std::numbers::pi / 180)) < 0.087 &&
          (!best || s.r < best->r))
        best = &s;
    if (best)
      std::printf(
          "  hoop stress at theta = %2.0f deg, r/a = %.2f: SPH %.2f MPa, Kirsch %.2f MPa "
          "(compression)\n",
          axis, best->r / prm.radius, best->stt / 1e6, best->stt_exact / 1e6);
  }

  bool pass = fine.error_l2 < tolerance;
  for (std::size_t k = 1; k < runs.size(); ++k) {
    // The order is measured on the fixed annulus, which does not move with dx.
    const double order = std::log2(runs[k - 1].error_fixed / runs[k].error_fixed);
    std::printf("observed order, a/dx %d -> %d: %.2f\n", 4 << (k - 1), 4 << k, order);
    pass = pass && runs[k].error_fixed < runs[k - 1].error_fixed && (k > 1 || order > 0.5);
  }

  iksph::io::csv_table profile(
      {"r_m", "theta_rad", "srr_pa", "stt_pa", "srr_exact_pa", "stt_exact_pa"});
  for (const auto& s : fine.samples)
    profile.add_row({s.r, s.theta, s.srr, s.stt, s.srr_exact, s.stt_exact});
  profile.write(dir / "kirsch_hole.csv");
  summary.write(dir / "kirsch_hole_summary.csv");
  std::printf("wrote %zu samples (Pa, compression positive) to %s, and kirsch_hole_summary.csv\n",
              profile.size(), (dir / "kirsch_hole.csv").string().c_str());
  std::printf("kirsch_hole: %s (L2 error %.4f at a/dx = %d, tolerance %.2f)\n",
              pass ? "PASS" : "FAIL", fine.error_l2, resolution, tolerance);
  return pass ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "kirsch_hole: error: %s\n", e.what());
  return 1;
}
