// Crack tips at the rock's toughness (core/tip_pass.hpp; issue #15 item 4, issue #17): the KGD
// crack of cases/kgd_case.hpp (a water-filled notch |x| < a0 = 4 cm under sigma_h = 2 MPa,
// grown by a pump, inviscid) with coulomb_contact::set_tip_toughness(K_Ic, E') on top of
// presets::hydrofrac's Mohr-Coulomb criterion. The tips should grow at K_Ic whatever the
// spacing: at the critical states (the pressure at which a tip breaks) the net pressure is
// LEFM's K_Ic / sqrt(pi l) and the half-length the closed form's for the pumped volume,
// l(V) = (E' V / (2 sqrt(pi) K_Ic))^{2/3}, with the rock's K_Ic, not a K_eff calibrated at that
// dx. The local criterion alone grows the same crack at K_eff = 4.23 / 2.75 / 1.87 MPa m^0.5 at
// a0/dx = 5 / 10 / 20 (docs/fluid.md, "KGD"): it falls like sqrt(dx).
#include <cmath>
#include <cstdio>
#include <vector>

#include <catch2/catch.hpp>

#include "iksph/loading/volume_control.hpp"
#include "iksph/presets/hydrofrac.hpp"

#include "cases/kgd_case.hpp"

namespace {

struct pumped : iksph::presets::hydrofrac<2> {
  using fluid_loading = iksph::volume_controlled_loading<double>;
};

constexpr double pi = 3.14159265358979323846;
constexpr double k_ic = 1.5e6;  // Pa m^0.5: G_c = K_Ic^2 / E' = 130 J/m^2 for the paper's rock

struct tip_run {
  iksph::cases::kgd_parameters prm;
  iksph::cases::kgd_result r;
  /// Over the critical states with l >= 2 a0: the largest |p_net sqrt(pi l) / K_Ic - 1| and
  /// |l / l(V) - 1| (V: the rows' opening and the fluid model's), and the slope of
  /// ln p_net against ln l over them.
  double k_error = 0, l_error_rows = 0, l_error_model = 0, exponent_pressure = 0;
  double exponent_volume = 0;  ///< slope of ln l against ln V (rows' V) there; closed form 2/3
  std::size_t grown_states = 0;
  iksph::cases::kgd_analysis a;
};

/// The KGD case at a0/dx = `cells` grown to `final_ratio` a0 in a plate of half-width 6 a0.
tip_run run(int cells, double final_ratio) {
  tip_run k;
  k.prm.cells_per_notch = cells;
  k.prm.final_ratio = final_ratio;
  k.prm.width_ratio = 6 / final_ratio;  // the case's default for final_ratio = 3
  const double ep = k.prm.young / (1 - k.prm.poisson * k.prm.poisson);
  k.r = iksph::cases::run_kgd<pumped>(k.prm,
                                      [ep](auto& pol) { pol.contact.set_tip_toughness(k_ic, ep); });
  const auto& r = k.r;
  const double a0 = k.prm.notch_half_length, sh = k.prm.sigma_h;
  std::printf(
      "KGD with tips at K_Ic = %.3g Pa m^0.5, a0/dx = %d: %zu particles, %zu steps, %.1f s; "
      "breakdown p_b %.4f MPa at (%+.4f, %+.4f) m, (p_b - sigma_h) sqrt(pi a0) / K_Ic = %.4f; "
      "%zu failures (%zu tensile, %zu shear), %zu off the line\n",
      k_ic, cells, r.particles, r.steps, r.seconds, r.breakdown_pressure / 1e6, r.breakdown_x,
      r.breakdown_y, r.toughness / k_ic, r.failures, r.tensile, r.shear, r.off_line);
  std::vector<double> ll, lp, lv;
  for (const auto& h : r.history) {
    if (!h.critical) continue;
    const double kn = (h.pressure - sh) * std::sqrt(pi * h.half_length) / k_ic;
    const double lr = h.half_length / iksph::cases::kgd_half_length(h.row_opening, k_ic, ep);
    const double lm = h.half_length / iksph::cases::kgd_half_length(h.opening, k_ic, ep);
    std::printf(
        "  t %6.2f T  l/a0 %.3f  p %.4f MPa  p_net sqrt(pi l) / K_Ic %.4f  l / l(V): "
        "rows %.4f, model %.4f\n",
        h.t / r.period, h.half_length / a0, h.pressure / 1e6, kn, lr, lm);
    if (h.half_length < 2 * a0 - 1e-9) continue;
    ++k.grown_states;
    k.k_error = std::max(k.k_error, std::abs(kn - 1));
    k.l_error_rows = std::max(k.l_error_rows, std::abs(lr - 1));
    k.l_error_model = std::max(k.l_error_model, std::abs(lm - 1));
    ll.push_back(std::log(h.half_length)), lp.push_back(std::log(h.pressure - sh));
    lv.push_back(std::log(h.row_opening));
  }
  if (ll.size() >= 2) {
    k.exponent_pressure = iksph::cases::detail::kgd_slope(ll, lp);
    k.exponent_volume = iksph::cases::detail::kgd_slope(lv, ll);
  }
  // The case's own analysis (every critical state with l > a0) against the rock's K_Ic.
  auto rk = r;
  rk.toughness = k_ic;
  k.a = iksph::cases::analyse_kgd(rk, k.prm);
  const auto& c = k.a.all;
  std::printf(
      "  l > a0 against K_Ic: %zu states; l / l(V) mean %.4f max dev %.4f; p_net / (K_Ic / "
      "sqrt(pi l)) mean %.4f max dev %.4f; exponents l vs V %.4f, l vs t - t_s %.4f, p_net vs "
      "l %.4f\n",
      c.points, c.length_mean, c.length_error, c.pressure_mean, c.pressure_error, c.exponent_volume,
      c.exponent_time, c.exponent_pressure);
  std::printf(
      "  l >= 2 a0: %zu critical states; max |K / K_Ic - 1| %.4f; max |l / l(V) - 1| rows %.4f, "
      "model %.4f; p_net ~ l^%.3f (closed form -0.5); l ~ V^%.3f (closed form 0.667)\n",
      k.grown_states, k.k_error, k.l_error_rows, k.l_error_model, k.exponent_pressure,
      k.exponent_volume);
  return k;
}

}  // namespace

// Measured (a0/dx = 5): every failure tensile and on the line; from l = 2 a0 (10 dx) on,
// p_net sqrt(pi l) within 6.1% of K_Ic and l within 2% of l(V) (the rows' V). The notch breaks
// late, at 1.26 K_Ic: the rule reads K from the openings 1.5-3.5 dx behind the tip with LEFM's
// sqrt(r) law, which overestimates a short crack's opening there (Sneddon's is
// sqrt(r (1 - r / 2l))). The bounds are 10%.
TEST_CASE("KGD with tips at K_Ic grows at the rock's toughness (a0/dx = 5)",
          "[validation][kgd][tip]") {
  const auto k = run(5, 3);
  const auto& r = k.r;
  const double a0 = k.prm.notch_half_length;
  REQUIRE(r.broke);
  CHECK(std::abs(std::abs(r.breakdown_x) - (a0 + r.dx / 2)) < 1e-9);  // the tip's neighbour
  CHECK(r.shear == 0);     // the tip rule breaks the tips, before Mohr-Coulomb
  CHECK(r.off_line == 0);  // straight
  CHECK(r.final_half_length >= 3 * a0);
  REQUIRE(k.grown_states >= 4);
  CHECK(k.k_error < 0.1);
  CHECK(k.l_error_rows < 0.1);
  CHECK(k.exponent_pressure < -0.25);  // the pressure falls as the crack grows
}

// Resolution independence (issue #15: "a notched plate's initiation net pressure converges as
// dx halves"): the notch's breakdown at a0/dx = 5, 10, 20 with the tip rule, each run stopped
// at its first failure. Its K, (p_b - sigma_h) sqrt(pi a0), approaches K_Ic as dx halves
// (the rule's short-crack bias falls with r / l) where the local criterion's falls like
// sqrt(dx): the differences between successive resolutions fall. Measured: 1.259 / 1.142 /
// 1.092 (differences 0.117, 0.050); the criterion alone 2.82 / 1.83 / 1.25. About 8 min.
TEST_CASE("the notch breaks at a toughness that converges as dx halves",
          "[validation][kgd][tip][slow]") {
  std::vector<double> kb;
  for (const int cells : {5, 10, 20}) {
    const auto k = run(cells, 1.01);
    REQUIRE(k.r.broke);
    CHECK(k.r.shear == 0);
    kb.push_back(k.r.toughness / k_ic);
  }
  std::printf(
      "notch breakdown K / K_Ic at a0/dx 5, 10, 20: %.4f %.4f %.4f; differences %.4f "
      "%.4f\n",
      kb[0], kb[1], kb[2], kb[0] - kb[1], kb[1] - kb[2]);
  // Falling differences alone would not tell the rule from the criterion (2.82 / 1.83 / 1.25
  // falls too, towards 0, by about sqrt(2) per halving): the rule's values also settle (the
  // last ratio 1.05 against the criterion's 1.47) near K_Ic (within the short-crack bias: a0/dx
  // 20 puts the fit at r / a0 = 0.06-0.18).
  CHECK(std::abs(kb[1] - kb[2]) < std::abs(kb[0] - kb[1]));
  CHECK(kb[1] / kb[2] < 1.1);
  CHECK(std::abs(kb[2] - 1) < 0.15);
}

// The bounds (l and p_net within 10%, exponent 2/3 +- 0.05) with the rock's K_Ic, at
// a0/dx = 10, on the critical states from l = 2 a0 (20 dx) on; over every state from l = a0 the
// notch's late breakdown (1.14 K_Ic) shows: the first grown states are up to 12% above K_Ic.
// Measured: K within 1.7%, l within 6%.
TEST_CASE("KGD with tips at K_Ic against the closed form (a0/dx = 10)",
          "[validation][kgd][tip][slow]") {
  const auto k = run(10, 3);
  REQUIRE(k.r.broke);
  CHECK(k.r.shear == 0);
  CHECK(k.r.off_line == 0);
  REQUIRE(k.grown_states >= 8);
  CHECK(k.k_error < 0.1);
  CHECK(k.l_error_rows < 0.1);
  CHECK(k.l_error_model < 0.1);
  CHECK(std::abs(k.exponent_volume - 2.0 / 3) < 0.05);
  CHECK(k.exponent_pressure < -0.25);
}
