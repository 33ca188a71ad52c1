// Cubic-law flow coupled to the solid (issue #17 item 2; loading/cubic_law_loading.hpp): the
// pumped static crack of test_volume_control.cpp, fed at its centre. With a vanishing viscosity
// the flow equalises the pressure at once and the run must be the instant-flow volume control's;
// with a viscous fluid the pressure falls from the source to the tips while the pump runs (dry
// tips, the lag, when it is viscous enough), and once the pump stops it equalises to the same
// end state.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <catch2/catch.hpp>

#include "iksph/drive/checkpoint.hpp"
#include "iksph/fracture/concept.hpp"
#include "iksph/loading/cubic_law_loading.hpp"
#include "iksph/loading/volume_control.hpp"
#include "iksph/presets/hydrofrac.hpp"

#include "cases/injection_case.hpp"

namespace {

struct flowing : iksph::presets::hydrofrac<2> {
  using fluid_loading = iksph::cubic_law_loading<double>;
  using fracture = iksph::no_fracture<double>;
};
struct pumped : iksph::presets::hydrofrac<2> {
  using fluid_loading = iksph::volume_controlled_loading<double>;
  using fracture = iksph::no_fracture<double>;
};

iksph::cases::injection_parameters parameters(double viscosity, double hold_periods = 10) {
  iksph::cases::injection_parameters p;
  p.crack.cells_per_half_length = 5;
  p.crack.cfl = 0.2;     // moving ghosts
  p.bulk_modulus = 1e6;  // below the explicit step's bound: the closed form's fluid
  p.viscosity = viscosity;
  p.initial_volume_fraction = 0;  // the residual aperture (1e-8 m) is the only notch
  p.hold_periods = hold_periods;
  return p;
}

template <class Config>
iksph::cases::injection_result run(const iksph::cases::injection_parameters& p, const char* label) {
  const auto r = iksph::cases::run_injected_crack<Config>(p);
  double lo = 1e30, hi = 0;
  for (const auto& [x, q] : r.ramp_profile) lo = std::min(lo, q), hi = std::max(hi, q);
  std::printf(
      "%s, a/dx = 5, mu = %.3g Pa s: p %.4f MPa vs %.4f (%+.2f%%); opening %.4g m^2 vs Sneddon "
      "at that p %.4g (%+.2f%%); at the pump's stop p %.4f..%.4f MPa; content balance %.2g; "
      "%zu steps, %.1f s\n",
      label, p.viscosity, r.pressure / 1e6, r.expected_pressure / 1e6,
      100 * (r.pressure / r.expected_pressure - 1), r.opening, r.sneddon_opening,
      100 * (r.opening / r.sneddon_opening - 1), lo / 1e6, hi / 1e6, r.balance_error, r.steps,
      r.seconds);
  CHECK(r.failures == 0);
  CHECK(r.balance_error < 1e-12);  // exact by construction: fluxes are antisymmetric
  return r;
}

}  // namespace

TEST_CASE("Cubic-law flow, inviscid limit: the instant-flow pump's crack", "[validation][flow]") {
  // Volume control needs a notch volume (p = K ln(M / V) with V = 0 at the start): 0.1% of C dp,
  // about the residual aperture's 1e-8 m x 2a of the flow model.
  auto notched = parameters(0);
  notched.initial_volume_fraction = 1e-3;
  const auto vc = run<pumped>(notched, "volume control");
  const auto r = run<flowing>(parameters(1e-9), "cubic law");
  // Measured: p -4.42% and opening +9.40% against Sneddon, as volume control's to 4 digits.
  CHECK(r.pressure == Approx(vc.pressure).epsilon(1e-3));
  CHECK(r.opening == Approx(vc.opening).epsilon(1e-3));
  CHECK(std::abs(r.pressure / r.expected_pressure - 1) < 0.06);
  // Uniform while it is pumped (a 3e-3 s ramp against a diffusion time a^2 / D ~ 1e-8 s).
  for (const auto& [x, q] : r.ramp_profile)
    CHECK(q == Approx(r.ramp_profile[0].second).epsilon(1e-3));
}

TEST_CASE("Cubic-law flow, viscous: the pressure falls from the source to the tips, then evens out",
          "[validation][flow]") {
  // mu = 1e-5 Pa s: the crack's diffusion time (a^2 12 mu (C / 2a + w / K) / w^3 ~ 6e-3 s) is
  // that of the pump (4.7e-3 s). Measured at the pump's stop: 0.23 MPa at the tip, 1.33 MPa at
  // the source; 30 periods later p within 0.12% of the inviscid run, the opening equal.
  const auto inviscid = run<flowing>(parameters(1e-9, 40), "cubic law");
  const auto r = run<flowing>(parameters(1e-5, 40), "cubic law");
  const auto& prof = r.ramp_profile;
  REQUIRE(prof.size() == 10);
  // Monotone away from the source (the particle nearest x = 0, on the left of the centre).
  for (std::size_t k = 0; k + 1 < prof.size(); ++k) {
    if (prof[k + 1].first < -0.001) CHECK(prof[k + 1].second > prof[k].second);
    if (prof[k].first > 0.001) CHECK(prof[k + 1].second < prof[k].second);
  }
  CHECK(prof.front().second < 0.7 * prof[4].second);
  CHECK(prof.back().second < 0.5 * prof[4].second);
  CHECK(r.pressure == Approx(inviscid.pressure).epsilon(0.01));
  CHECK(r.opening == Approx(inviscid.opening).epsilon(0.02));
}

TEST_CASE("Cubic-law flow, very viscous: the tips stay dry (the fluid lag)", "[validation][flow]") {
  // mu = 1e-4 Pa s: at the pump's stop the fluid has reached 2-3 particles from the source; the
  // outer ones are part-filled at p = 0 (measured: 5 of 10).
  const auto r = run<flowing>(parameters(1e-4), "cubic law");
  std::size_t dry = 0;
  for (const auto& [x, q] : r.ramp_profile) dry += q == 0;
  CHECK(dry >= 4);
  CHECK(r.ramp_profile[4].second > 2 * r.expected_pressure);  // the source, ahead of the fluid
}

TEST_CASE("Cubic-law flow restarts bit for bit from a checkpoint", "[validation][flow]") {
  // Run 1 writes a checkpoint at step 3000 (mid-injection, the pressure non-uniform); run 2
  // reads it after its first step and goes on: the flow's per-particle contents and pressures
  // are part of the state, so both end the same to the last bit.
  const auto path = std::filesystem::temp_directory_path() / "iksph_flow_crack.ckpt";
  const auto p = parameters(1e-5);
  const auto first = iksph::cases::run_injected_crack<flowing>(p, [&](iksph::stepper<flowing>& s) {
    if (s.step_count() == 3000) iksph::write_checkpoint(s, path);
  });
  bool restored = false;
  const auto second = iksph::cases::run_injected_crack<flowing>(p, [&](iksph::stepper<flowing>& s) {
    if (!restored) iksph::read_checkpoint(s, path), restored = true;
  });
  std::filesystem::remove(path);
  CHECK(second.steps == first.steps);
  CHECK(second.pressure == first.pressure);
  CHECK(second.opening == first.opening);
  CHECK(second.injected == first.injected);
  REQUIRE(second.ramp_profile.size() == first.ramp_profile.size());
  for (std::size_t k = 0; k < first.ramp_profile.size(); ++k)
    CHECK(second.ramp_profile[k].second == first.ramp_profile[k].second);
}
