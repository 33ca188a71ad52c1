// KGD, toughness-dominated (issue #17; examples/cases/kgd_case.hpp): a single straight
// hydraulic fracture grows from a water-filled notch under sigma_h, driven by the pump of
// volume_controlled_loading (inviscid, one pressure). The effective toughness of the resolution
// is calibrated once from the notch's breakdown in the same run, K_eff = (p_b - sigma_h)
// sqrt(pi a0); the growth is compared at its critical states (the pressure at which the tip
// fails) with quasi-static uniform-pressure equilibrium: p - sigma_h = K_eff / sqrt(pi l) and
// l(V) = (E' V / (2 sqrt(pi) K_eff))^{2/3} (the KGD toughness solution l = 0.9324 (E' Q t /
// K')^{2/3}, K' = sqrt(32 / pi) K_eff, with V = Q t).
#include <cmath>
#include <cstdio>

#include <catch2/catch.hpp>

#include "iksph/loading/volume_control.hpp"
#include "iksph/presets/hydrofrac.hpp"

#include "cases/kgd_case.hpp"

namespace {

/// presets::hydrofrac (moving ghosts, Coulomb contact, the paper's Mohr-Coulomb criterion) with
/// the pump.
struct pumped : iksph::presets::hydrofrac<2> {
  using fluid_loading = iksph::volume_controlled_loading<double>;
};

struct kgd_run {
  iksph::cases::kgd_parameters prm;
  iksph::cases::kgd_result r;
  iksph::cases::kgd_analysis a;
};

/// The case's defaults: the notch a0 = 4 cm at a0 / dx = `cells` under sigma_h = 2 MPa (sigma_H
/// = 5 MPa along it), broken down at 1 MPa of net pressure per period of the plate and grown to
/// 3 a0 over about 20 periods in a plate of half-width 2 x 3 a0 whose layer carries the
/// Westergaard field of the current crack (a window of an infinite plate, as the closed forms
/// assume).
kgd_run run(int cells) {
  kgd_run k;
  k.prm.cells_per_notch = cells;
  k.r = iksph::cases::run_kgd<pumped>(k.prm);
  k.a = iksph::cases::analyse_kgd(k.r, k.prm);
  const auto& r = k.r;
  const auto& a = k.a;
  const double a0 = k.prm.notch_half_length, sh = k.prm.sigma_h;
  std::printf(
      "KGD a0/dx = %d: %zu particles, %zu steps, %.1f s; breakdown p_b %.4f MPa at (%+.4f, "
      "%+.4f) m, t = %.2f periods, K_eff %.4g Pa m^0.5; notch opening at p_b / Sneddon: model "
      "%.4f, rows %.4f; Q %.3g then %.3g m^2/s; %zu failures (%zu tensile, %zu shear), %zu off "
      "the line (max |y0| %.3g m)\n",
      cells, r.particles, r.steps, r.seconds, r.breakdown_pressure / 1e6, r.breakdown_x,
      r.breakdown_y, r.breakdown_time / r.period, r.toughness, a.breakdown_volume,
      a.breakdown_volume_rows, r.breakdown_rate, r.growth_rate, r.failures, r.tensile, r.shear,
      r.off_line, r.max_offset);
  const auto show = [&](const char* what, const iksph::cases::kgd_comparison& c) {
    std::printf(
        "  %s: %zu states; l / l(V): model's V mean %.4f max dev %.4f last %.4f, rows' V mean "
        "%.4f max dev %.4f last %.4f; p_net / (K_eff / sqrt(pi l)) mean %.4f (spread %.4f) max "
        "dev %.4f last %.4f; exponents: l vs V %.4f (rows' V %.4f), l vs t - t_s %.4f (t_s %.2f "
        "periods), p_net vs l %.4f\n",
        what, c.points, c.length_mean, c.length_error, c.length_last, c.length_mean_rows,
        c.length_error_rows, c.length_last_rows, c.pressure_mean, c.pressure_spread,
        c.pressure_error, c.pressure_last, c.exponent_volume, c.exponent_volume_rows,
        c.exponent_time, c.time_shift / r.period, c.exponent_pressure);
  };
  show("all critical states", a.all);
  show("quasi-static (after 0.25 periods without failure)", a.quiet);
  const double ep = r.plane_strain_modulus;
  for (const auto& h : r.history) {
    if (!h.critical) continue;
    std::printf(
        "  t %6.2f T  l/a0 %.3f  p %.4f MPa  p_net/closed %.4f  V model %.4g rows %.4g m^2  "
        "l/l(V) %.4f (rows %.4f)  K_f used %.3g Pa\n",
        h.t / r.period, h.half_length / a0, h.pressure / 1e6,
        (h.pressure - sh) / iksph::cases::kgd_net_pressure(h.half_length, r.toughness), h.opening,
        h.row_opening, h.half_length / iksph::cases::kgd_half_length(h.opening, r.toughness, ep),
        h.half_length / iksph::cases::kgd_half_length(h.row_opening, r.toughness, ep),
        h.bulk_modulus);
  }
  return k;
}

/// What holds at any resolution: the first failure is at a notch tip, the notch's opening at
/// breakdown is Sneddon's, the crack grows straight and symmetric to 3 a0, and the pressure
/// falls while it grows.
void check_growth(const kgd_run& k) {
  const auto& r = k.r;
  const auto& a = k.a;
  const double a0 = k.prm.notch_half_length, dx = r.dx;
  REQUIRE(r.broke);
  CHECK(std::abs(std::abs(r.breakdown_x) - (a0 + dx / 2)) < 1e-9);  // the tip's neighbour
  CHECK(std::abs(r.breakdown_y) < 1e-9);
  CHECK(r.toughness > 0);
  // The notch at breakdown opens as Sneddon's (window layer): measured -0.9% (a0/dx = 5) and
  // -5.4% (10; the opening lags the rising pressure by the damping's time).
  CHECK(std::abs(a.breakdown_volume_rows - 1) < 0.1);
  CHECK(r.final_half_length >= k.prm.final_ratio * a0);
  CHECK(r.off_line == 0);  // every failure on the crack line |y0| < 1.5 dx
  double centre = 0;
  for (const auto& h : r.history) centre = std::max(centre, std::abs(h.centre));
  CHECK(centre < dx);  // both tips grow (symmetric within one particle)
  // The pressure falls while the crack grows: closed form p_net ~ l^-1/2 (measured -0.47 at
  // a0/dx = 5, -0.44 at 10, every critical state of the growth); at 3 a0 the net pressure is at
  // most 0.75 of the breakdown's (closed form 0.58, measured 0.51 and 0.48).
  CHECK(a.all.exponent_pressure < -0.25);
  const auto& last = [&]() -> const iksph::cases::kgd_sample& {
    for (auto it = r.history.rbegin(); it != r.history.rend(); ++it)
      if (it->critical) return *it;
    return r.history.back();
  }();
  CHECK(last.half_length > 2.5 * a0);
  CHECK(last.pressure - k.prm.sigma_h < 0.75 * (r.breakdown_pressure - k.prm.sigma_h));
  // Growth at a constant toughness: (p - sigma_h) sqrt(pi l) at the critical states varies by a
  // relative standard deviation of 4.5% (a0/dx = 5) and 6.5% (10), the breakdown's burst
  // included.
  CHECK(a.all.pressure_spread < 0.1);
}

}  // namespace

TEST_CASE("KGD toughness-dominated: breakdown, straight growth, falling pressure (a0/dx = 5)",
          "[validation][kgd]") {
  check_growth(run(5));
}

// The acceptance (exponent 2/3 +- 0.05, l and p_net within 10%) at the finest
// resolution that runs in about two minutes. Not met; reported, not loosened. Measured at
// a0/dx = 10 on the quasi-static critical states (after 0.25 periods without a failure):
// - p_net / (K_eff / sqrt(pi l)) = 0.90-0.93 (max dev 9.9%, spread 1.1%): the growth runs at a
//   constant toughness, but 9% below the notch's; the gap closes slowly with dx (a0/dx = 5:
//   0.87, 10: 0.91, 20: 0.94). Every critical state: 0.70-0.93, the dynamic failures of a burst
//   (a failed particle's stress is released at once and the wave overloads the next) included.
// - l / l(V) with the fluid model's V: 1.14-1.32 (quasi-static mean 1.23), exponent l vs t - t_s
//   0.78 (every critical state 0.73): the measure (core/network_volume.hpp) still finds 15% less
//   volume than the rows at y = +-dx at 2.9 a0. (Counting a grown crack's face pair from its
//   separation at opening, as before session 13, missed 22%: exponent 0.82.)
// - l / l(V) with the rows' V: 1.09-1.18 (mean 1.12), exponent 0.71 (a0/dx = 20, grown to 2 a0:
//   1.10-1.14, 0.70, and p_net within 6%).
TEST_CASE("KGD toughness-dominated against the closed form (a0/dx = 10)",
          "[validation][kgd][slow][!mayfail]") {
  const auto k = run(10);
  check_growth(k);
  // On the quasi-static critical states (the closed forms are quasi-static; the figures of
  // every critical state are printed too).
  const auto& q = k.a.quiet;
  CHECK(std::abs(q.exponent_time - 2.0 / 3) < 0.05);
  CHECK(std::abs(q.exponent_volume - 2.0 / 3) < 0.05);
  CHECK(std::abs(q.exponent_volume_rows - 2.0 / 3) < 0.05);
  CHECK(q.length_error < 0.1);
  CHECK(q.length_error_rows < 0.1);
  CHECK(q.pressure_error < 0.1);
}
