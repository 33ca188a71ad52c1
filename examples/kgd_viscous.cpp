// kgd_viscous: KGD in the viscosity-dominated regime (issue #17's acceptance; not met today). The
// KGD notch of examples/cases/kgd_case.hpp (|x| < a0 = 4 cm, sigma_h across, sigma_H = sigma_h +
// 3 MPa along it, a far-field layer: the Westergaard window must not be used with flow) driven by
// a pump at one rate Q into the notch's centre, with cubic-law flow (presets::hydrofrac with
// cubic_law_loading) and crack tips at a small toughness K_Ic (coulomb_contact's tip rule), so
// that the dimensionless toughness K_m = K' / (E'^3 mu' Q)^(1/4), K' = 4 sqrt(2 / pi) K_Ic,
// mu' = 12 mu, is small. Zero-toughness KGD (Spence and Sharp; Adachi and Detournay's M vertex):
//     l(t) = 0.6152 (E' Q^3 / mu')^(1/6) t^(2/3),   p_net(t) ~ (E'^2 mu' / t)^(1/3).
// The program prints the run's half-length against it every 200 steps and the fitted exponents of
// l(t) (2/3) and of the source's net pressure (-1/3) over the states with l > a0.
//
//   kgd_viscous [--cells N] [--viscosity MU] [--rate Q] [--toughness K] [--sigma-h S]
//               [--periods P] [--lag-floor] [--help]
//
// What it shows (docs/fluid.md, "Viscosity-dominated KGD"): under sigma_h = 5 MPa the notch's
// last particle stays closed and dry and the tip never grows; with --lag-floor it grows but too
// fast (no viscous resistance at the tip); at sigma_h = 0.1 MPa the tip runs dry, far ahead of
// the fluid (a lag that large is physical there: it is not the M vertex either).
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "iksph/loading/cubic_law_loading.hpp"
#include "iksph/presets/hydrofrac.hpp"

#include "cases/args.hpp"
#include "cases/kgd_case.hpp"

namespace {

struct flowing : iksph::presets::hydrofrac<2> {
  using fluid_loading = iksph::cubic_law_loading<double>;
};

constexpr const char* usage =
    "usage: kgd_viscous [--cells N] [--viscosity MU] [--rate Q] [--toughness K] [--sigma-h S]\n"
    "                   [--periods P] [--lag-floor] [--help]\n"
    "  --cells      a0 / dx, integer in [2, 20] (default 5; a0 = 4 cm)\n"
    "  --viscosity  mu_f, Pa s, in (0, 1] (default 4.2e-6)\n"
    "  --rate       Q, m^2/s, in (0, 1] (default 1.47e-4)\n"
    "  --toughness  K_Ic of the tip rule, Pa m^0.5, in (0, 1e8] (default 5e3)\n"
    "  --sigma-h    far field across the crack, Pa, in [0, 1e8] (default 5e6)\n"
    "  --periods    the run's length in periods of the plate, in (0, 1000] (default 60)\n"
    "  --lag-floor  cubic_law_loading::storage_lag_floor on (default off)\n";

}  // namespace

int main(int argc, char** argv) try {
  using iksph::examples::parse_number;
  iksph::cases::kgd_parameters p;
  p.viscosity = 4.2e-6, p.injection_rate = 1.47e-4, p.sigma_h = 5e6;
  p.cells_per_notch = 5, p.width_ratio = 3, p.final_ratio = 3, p.min_aperture = 1e-7;
  p.max_growth_periods = 60, p.window = false, p.sample_every = 200;
  double k_ic = 5e3;
  bool lag_floor = false;
  iksph::examples::arguments args("kgd_viscous", usage, argc, argv);
  while (args.next()) {
    if (args.is_help()) return args.help();
    int bad = 0;
    if (args.is("--cells")) {
      const auto v = args.value();
      if (!parse_number(v, p.cells_per_notch) || p.cells_per_notch < 2 || p.cells_per_notch > 20)
        return args.bad("--cells '" + std::string(v) + "' is not an integer in [2, 20]");
    } else if (args.is("--viscosity")) {
      bad = args.number(p.viscosity, 0, 1, "--viscosity", "in (0, 1] Pa s");
    } else if (args.is("--rate")) {
      bad = args.number(p.injection_rate, 0, 1, "--rate", "in (0, 1] m^2/s");
    } else if (args.is("--toughness")) {
      bad = args.number(k_ic, 0, 1e8, "--toughness", "in (0, 1e8] Pa m^0.5");
    } else if (args.is("--sigma-h")) {
      bad = args.number(p.sigma_h, -1e-9, 1e8, "--sigma-h", "in [0, 1e8] Pa");
    } else if (args.is("--periods")) {
      bad = args.number(p.max_growth_periods, 0, 1000, "--periods", "in (0, 1000]");
      p.growth_periods = p.max_growth_periods;
    } else if (args.is("--lag-floor")) {
      lag_floor = true;
    } else {
      return args.unknown(
          "--cells, --viscosity, --rate, --toughness, --sigma-h, --periods, --lag-floor, --help");
    }
    if (bad) return bad;
  }
  p.sigma_H = p.sigma_h + 3e6;
  const double ep = p.young / (1 - p.poisson * p.poisson), mup = 12 * p.viscosity;
  const double q = p.injection_rate, pi = 3.14159265358979323846;
  const double k_m = 4 * std::sqrt(2 / pi) * k_ic / std::pow(ep * ep * ep * mup * q, 0.25);
  const double scale = 0.6152 * std::pow(ep * q * q * q / mup, 1.0 / 6);
  std::printf(
      "viscous KGD: a0/dx = %d, mu = %.3g Pa s, Q = %.3g m^2/s, K_Ic = %.3g Pa m^0.5 (K_m = "
      "%.3f), sigma_h = %.3g MPa, lag floor %s\n",
      p.cells_per_notch, p.viscosity, q, k_ic, k_m, p.sigma_h / 1e6, lag_floor ? "on" : "off");
  const auto r = iksph::cases::run_kgd<flowing>(p, [&](auto& pol) {
    pol.contact.set_tip_toughness(k_ic, ep);
    pol.fluid_loading.storage_lag_floor = lag_floor;
  });
  std::printf("%zu particles, %zu steps, %.1f s, period %.3g s; %zu failures (%zu off the line)\n",
              r.particles, r.steps, r.seconds, r.period, r.failures, r.off_line);
  std::vector<double> lt, ll, lp;
  const double a0 = p.notch_half_length;
  for (const auto& h : r.history) {
    if (h.critical || !(h.t > 0)) continue;
    const double lm = scale * std::pow(h.t, 2.0 / 3);
    std::printf("  t %.4e s  l %.4f m  l / l_M %.3f  p %.4f MPa  injected %.3e  opening %.3e\n",
                h.t, h.half_length, h.half_length / lm, h.pressure / 1e6, h.injected, h.opening);
    if (h.half_length > a0 * (1 + 1e-9) && h.pressure > p.sigma_h) {
      lt.push_back(std::log(h.t)), ll.push_back(std::log(h.half_length));
      lp.push_back(std::log(h.pressure - p.sigma_h));
    }
  }
  if (lt.size() >= 3)
    std::printf("l > a0: %zu states; l ~ t^%.3f (M vertex 0.667); p_net ~ t^%.3f (-0.333)\n",
                lt.size(), iksph::cases::detail::kgd_slope(lt, ll),
                iksph::cases::detail::kgd_slope(lt, lp));
  else
    std::printf("l > a0: %zu states: the crack did not grow past the notch\n", lt.size());
  return 0;
} catch (const std::exception& ex) {
  std::fprintf(stderr, "kgd_viscous: %s\n", ex.what());
  return 1;
}
