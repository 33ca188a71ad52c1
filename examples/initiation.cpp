// Fracture initiation under refinement (issue #15 item 4): one run of the HF-NF model (or of a
// pressurised slit) with the local or the regularised criterion, stopped at the first
// initiation; prints the initiation pressure, the steps and the wall and CPU times.
//
//   initiation --cells 100 --length 0.02                 # HF-NF, regularised Mohr-Coulomb
//   initiation --cells 300 --length 0.02 --fast-to 20e6  # ramp fast to 20 MPa, hold, then 200
//   initiation --slit --cells 80 --length 0.01 --rankine
#include <cstdio>
#include <string>

#include "cases/args.hpp"
#include "cases/initiation_case.hpp"

namespace {
const char* usage =
    "usage: initiation [--slit] [--cells N] [--length LC] [--rankine] [--no-filter]\n"
    "                  [--fast-to P] [--hold STEPS] [--progress K]\n"
    "  --slit       a 0.16 m plate with a water-filled slit (a = 0.02 m), no confining stress,\n"
    "               1000 Pa/step at 160 across (default: the paper's HF-NF model, case B2,\n"
    "               200 Pa/step at 300 across); the rate keeps its Pa/s at other N\n"
    "  --cells N    particles along x (default 100)\n"
    "  --length LC  l_c in m (default 0: the local criterion)\n"
    "  --rankine    Rankine instead of Mohr-Coulomb\n"
    "  --no-filter  average around every intact particle (regularised_filter::off)\n"
    "  --fast-to P  ramp at 10 x the rate to P Pa, hold, then the rate\n"
    "  --hold S     hold steps at the reference resolution (default 3000)\n"
    "  --progress K print the step and pressure every K steps to stderr\n";
}

int main(int argc, char** argv) {
  using iksph::examples::parse_number;
  iksph::cases::initiation_parameters prm;
  iksph::examples::arguments args("initiation", usage, argc, argv);
  bool slit = false;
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
          "--slit, --cells, --length, --rankine, --no-filter, --fast-to, --hold, --progress");
    }
  }
  if (slit) {
    prm.geometry = iksph::cases::initiation_geometry::slit;
    prm.half_width = 0.08;
    prm.sx = prm.sy = 0;
    prm.rate = 1000;
    prm.reference_cells = 160;
    prm.balance_steps = 0;
  }
  const auto r = iksph::cases::run_initiation(prm);
  std::printf("initiation: %s, %d across, l_c %.4g m (%.2f dx), %s%s: ", slit ? "slit" : "HF-NF",
              prm.cells, prm.length, prm.length * prm.cells / (2 * prm.half_width),
              prm.rankine ? "Rankine" : "Mohr-Coulomb", prm.prefilter ? "" : " (no filter)");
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
