// renshaw_pollard: does a hydraulic fracture cross a frictional natural fracture at 90 deg? The
// set-up of issue #16's Renshaw-Pollard acceptance, run with presets::hydrofrac (Coulomb contact,
// moving ghosts with shielding) and the NF as a cohesionless weak plane (c = T = 0, friction mu):
//   - a square plate of side L = 0.2 m (--size; --cells particles across), sigma_h = 2 MPa normal
//     to the HF (along y),
//     sigma_H parallel to it (along x), in situ from step 0, damped (critical for the plate's
//     first mode) so that the run is quasi-static;
//   - a 2-row water slit from x = -0.4 L to x = -dx (the HF), its tip touching a vertical NF
//     (x = 0, |y| < 0.4 L, two particle columns; --angle turns it about the intersection);
//   - rock: the Rankine criterion, T0 = 3 MPa; dry (no water particle discrimination): the
//     water stays in the slit, its pressure ramped from 2 MPa at 500 Pa/step.
// Renshaw and Pollard's criterion is an order of events: the HF crosses when the far side of the
// NF re-initiates before the NF slips at the re-initiation point. So a run ends "crossed" at the
// first rock failure beyond the NF (x > 0) within 5 dx of the HF's line (cracks from the NF's
// tips are no crossing), and "arrested" at the first failure (slip or opening) of an NF
// particle farther than 2.5 dx from the HF's line (the rows at 0.5 and 1.5 dx touch the HF tip
// and fail at once), or when the pressure reaches --p-max without either. Renshaw and Pollard
// (1995) (../shared/HFNF.md Sect. 2): crossing when
// sigma_H / (T0 + sigma_h) > (0.35 + 0.35 / mu) / 1.06, i.e. sigma_H above 7.15, 4.40 and 3.30
// MPa for mu = 0.3, 0.6, 1.0.
//
//   renshaw_pollard [--sigma-H MPa] [--mu MU] [--cells N] [--p-max MPa] [--size L]
//                   [--gap N] [--angle DEG] [--thin] [--one-row] [--bisect LO HI STEPS] [--help]
//
// --bisect searches the critical sigma_H in [LO, HI] MPa (LO must arrest, HI cross) in STEPS
// halvings and prints it beside Renshaw-Pollard's. Exit code 0 (2 for a bad command line).
// The case is examples/cases/renshaw_pollard_case.hpp (tests/validation/test_renshaw_pollard.cpp
// runs it too). It does not yet meet Renshaw-Pollard: docs/contact.md ("Crossing") gives what it
// measures and why it crosses too easily.
#include <cstdio>
#include <exception>
#include <string>

#include "cases/args.hpp"
#include "cases/renshaw_pollard_case.hpp"

namespace {

void report(double sigma_H, double mu, const iksph::examples::rp_outcome& o) {
  std::printf(
      "sigma_H %.3f MPa, mu %.2f: %s at p = %.3f MPa (NF failures %d, up to |y| = %.1f dx)\n",
      sigma_H / 1e6, mu,
      o.crossed   ? "crossed"
      : o.in_situ ? "arrested: the NF slipped in situ, before the water loaded it"
                  : "arrested",
      o.pressure / 1e6, o.nf_failures, o.nf_extent);
}

constexpr const char* usage =
    "usage: renshaw_pollard [--sigma-H MPa] [--mu MU] [--cells N] [--p-max MPa] [--size L]\n"
    "                       [--gap N] [--angle DEG] [--thin] [--one-row] [--bisect LO HI STEPS]\n"
    "                       [--help]\n"
    "  --sigma-H  far-field stress parallel to the HF, MPa, > 0 (default 4.4)\n"
    "  --mu       NF friction coefficient, in (0, 5] (default 0.6)\n"
    "  --cells    particles across the plate, in [40, 400] (default 100)\n"
    "  --size     the plate's side L, m, in (0, 10] (default 0.2); the HF is 0.4 L long\n"
    "  --gap      dx from the slit's end to the NF, in [1, 40] (default 1: touching); the HF\n"
    "             grows the rest through the rock, dry\n"
    "  --p-max    pressure at which a run without an outcome counts as arrested, MPa, > 2\n"
    "             (default 8)\n"
    "  --angle    angle between the NF and the HF, deg, in [30, 90] (default 90)\n"
    "  --thin     the NF one particle column wide, the slit ending against it (default: two\n"
    "             columns, the slit ending next to them)\n"
    "  --one-row  the HF one particle row wide (default two rows)\n"
    "  --bisect   search the critical sigma_H in [LO, HI] MPa in STEPS halvings (1 to 10)\n";

}  // namespace

int main(int argc, char** argv) try {
  using iksph::examples::parse_number;
  double sigma_H = 4.4, mu = 0.6, p_max = 8, lo = 0, hi = 0, angle = 90, size = 0.2, gap = 1;
  int cells = 100, steps = 0;
  bool thin = false, one_row = false;
  iksph::examples::arguments args("renshaw_pollard", usage, argc, argv);
  while (args.next()) {
    if (args.is_help()) return args.help();
    int bad = 0;
    if (args.is("--sigma-H")) {
      bad = args.number(sigma_H, 0, 100, "--sigma-H", "in (0, 100] MPa");
    } else if (args.is("--mu")) {
      bad = args.number(mu, 0, 5, "--mu", "in (0, 5]");
    } else if (args.is("--p-max")) {
      bad = args.number(p_max, 2, 100, "--p-max", "in (2, 100] MPa");
    } else if (args.is("--cells")) {
      const auto v = args.value();
      if (!parse_number(v, cells) || cells < 40 || cells > 400)
        return args.bad("--cells '" + std::string(v) + "' is not an integer in [40, 400]");
    } else if (args.is("--angle")) {
      bad = args.number(angle, 29.999, 90, "--angle", "in [30, 90] deg");
    } else if (args.is("--gap")) {
      bad = args.number(gap, 0.999, 40, "--gap", "in [1, 40] dx");
    } else if (args.is("--size")) {
      bad = args.number(size, 0, 10, "--size", "in (0, 10] m");
    } else if (args.is("--one-row")) {
      one_row = true;
    } else if (args.is("--thin")) {
      thin = true;
    } else if (args.is("--bisect")) {
      bad = args.number(lo, 0, 100, "--bisect LO", "in (0, 100] MPa");
      if (!bad) bad = args.number(hi, lo, 100, "--bisect HI", "above LO, up to 100 MPa");
      const auto v = args.value();
      if (!bad && (!parse_number(v, steps) || steps < 1 || steps > 10))
        return args.bad("--bisect STEPS '" + std::string(v) + "' is not an integer in [1, 10]");
    } else {
      return args.unknown(
          "--sigma-H, --mu, --cells, --p-max, --size, --gap, --angle, --thin, --one-row, --bisect, "
          "--help");
    }
    if (bad) return bad;
  }
  std::printf(
      "Renshaw-Pollard (90 deg): T0 = 3 MPa, sigma_h = 2 MPa, mu = %.2f: crossing above "
      "sigma_H = %.3f MPa; here %d particles across, NF at %.0f deg\n",
      mu, iksph::examples::renshaw_pollard_critical(mu) / 1e6, cells, angle);
  iksph::examples::rp_options o;
  o.sigma_H = sigma_H * 1e6, o.mu = mu, o.cells = cells, o.p_max = p_max * 1e6, o.angle = angle;
  o.size = size, o.thin = thin, o.one_row = one_row, o.gap = gap;
  if (steps == 0) {
    report(o.sigma_H, mu, iksph::examples::run_renshaw_pollard(o));
    return 0;
  }
  const auto [l, u] = iksph::examples::bisect_renshaw_pollard(
      o, lo * 1e6, hi * 1e6, steps,
      [&](double x, const iksph::examples::rp_outcome& r) { report(x, mu, r); });
  if (l < 0) {
    std::printf("bisection: LO must arrest and HI cross; stopping\n");
    return 0;
  }
  lo = l / 1e6, hi = u / 1e6;
  const double crit = (lo + hi) / 2 * 1e6;
  std::printf(
      "critical sigma_H %.3f MPa (in [%.3f, %.3f]) against Renshaw-Pollard %.3f MPa: "
      "%+.1f%%\n",
      crit / 1e6, lo, hi, iksph::examples::renshaw_pollard_critical(mu) / 1e6,
      100 * (crit / iksph::examples::renshaw_pollard_critical(mu) - 1));
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "renshaw_pollard: %s\n", e.what());
  return 1;
}
