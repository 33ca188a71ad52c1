// Fracture initiation under refinement (issue #15 item 4): one run of the HF-NF model (or of a
// pressurised slit) with the local or the regularised criterion, stopped at the first
// initiation; prints the initiation pressure, the steps and the wall and CPU times.
//
//   initiation --cells 100 --length 0.02                 # HF-NF, regularised Mohr-Coulomb
//   initiation --cells 300 --length 0.02 --fast-to 20e6  # ramp fast to 20 MPa, hold, then 200
//   initiation --slit --cells 80 --length 0.01 --rankine
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "cases/args.hpp"
#include "cases/initiation_case.hpp"

namespace {
const char* usage =
    "usage: initiation [--slit] [--cells N] [--length LC] [--rankine] [--no-filter]\n"
    "                  [--half-width W] [--infinite] [--opening] [--stabilise] [--probe P] "
    "[--fast-to P] [--hold STEPS] [--progress K]\n"
    "  --slit       a 0.16 m plate with a water-filled slit (a = 0.02 m), no confining stress,\n"
    "               1000 Pa/step at 160 across (default: the paper's HF-NF model, case B2,\n"
    "               200 Pa/step at 300 across); the rate keeps its Pa/s at other N\n"
    "  --cells N    particles along x (default 100)\n"
    "  --length LC  l_c in m (default 0: the local criterion)\n"
    "  --rankine    Rankine instead of Mohr-Coulomb\n"
    "  --no-filter  average around every intact particle (regularised_filter::off)\n"
    "  --half-width W  slit: the plate is [-W, W]^2 m (default 0.08); the rate keeps its Pa/s\n"
    "  --infinite   slit: the boundary layer carries the slit's Westergaard field at the current\n"
    "               pressure (a window of an infinite plate)\n"
    "  --probe P    slit: never fail, stop at p_l = P Pa and print sigma_yy and the averaged s1\n"
    "               ahead of the tip against Westergaard and the continuum (needs --length)\n"
    "  --stabilise  gradient correction + hourglass control (needed for l_c >= ~10 dx)\n"
    "  --opening    the opening pair rule (moving ghosts with shielding, CFL 0.2) instead of\n"
    "               the paper's: the slit's faces load and open as Sneddon's crack\n"
    "  --fast-to P  ramp at 10 x the rate to P Pa, hold, then the rate\n"
    "  --hold S     hold steps at the reference resolution (default 3000)\n"
    "  --progress K print the step and pressure every K steps to stderr\n";
}

int main(int argc, char** argv) {
  using iksph::examples::parse_number;
  iksph::cases::initiation_parameters prm;
  iksph::examples::arguments args("initiation", usage, argc, argv);
  bool slit = false;
  double slit_half_width = 0.08;
  while (args.next()) {
    if (args.is_help()) return args.help();
    const auto number = [&](double& out, const char* name) {
      const auto v = args.value();
      return parse_number(v, out)
                 ? 0
                 : args.bad(std::string(name) + " '" + std::string(v) + "' is not a number");
    };
    if (args.is("--slit")) {
      slit = true;
    } else if (args.is("--cells")) {
      const auto v = args.value();
      if (!parse_number(v, prm.cells) || prm.cells < 10 || prm.cells > 2000)
        return args.bad("--cells '" + std::string(v) + "' is not an integer in [10, 2000]");
    } else if (args.is("--length")) {
      if (int rc = number(prm.length, "--length")) return rc;
    } else if (args.is("--rankine")) {
      prm.rankine = true;
    } else if (args.is("--no-filter")) {
      prm.prefilter = false;
    } else if (args.is("--half-width")) {
      const auto v = args.value();
      if (!parse_number(v, slit_half_width) || !(slit_half_width >= 0.04 && slit_half_width <= 1))
        return args.bad("--half-width '" + std::string(v) + "' is not a number in [0.04, 1] m");
    } else if (args.is("--infinite")) {
      prm.infinite = true;
    } else if (args.is("--probe")) {
      if (int rc = number(prm.probe, "--probe")) return rc;
      if (!(prm.probe > 0)) return args.bad("--probe must be > 0 Pa");
    } else if (args.is("--stabilise")) {
      prm.stabilise = true;
    } else if (args.is("--opening")) {
      prm.opening = true;
      prm.cfl = 0.2;
    } else if (args.is("--fast-to")) {
      if (int rc = number(prm.fast_to, "--fast-to")) return rc;
    } else if (args.is("--progress")) {
      double n = 0;
      if (int rc = number(n, "--progress")) return rc;
      prm.progress_every = static_cast<std::size_t>(n);
    } else if (args.is("--hold")) {
      double h = 0;
      if (int rc = number(h, "--hold")) return rc;
      prm.hold_steps = static_cast<std::size_t>(h);
    } else {
      return args.unknown(
          "--slit, --cells, --length, --rankine, --no-filter, --half-width, --infinite, --opening, "
          "--stabilise, --probe, --fast-to, --hold, "
          "--progress");
    }
  }
  if (slit) {
    prm.geometry = iksph::cases::initiation_geometry::slit;
    prm.half_width = slit_half_width;
    prm.sx = prm.sy = 0;
    prm.rate = 1000;  // Pa/step at dx = 1 mm
    prm.reference_cells = static_cast<int>(std::lround(160 * slit_half_width / 0.08));
    prm.balance_steps = 0;
  }
  if (prm.probe > 0 && (!slit || !(prm.length > 0)))
    return args.bad("--probe needs --slit and --length > 0");
  const auto r = iksph::cases::run_initiation(prm);
  if (prm.probe > 0) {
    const double a = prm.slit_half_length, dx = 2 * prm.half_width / prm.cells;
    std::printf("probe: slit, %d across, l_c %.4g m, p_l %.4f MPa after %zu steps\n", prm.cells,
                prm.length, r.pressure / 1e6, r.steps);
    double best = 0, best_exact = 0;
    for (const auto& row : r.probe) {
      std::printf(
          "x - a %+6.2f dx: sigma_yy %8.3f (Westergaard %8.3f) MPa | averaged s1 %7.3f "
          "(continuum %7.3f) MPa\n",
          (row.x - a) / dx, row.syy / 1e6, row.syy_exact / 1e6, row.avg_s1 / 1e6,
          row.avg_s1_exact / 1e6);
      best = std::max(best, row.avg_s1);
      best_exact = std::max(best_exact, row.avg_s1_exact);
    }
    std::printf("largest averaged s1: SPH %.3f MPa, continuum %.3f MPa (ratio %.3f)\n", best / 1e6,
                best_exact / 1e6, best / best_exact);
    return 0;
  }
  std::printf(
      "initiation: %s, %d across, l_c %.4g m (%.2f dx), %s%s%s%s%s: ", slit ? "slit" : "HF-NF",
      prm.cells, prm.length, prm.length * prm.cells / (2 * prm.half_width),
      prm.rankine ? "Rankine" : "Mohr-Coulomb", prm.prefilter ? "" : " (no filter)",
      prm.opening ? ", opening rule" : "", prm.stabilise ? ", stabilised" : "",
      prm.infinite ? ", infinite plate" : "");
  if (r.initiation)
    std::printf("%.4f MPa at step %zu", r.initiation->pressure / 1e6, r.initiation->step);
  else
    std::printf("none");
  if (r.first_failure)
    std::printf(" (first failure %.4f MPa, step %zu)", r.first_failure->pressure / 1e6,
                r.first_failure->step);
  std::printf("; %zu particles, %zu steps, wall %.1f s, cpu %.1f s\n", r.particles, r.steps,
              r.wall_seconds, r.cpu_seconds);
  return r.initiation ? 0 : 1;
}
